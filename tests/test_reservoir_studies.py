"""Section 5.5 design studies: design lists, resume, determinism, parallel runs, figures."""

import json

import numpy as np
import pytest

from origami_mj.patterns import miura_ori
from origami_mj.reservoir import studies
from origami_mj.reservoir.study_plots import plot_study
from origami_mj.reservoir.studies import (
    design_key,
    evaluate_design,
    load_results,
    make_designs,
    perturb_vertices,
    run_study,
    summarize,
)

# 5x5 sheets, seconds of simulated time: ~0.5 s per design
TINY = dict(rows=5, cols=5, train_seconds=20.0, washout=3.0, train=14.0, closed_seconds=4.0)


def test_the_studies_make_the_designs_of_section_5_5():
    fb = make_designs("feedback", 72)
    assert len(fb) == 72 and len({design_key(d) for d in fb}) == 72
    assert [d["reservoir_seed"] for d in fb] == list(range(72))
    mass = make_designs("mass", 5, base_seed=17)
    assert {d["reservoir_seed"] for d in mass} == {17} and all(d["mass"] == "random" for d in mass)
    geo = make_designs("geometry", 300)
    assert len(geo) == 300 and {d["fold_deg"] for d in geo} == {50.0, 60.0, 70.0}
    ratios = {round(d["a"] / d["b"], 6) for d in geo}
    assert min(ratios) == 1.0 and max(ratios) == 3.0 and len(ratios) == 10
    frac = make_designs("fraction", 192)
    assert len(frac) == 192
    for f in studies.FRACTIONS:
        seeds = {s: sorted(d["reservoir_seed"] for d in frac
                           if d["feedback_fraction"] == f and d["sensors"] == s)
                 for s in ("all", "actuated")}
        assert seeds["all"] == seeds["actuated"] == list(range(24))
    with pytest.raises(ValueError, match="study"):
        make_designs("colour", 3)
    with pytest.raises(ValueError, match="n_designs"):
        make_designs("feedback", 0)
    with pytest.raises(ValueError, match="design fields"):
        make_designs("feedback", 2, wingspan=3.0)


def test_design_materials_follow_table_5_4():
    (m,) = make_designs("mass", 1, **TINY)
    (k,) = make_designs("stiffness", 1, **TINY)
    (b,) = make_designs("feedback", 1, **TINY)
    pm, kwm = studies._build(m)
    _, kwk = studies._build(k)
    _, kwb = studies._build(b)
    assert kwm["node_mass"].shape == (pm.n_nodes,)
    assert 1e-3 <= kwm["node_mass"].min() and kwm["node_mass"].max() <= 50e-3
    assert np.ptp(kwm["node_mass"]) > 0.02
    ck = kwk["crease_k"]
    assert ck.shape == (len(pm.groups["fold"]),) and 0.005e-3 <= ck.min() and ck.max() <= 0.5e-3
    assert kwb["crease_k"] == pytest.approx(0.2525e-3) and "node_mass" not in kwb


def test_vertex_perturbation_is_correlated_and_sized_by_chi():
    p = miura_ori(9, 9, a=0.016, b=0.010, sector_angle=np.radians(50), fold_angle=np.radians(60))
    rng = np.random.default_rng(0)
    d = np.stack([perturb_vertices(p, rng, chi=1e-3, length=0.064).nodes - p.nodes
                  for _ in range(40)])
    assert np.std(d) == pytest.approx(1e-3, rel=0.15)
    # neighbours move together, far-apart nodes much less so
    x = p.nodes
    dist = np.linalg.norm(x[:, None] - x[None], axis=-1)
    i, j_near = 0, int(np.argsort(dist[0])[1])
    j_far = int(np.argmax(dist[0]))
    corr = lambda a, b: np.corrcoef(d[:, a, 2], d[:, b, 2])[0, 1]
    assert corr(i, j_near) > 0.6 and corr(i, j_near) > corr(i, j_far) + 0.3
    with pytest.raises(ValueError, match="length"):
        perturb_vertices(p, rng, chi=1e-3, length=0.0)


