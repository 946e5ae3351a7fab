"""Pictures (issue 19): styled drawing twin, crease roles, framing, overlays, the gallery.

Small frames throughout; every test renders headless (EGL or OSMesa)."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import origami_mj  # noqa: F401  (chooses the GL backend before mujoco is imported)
from origami_mj.mjcf.builder import build
from origami_mj.rendering.creases import ROLE_RGBA, bar_roles, role_counts
from origami_mj.rendering.framing import check_size, fit_distance, parse_camera
from origami_mj.rendering.style import PLAIN, RenderStyle
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene
from helpers import needs_gl as gl




@pytest.fixture(scope="module")
def sheet():
    p = baseline_pattern()
    return build(p, baseline_scene(p, np.random.default_rng(0), gravity=False))


@pytest.mark.parametrize("kw, name", [
    (dict(width=0, height=10), "width"), (dict(width=10, height=-1), "height"),
    (dict(width=10.5, height=10), "width"), (dict(width=10, height=10, fps=0.0), "fps"),
    (dict(width=10, height=10, fps=math.inf), "fps"),
    (dict(width=10, height=10, fps=math.nan), "fps")])
def test_size_and_fps_are_validated(kw, name):
    with pytest.raises(ValueError, match=name):
        check_size(**kw)


@pytest.mark.parametrize("camera", ["nowhere", "10", "10,90", "nan,10", "1,2,3"])
def test_camera_option_is_validated(camera):
    with pytest.raises(ValueError, match="camera"):
        parse_camera(camera)
    assert parse_camera("30,-20") == (30.0, -20.0)


def test_style_options_are_validated():
    with pytest.raises(ValueError, match="grid"):
        RenderStyle(grid=0.0)
    with pytest.raises(ValueError, match="samples"):
        RenderStyle(samples=3.5)


@pytest.mark.parametrize("args", [["--width", "0"], ["--height", "-2"], ["--fps", "inf"],
                                  ["--fps", "0"], ["--camera", "0,95"]])
def test_render_command_rejects_bad_view_options(tmp_path, args):
    from origami_mj.cli import main

    argv = ["render", "miura", "--rows", "3", "--cols", "3", "--seconds", "0.01",
            "--out", str(tmp_path / "x.png"), *args]
    try:
        code = main(argv)
    except SystemExit as exc:  # options with a validated argparse type fail while parsing
        code = exc.code
    assert code == 2
    assert not os.path.exists(tmp_path / "x.png")


def test_fitted_distance_puts_every_point_inside_the_frame():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(50, 3)) * [0.05, 0.1, 0.01]
    look = pts.mean(axis=0)
    for az, el in [(0, -30), (60, -35), (200, -70)]:
        d = fit_distance(pts, look, az, el, 45.0, 4 / 3, fill=0.8)
        from origami_mj.rendering.framing import camera_axes

        f, r, u = camera_axes(az, el)
        v = pts - (look - d * f)
        sx, sy = np.abs(v @ r) / (v @ f), np.abs(v @ u) / (v @ f)
        ty = math.tan(math.radians(22.5))
        assert max(sx.max() / (ty * 4 / 3), sy.max() / ty) == pytest.approx(0.8, rel=1e-9)


def test_roles_cover_input_feedback_sensor_and_facet():
    from origami_mj.reservoir.reservoir import OrigamiReservoir

    res = OrigamiReservoir(n_feedback=2, seed=0, feedback_weights=[0.5, 0.5])
    roles = bar_roles(res.pattern, res.scene)
    counts = role_counts(roles)
    hb = res.pattern.hinge_bar
    assert counts["input"] == len(res.input_creases)
    assert counts["feedback"] == sum(len(g) for g in res.feedback_creases)
    assert counts["facet"] == len(res.pattern.facet_hinges)
    assert set(roles[hb[res.input_creases]]) == {"input"}
    assert set(roles[hb[res.feedback_creases[0]]]) == {"feedback"}
    assert counts["sensor"] == len(res.sensors) - counts["input"] - counts["feedback"]


def _has_color(frame, rgba, tol=60):
    target = np.asarray(rgba[:3]) * 255
    return int(np.sum(np.all(np.abs(frame.astype(int) - target) < tol, axis=2)))


@gl
def test_frame_shows_role_colours_and_the_model_fills_a_third(sheet):
    from origami_mj.rendering import FrameRenderer

    with FrameRenderer(sheet, 160, 120) as fr:
        q = np.zeros(sheet.model.nq)
        frame = fr.render_qpos(q)
        fraction = fr.model_fraction(q)
    assert frame.shape == (120, 160, 3)
    assert fraction >= 1 / 3
    # the input (red) and sensor-only (green) creases are drawn in their colours
    assert _has_color(frame, ROLE_RGBA["input"]) > 10
    assert _has_color(frame, ROLE_RGBA["sensor"]) > 10
    with FrameRenderer(sheet, 160, 120, color_by="none", style=PLAIN) as fr:
        plain = fr.render_qpos(q)
    assert _has_color(plain, ROLE_RGBA["input"], tol=40) == 0


@gl
def test_strain_colouring_follows_the_energy(sheet):
    """A stretched facet's colour moves up the colormap while the rest stay at the bottom."""
    from origami_mj.rendering import FrameRenderer
    from origami_mj.rendering.creases import FacetEnergy

    adr = sheet.node_qpos_address()
    q = np.zeros(sheet.model.nq)
    face = sheet.pattern.faces[60]
    node = next(int(a) for a in face if adr[a, 2] >= 0)
    q[adr[node, 2]] = 0.003  # lift one vertex 3 mm
    x = sheet.pattern.nodes.copy()
    x[node, 2] += 0.003
    e = FacetEnergy(sheet)(x)
    assert e.max() > 0 and np.sum(e > 1e-3 * e.max()) < len(e) / 4
    with FrameRenderer(sheet, 160, 120, color_by="strain", elevation=-80) as fr:
        frame = fr.render_qpos(q)
    top, bottom = (np.array([253, 231, 37]), np.array([68, 1, 84]))  # viridis ends
    near = lambda c: np.sum(np.all(np.abs(frame.astype(int) - c) < 50, axis=2))  # noqa: E731
    assert near(top) > 5 and near(bottom) > near(top)


