"""Batches, the command line, MJCF export and headless rendering."""

import json
import os
import subprocess
import sys

import mujoco
import numpy as np

from origami_mj.mjcf import build
from origami_mj.simulation import LatticeSimulation, rollout_many

from helpers import driven_scene, needs_gl, sheet


def test_batch_rollout_equals_one_at_a_time():
    p = sheet(5, 5)
    scenes = [driven_scene(p, crease_k=k, sensors=p.groups["fold"]) for k in (0.1, 0.25, 0.5)]
    models = [build(p, s).model for s in scenes]
    t = np.arange(300) * scenes[0].timestep
    controls = np.stack([np.sin(2 * np.pi * f * t)[:, None] for f in (2.0, 3.0, 5.0)])
    _, sensordata = rollout_many(models, controls, nthread=2)
    for i, s in enumerate(scenes):
        rec = LatticeSimulation(build(p, s)).run(controls[i])
        np.testing.assert_array_equal(rec.crease_angles, sensordata[i])
    assert not np.allclose(sensordata[0], sensordata[2])


def cli(*args):
    return subprocess.run([sys.executable, "-m", "origami_mj.cli", *args],
                          capture_output=True, text=True, timeout=300)


def test_cli_pattern_json():
    out = cli("pattern", "miura", "--rows", "9", "--cols", "9", "--a", "0.016", "--b",
              "0.010", "--sector-deg", "50", "--fold-deg", "60", "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout) == {"nodes": 81, "bars": 208, "fold_creases": 112,
                                      "facet_hinges": 64}


def test_cli_rejects_bad_input_with_the_parameter_name():
    out = cli("pattern", "miura", "--sector-deg", "95")
    assert out.returncode == 2
    assert "sector_angle=" in out.stderr


def test_exported_mjcf_loads_after_import(tmp_path):
    path = tmp_path / "miura.xml"
    assert cli("export", "miura", "--rows", "5", "--cols", "5", "--out", str(path)).returncode == 0
    model = mujoco.MjModel.from_xml_path(str(path))  # the plugin is registered by the import
    assert model.nflex == 1 and model.nplugin == 1
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, 10)
    assert np.all(np.isfinite(data.qpos))




@needs_gl
def test_headless_render_gives_frames_of_the_requested_size(tmp_path):
    from origami_mj.rendering import FrameRenderer, write_video

    p = sheet(5, 5)
    built = build(p, driven_scene(p))
    with FrameRenderer(built, width=320, height=240) as fr:
        frame = fr.render_qpos(np.zeros(built.model.nq))
    assert frame.shape == (240, 320, 3)
    # the facets are drawn: a good part of the frame differs from the background
    background = frame[0, 0]
    assert np.mean(np.any(frame != background, axis=2)) > 0.05
    path = write_video(str(tmp_path / "m.mp4"), built, np.zeros((5, built.model.nq)))
    assert os.path.getsize(path) > 1000


def test_shipped_default_models_match_their_generators():
    """assets/*.xml are `origami-mj export all` output (regenerate with that command)."""
    from origami_mj.default_models import default_models

    folder = os.path.join(os.path.dirname(__file__), "..", "assets")
    for name, xml in default_models().items():
        with open(os.path.join(folder, name)) as f:
            assert f.read() == xml, f"assets/{name} is stale: run origami-mj export all"
        model = mujoco.MjModel.from_xml_string(xml)
        data = mujoco.MjData(model)
        mujoco.mj_step(model, data, 5)
        assert np.all(np.isfinite(data.qpos))


def test_mujoco_batch_records_crease_sensors_bit_identically():
    from mujoco import batch as mjbatch

    p = sheet(5, 5)
    scene = driven_scene(p, sensors=p.groups["fold"])
    built = build(p, scene)
    b = mjbatch.Batch(built.model, nsim=3, nthread=2)
    ctrl, sensordata = b.bind("ctrl"), b.bind("sensordata")
    inputs = np.array([[0.5], [1.0], [-1.0]])
    ctrl[:] = inputs
    rows = []
    for _ in range(50):
        b.step()
        rows.append(sensordata.copy())
    for i in range(3):
        sim = LatticeSimulation(build(p, scene))
        rec = sim.run(np.tile(inputs[i], (50, 1)))
        np.testing.assert_array_equal(np.array(rows)[:, i], rec.crease_angles)