@pytest.mark.slow
def test_results_are_deterministic_per_seed():
    d0, d1 = make_designs("feedback", 2, **TINY)
    a, b, c = evaluate_design(d0), evaluate_design(dict(d0)), evaluate_design(d1)
    assert not a["failed"] and a["error"] is None
    assert a["mse"] == b["mse"] and a["mse_per_output"] == b["mse_per_output"]
    assert a["mse"] != c["mse"]
    assert a["wall_seconds"] > 0 and a["key"] == design_key(d0)


@pytest.mark.slow
def test_an_interrupted_study_resumes_with_only_the_missing_designs(tmp_path, monkeypatch):
    designs = make_designs("stiffness", 4, **TINY)
    path = tmp_path / "results.jsonl"
    calls = []
    real = studies.evaluate_design

    def counting(d):
        calls.append(d["id"])
        return real(d)

    monkeypatch.setattr(studies, "evaluate_design", counting)
    first = run_study(designs[:2], path, backend="serial", progress=False)   # "interrupted"
    assert calls == ["stiffness-000", "stiffness-001"]
    with open(path, "a") as f:
        f.write('{"key": "half a li')                     # killed while writing a line
    assert len(load_results(path)) == 2
    assert path.read_text().endswith("}\n")
    calls.clear()
    full = run_study(designs, path, backend="serial", progress=False)
    assert calls == ["stiffness-002", "stiffness-003"]     # only the missing ones
    assert full[:2] == first                                # reused, not recomputed
    lines = [json.loads(s) for s in path.read_text().splitlines()]
    assert [r["id"] for r in lines] == [f"stiffness-00{i}" for i in range(4)]
    assert all(r["wall_seconds"] > 0 for r in lines)
    calls.clear()
    run_study(designs, path, backend="serial", progress=False)
    assert calls == []
    # a changed design is a different design: it is computed
    changed = dict(designs[0], closed_seconds=5.0)
    run_study([changed], path, backend="serial", progress=False)
    assert calls == ["stiffness-000"]


@pytest.mark.slow
def test_process_pool_matches_the_serial_results(tmp_path):
    designs = make_designs("mass", 2, **TINY)
    par = run_study(designs, tmp_path / "par.jsonl", workers=2, progress=False)
    ser = [evaluate_design(d) for d in designs]
    assert [r["id"] for r in par] == ["mass-000", "mass-001"]
    assert [r["mse"] for r in par] == [r["mse"] for r in ser]
    assert all(not r["failed"] for r in par)


@pytest.mark.slow
def test_ray_backend_when_installed(tmp_path):
    pytest.importorskip("ray")
    designs = make_designs("feedback", 2, **TINY)
    out = run_study(designs, tmp_path / "ray.jsonl", workers=2, backend="ray", progress=False)
    # Ray workers run BLAS single-threaded (OMP_NUM_THREADS=1): the pseudo-inverse sums in
    # another order, so the MSEs agree to ~1e-10, not bit for bit
    np.testing.assert_allclose([r["mse"] for r in out],
                               [evaluate_design(d)["mse"] for d in designs], rtol=1e-8)


def test_failed_designs_are_recorded_not_raised():
    (d,) = make_designs("feedback", 1, **TINY)
    bad = dict(d, mass="heavy")
    rec = evaluate_design(bad)
    assert rec["failed"] and rec["mse"] is None and "mass" in rec["error"]


def _fake(study, i, mse, **design):
    d = dict(studies._base("quadratic", 9, 9, **design), study=study, id=f"{study}-{i:03d}")
    return {"key": design_key(d), "id": d["id"], "study": study, "design": d, "mse": mse,
            "failed": mse is None, "wall_seconds": 1.0 + i}