@gl
def test_camera_tracks_a_moving_model():
    from origami_mj.rendering import FrameRenderer

    p = baseline_pattern(5, 5)
    free = build(p, baseline_scene(p, np.random.default_rng(0), gravity=False, fixed_axes={}))
    adr = free.node_qpos_address()
    assert np.all(adr >= 0)
    with FrameRenderer(free, 80, 60) as fr:
        q = np.zeros(free.model.nq)
        a = fr.render_qpos(q)
        look0, d0 = fr.camera.lookat.copy(), fr.camera.distance
        q[adr[:, 0]] += 0.05  # the whole sheet 5 cm along x
        b = fr.render_qpos(q)
        assert fr.camera.lookat[0] - look0[0] == pytest.approx(0.05, abs=1e-9)
        assert fr.camera.distance == d0
        assert np.mean(np.abs(a.astype(int) - b.astype(int)) < 30) > 0.5


@gl
def test_overlay_puts_a_plot_beside_the_view(tmp_path, sheet):
    from origami_mj.rendering.overlay import Overlay, PlotPanel
    from origami_mj.rendering.video import write_video

    t = np.linspace(0, 1, 4)
    panel = PlotPanel(t, [("a", np.sin(t)), ("b", np.cos(t), {"ls": "--"})], 60, 48)
    assert panel(0.0).shape == (48, 60, 3)
    assert np.any(panel(1.0) != panel(0.0))  # the live curve grows
    path = write_video(str(tmp_path / "o.gif"), sheet, np.zeros((4, sheet.model.nq)),
                       fps=4, width=64, height=48, overlay=Overlay(times=t, panel=panel))
    import imageio.v2 as imageio

    frames = imageio.mimread(path)
    assert len(frames) == 4 and frames[0].shape[:2] == (48, 124)


@gl
@pytest.mark.slow
def test_gallery_small_mode_writes_its_files(tmp_path):
    out = tmp_path / "docs"
    cmd = [sys.executable, "-m", "origami_mj.cli", "gallery", "--out", str(out), "--small",
           "--json"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    records = json.loads(res.stdout)
    from origami_mj.rendering.gallery import ITEMS

    assert [os.path.basename(r["file"]).split(".")[0] for r in records] == list(ITEMS)
    for r in records:
        assert os.path.getsize(r["file"]) == r["bytes"] > 100
        assert r["bytes"] < 2e6
        assert r["command"].startswith("origami-mj gallery --out")
        assert r["model_fraction"] is None or r["model_fraction"] >= 1 / 3
    assert not [f for f in os.listdir(out) if f.startswith(".tmp-")]


def test_readme_gallery_pictures_exist_are_small_and_name_their_command():
    import re

    root = os.path.join(os.path.dirname(__file__), "..")
    with open(os.path.join(root, "README.md")) as f:
        text = f.read()
    start = text.index("## Gallery")
    gallery = text[start:text.index("\n## ", start + 1)]
    pictures = re.findall(r"!\[[^\]]*\]\((docs/[\w.]+)\)", gallery)
    from origami_mj.rendering.gallery import ITEMS

    names = {os.path.basename(p).split(".")[0] for p in pictures}
    assert set(ITEMS) <= names  # every gallery picture is shown
    for path in pictures:
        assert os.path.getsize(os.path.join(root, path)) < 2e6
    # the command that makes them, and how to make one
    assert "origami-mj gallery --out docs" in gallery and "--only NAME" in gallery


@pytest.mark.parametrize("args", [["--width", "0"], ["--camera", "up"]])
def test_robot_video_options_fail_before_the_run(tmp_path, args):
    from origami_mj.cli import main

    out = tmp_path / "q.mp4"
    assert main(["robot", "quadruped", "--video", str(out), *args]) == 2
    assert not out.exists()


def test_robot_panels_plot_the_right_quantities():
    """The quadruped's panel plots leg creases against targets, the crawler's its travel."""
    from origami_mj.rendering.panels import robot_panel
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    for robot, labels in ((OrigamiQuadruped(seed=0), ["leg 1 crease", "its target",
                                                        "leg 2 crease", "its target"]),
                          (MiuraCrawler(seed=0), ["centre of mass"])):
        n = 5
        t = np.arange(n) * robot.sample_period
        run = robot.run(n, targets=robot.targets(t))
        panel = robot_panel(robot, run, 60, 48)
        assert [ln.get_label() for ln, _ in panel.live] == labels