@pytest.mark.slow
def test_figures_and_summary_from_a_results_file(tmp_path):
    rng = np.random.default_rng(0)
    recs = [_fake("feedback", i, float(10 ** rng.uniform(-7, -4))) for i in range(6)]
    recs += [_fake("mass", i, float(10 ** rng.uniform(-7, -4)), design_seed=i) for i in range(4)]
    recs.append(_fake("mass", 9, None, design_seed=9))
    for i, (g, r) in enumerate([(g, r) for g in (30.0, 75.0) for r in (1.0, 3.0)]):
        recs.append(_fake("geometry", i, None if i == 0 else 1e-6 * (i + 1),
                          sector_deg=g, b=0.016 / r, fold_deg=60.0))
    for i, (f, s) in enumerate([(f, s) for f in (0.2, 0.5) for s in ("all", "actuated")]):
        recs.append(_fake("fraction", i, 1e-5 / (1 + i), feedback_fraction=f, sensors=s))
    path = tmp_path / "r.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in recs))
    png = plot_study(str(path), tmp_path / "fig" / "study.png")
    with open(png, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    s = summarize(str(path))
    assert s["mass"]["designs"] == 5 and s["mass"]["failed"] == 1
    fb = [r["mse"] for r in recs if r["study"] == "feedback"]
    assert s["feedback"]["mse_min"] == min(fb)
    assert s["feedback"]["best_id"] == recs[int(np.argmin(fb))]["id"]
    assert s["geometry"]["failed"] == 1
    with pytest.raises(ValueError, match="empty"):
        plot_study([], tmp_path / "x.png")


@pytest.mark.slow
def test_design_study_example_smoke_writes_results_figure_and_resumes(tmp_path, capsys):
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).parents[1] / "examples" / "reservoir_design_study.py"
    spec = importlib.util.spec_from_file_location("reservoir_design_study", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    argv = ["--study", "stiffness", "--smoke", "--workers", "1", "--out", str(tmp_path),
            "--no-progress", "--json"]
    s = mod.main(argv)
    printed = json.loads(capsys.readouterr().out)
    assert printed["summary"] == s["summary"] and s["designs"] == 3
    assert (tmp_path / "study.png").stat().st_size > 10_000
    lines = (tmp_path / "results.jsonl").read_text().splitlines()
    assert len(lines) == 3 and all(json.loads(x)["wall_seconds"] > 0 for x in lines)
    again = mod.main(argv[:-1])                      # resumes: nothing left to compute
    assert [r["wall_seconds"] for r in again["per_design"]] == \
        [r["wall_seconds"] for r in s["per_design"]]
    assert len((tmp_path / "results.jsonl").read_text().splitlines()) == 3


def test_rest_seconds_adds_the_recovery_test_and_keeps_default_designs_unchanged():
    (d,) = make_designs("feedback", 1, **TINY)
    (r,) = make_designs("feedback", 1, rest_seconds=10.0, **TINY)
    assert "rest_seconds" not in d and r["rest_seconds"] == 10.0  # defaults are not stored
    assert design_key(d) != design_key(r)
    a, b = evaluate_design(d), evaluate_design(r)
    assert a["recovered"] is None and isinstance(b["recovered"], bool)
    assert a["mse"] == b["mse"]  # the from-rest run comes after the scored closed loop
    s = summarize([a, b])["feedback"]
    assert s["recovery_tested"] == 1 and s["recovered"] == int(b["recovered"])


def test_best_seeds_are_the_committed_studies_best_designs():
    import os

    root = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "results")
    folders = {"quadratic": "study_feedback", "vanderpol": "study_feedback_vanderpol",
               "lissajous": "study_feedback_lissajous", "modulation": "study_feedback_modulation"}
    for task, folder in folders.items():
        recs = list(load_results(os.path.join(root, folder, "results.jsonl")).values())
        assert len(recs) == 72 and all(r["design"]["task"] == task for r in recs)
        assert not any(r["design"].get("feedback_in_range") for r in recs)
        s = summarize(recs)["feedback"]
        assert s["best_reservoir_seed"] == studies.BEST_SEEDS[task], task
