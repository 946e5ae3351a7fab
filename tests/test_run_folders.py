"""Run folders survive corruption: optimize, the design studies and the PPO checkpoints.

Each file of a run folder is damaged in the ways a disk, a copy or a person damages it
(empty, truncated, garbage, another object, another run's, deleted). A resume then stops
with ONE RunFolderError line naming the file, what is wrong and the two ways on
(``--out`` elsewhere, ``--repair``), and a repair keeps every good record and nothing of
another run. One real 3-evaluation optimize run (smoke protocol, population 2: a
generation boundary inside the run) is copied for every case; resuming it to its own
budget evaluates nothing, so the cases cost no simulation.
"""

import json
import os
import pickle
import shutil
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from origami_mj.cli import main
from origami_mj.optimize import load_evaluations, optimize
from origami_mj.reservoir import studies
from origami_mj.reservoir.studies import design_key, load_results, run_study
from origami_mj.run_folder import (RunFolderError, check_out, open_manifest, read_records,
                                   run_id)

RUN = dict(task="quadratic", smoke=True, popsize=2, seed=3, progress=False)
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    """A finished 3-evaluation run (two generations, the second pending)."""
    out = str(tmp_path_factory.mktemp("opt") / "run")
    summary = optimize(budget=3, out=out, **RUN)
    return out, summary, load_evaluations(out)


def _copy(good, tmp_path):
    out = str(tmp_path / "copy")
    shutil.copytree(good[0], out)
    return out


def _fails(out, file, match, **kw):
    """Resuming stops with one line that names ``file``, says ``match`` and what to do."""
    with pytest.raises(RunFolderError) as e:
        optimize(budget=3, out=out, **{**RUN, **kw})
    msg = str(e.value)
    assert "\n" not in msg and e.value.path.endswith(file), msg
    assert match in msg and ("--out" in msg), msg
    return msg


# -- the shared module ---------------------------------------------------------------------
def test_out_must_name_a_folder():
    for bad in ("", "  "):
        with pytest.raises(ValueError, match="out='.*' is invalid: must name a folder"):
            check_out(bad)
    with pytest.raises(TypeError, match="out=None is invalid"):
        check_out(None)
    with pytest.raises(ValueError, match="out='' is invalid"):
        optimize(budget=1, out="", **RUN)


def test_a_log_keeps_its_good_prefix_and_stops_at_a_bad_line(tmp_path):
    path = str(tmp_path / "log.jsonl")
    lines = [json.dumps({"key": f"k{i}", "v": i}) + "\n" for i in range(4)]

    def check(r):
        return None if isinstance(r.get("v"), int) else "lacks its 'v' field"

    with open(path, "w") as f:
        f.write("".join(lines) + '{"key": "k4", "v"')  # torn: a writer killed mid-line
    assert [r["v"] for r in read_records(path, check)] == [0, 1, 2, 3]
    assert open(path).read() == "".join(lines)  # the torn bytes are set aside, not lost
    assert open(path + ".rejected").read() == '{"key": "k4", "v"\n'
    for bad, says in (("garbage\n", "line 3 is not a JSON record"),
                      ("[1, 2]\n", "line 3 holds a JSON list"),
                      ('{"key": "k9"}\n', "line 3 lacks its 'v' field"),
                      (lines[0], "line 3 repeats key='k0' of line 1")):
        with open(path, "w") as f:
            f.write("".join(lines[:2]) + bad + "".join(lines[2:]))
        with pytest.raises(RunFolderError, match=says + ".*--repair to keep the 4 good"):
            read_records(path, check)
        assert [r["v"] for r in read_records(path, check, repair=True)] == [0, 1, 2, 3]
        assert open(path).read() == "".join(lines)
        assert open(path + ".rejected").read().endswith(bad)


def test_a_manifest_is_checked_before_anything_is_trusted(tmp_path):
    path, data = str(tmp_path / "manifest.json"), tmp_path / "log.jsonl"
    want = {"task": "a", "seed": 1}
    assert open_manifest(path, "demo", want, ("task", "seed"))["schema"] == 1
    with pytest.raises(RunFolderError, match="holds a run with seed=1, not 2; resume with"):
        open_manifest(path, "demo", {"task": "a", "seed": 2}, ("task", "seed"))
    with pytest.raises(RunFolderError, match="is not a other run's manifest"):
        open_manifest(path, "other", want, ("task",))
    data.write_text("{}\n")
    for text, says in (("", "is empty"), ("[]", "holds a JSON list, not a run manifest"),
                       ('{"ta', "is not JSON"), (None, "is missing, but the folder holds "
                                                       "log.jsonl")):
        if text is None:
            os.remove(path)
        else:
            open(path, "w").write(text)
        with pytest.raises(RunFolderError, match=says):
            open_manifest(path, "demo", want, ("task",), data_files=[str(data)])
    open(path, "w").write(json.dumps({"kind": "demo", "schema": 99}))
    with pytest.raises(RunFolderError, match="newer origami_mj"):
        open_manifest(path, "demo", want, ("task",))
    with pytest.raises(RunFolderError, match="newer"):  # a repair does not undo a newer run
        open_manifest(path, "demo", want, ("task",), repair=True)
    open(path, "w").write("[]")
    assert open_manifest(path, "demo", want, ("task",), repair=True)["task"] == "a"
    assert json.load(open(path))["task"] == "a" and os.path.exists(path + ".rejected")


# -- optimize ------------------------------------------------------------------------------
def test_the_manifest_names_the_run_and_every_record_carries_its_id(good):
    out, _, recs = good
    config = json.load(open(os.path.join(out, "config.json")))
    assert config["kind"] == "optimize" and config["schema"] == 1 and config["library"]
    assert {"task", "seed", "search", "objective", "popsize"} <= set(config)
    rid = run_id({k: config[k] for k in ("task", "seed", "smoke", "rows", "cols", "genes",
                                         "popsize", "objective", "search")})
    assert {r["run"] for r in recs} == {rid}
    assert pickle.load(open(os.path.join(out, "cma_state.pkl"), "rb"))["run"] == rid


@pytest.mark.parametrize("damage, says", [
    (b"", "is empty"),
    ("half", "cannot be unpickled"),
    (b"\x80\x04garbage\x00\xff" * 3, "cannot be unpickled"),
    (pickle.dumps({"a": 1}), "not an optimiser state"),
    (pickle.dumps([1, 2, 3]), "holds a pickled list"),
    ("other-run", "is the state of another run"),
])
def test_a_damaged_state_stops_and_repair_replays_the_log(good, tmp_path, damage, says):
    out = _copy(good, tmp_path)
    path = os.path.join(out, "cma_state.pkl")
    data = open(path, "rb").read()
    if damage == "half":
        damage = data[:len(data) // 2]
    elif damage == "other-run":
        s = pickle.loads(data)
        damage = pickle.dumps({**s, "run": "0123456789ab"})
    open(path, "wb").write(damage)
    msg = _fails(out, "cma_state.pkl", says)
    assert "--repair to rebuild it from the 3 records" in msg
    s = optimize(budget=3, out=out, repair=True, **RUN)
    assert load_evaluations(out) == good[2] and s["best_mse"] == good[1]["best_mse"]
    # the replayed state is the original's: it asks the same next designs
    a = pickle.load(open(os.path.join(good[0], "cma_state.pkl"), "rb"))
    b = pickle.load(open(path, "rb"))
    assert (a["generation"], a["pending"]) == (b["generation"], b["pending"])
    assert os.path.exists(path + ".rejected")  # the damaged file is kept aside
    optimize(budget=3, out=out, **RUN)  # the repaired folder resumes as it is


def test_a_deleted_state_stops_and_repair_rebuilds_it(good, tmp_path):
    out = _copy(good, tmp_path)
    os.remove(os.path.join(out, "cma_state.pkl"))
    _fails(out, "cma_state.pkl", "is missing, but evaluations.jsonl holds 3 records")
    optimize(budget=3, out=out, repair=True, **RUN)
    assert load_evaluations(out) == good[2]


@pytest.mark.parametrize("text, says", [
    ("", "is empty"), ("[]", "holds a JSON list, not a run manifest"),
    ('{"task": "quadr', "is not JSON"), ("\x00\xff garbage", "is not JSON"),
    (json.dumps({"kind": "ppo", "schema": 1}), "is not a optimize run's manifest"),
])
def test_a_damaged_config_stops(good, tmp_path, text, says):
    out = _copy(good, tmp_path)
    open(os.path.join(out, "config.json"), "w").write(text)
    _fails(out, "config.json", says)


def test_another_runs_folder_is_refused_and_never_merged(good, tmp_path):
    out = _copy(good, tmp_path)
    _fails(out, "config.json", "holds a run with task='quadratic', not 'vanderpol'",
           task="vanderpol")
    _fails(out, "config.json", "holds a run with seed=3, not 4", seed=4)
    os.remove(os.path.join(out, "config.json"))  # and without its manifest
    msg = _fails(out, "config.json", "is missing, but the folder holds evaluations.jsonl, "
                 "cma_state.pkl", task="vanderpol")
    assert "--repair" in msg
    # a repair keeps this run's records: here none, the quadratic run's are set aside
    s = optimize(budget=1, out=out, repair=True, **{**RUN, "task": "vanderpol"})
    recs = load_evaluations(out)
    assert s["task"] == "vanderpol" and len(recs) == 1 and s["evaluations"] == 1
    assert s["best_design"] is None or s["best_design"]["task"] == "vanderpol"
    assert {r["key"] for r in recs} == {"g0000c000"} and recs[0]["design"]["task"] == "vanderpol"
    aside = open(os.path.join(out, "evaluations.jsonl.rejected")).read().splitlines()
    assert [json.loads(x) for x in aside] == good[2]  # kept aside, not lost
    assert set(s["set_aside"]) == {"evaluations.jsonl.rejected", "cma_state.pkl.rejected"}


def test_a_deleted_config_with_this_runs_records_is_rebuilt_by_repair(good, tmp_path):
    out = _copy(good, tmp_path)
    os.remove(os.path.join(out, "config.json"))
    _fails(out, "config.json", "is missing")
    optimize(budget=3, out=out, repair=True, **RUN)
    assert load_evaluations(out) == good[2]


def _lines(out):
    return open(os.path.join(out, "evaluations.jsonl")).read().splitlines(keepends=True)


@pytest.mark.parametrize("edit, says", [
    (lambda ls: [ls[0], "garbage\n", *ls[1:]], "line 2 is not a JSON record"),
    (lambda ls: [ls[0], json.dumps({k: v for k, v in json.loads(ls[1]).items()
                                    if k != "key"}) + "\n", ls[2]], "line 2 lacks its 'key'"),
    (lambda ls: [ls[0], json.dumps({k: v for k, v in json.loads(ls[1]).items()
                                    if k != "failed"}) + "\n", ls[2]],
     "line 2 lacks its 'failed'"),
    (lambda ls: [ls[0], json.dumps({**json.loads(ls[1]), "run": "0123456789ab"}) + "\n",
                 ls[2]], "line 2 is a record of another run"),
    (lambda ls: [ls[0], json.dumps({"key": "abc", "design": {}, "failed": False}) + "\n",
                 ls[2]], "line 2 lacks its 'generation'"),
    (lambda ls: [ls[0], ls[0], *ls[1:]], "line 2 repeats key='g0000c000'"),
])
def test_a_damaged_log_stops_and_repair_keeps_the_good_records(good, tmp_path, edit, says):
    out = _copy(good, tmp_path)
    ls = _lines(out)
    open(os.path.join(out, "evaluations.jsonl"), "w").write("".join(edit(ls)))
    msg = _fails(out, "evaluations.jsonl", says)
    kept = 3 if "JSON" in says or "repeats" in says else 2
    assert f"--repair to keep the {kept} good records" in msg
    optimize(budget=3, out=out, repair=True, **RUN)  # and evaluates the one set aside again
    recs = load_evaluations(out)
    assert [(r["key"], r["x"], r["mse"]) for r in recs] == \
        [(r["key"], r["x"], r["mse"]) for r in good[2]]


def test_a_cut_log_keeps_its_prefix_and_a_state_it_does_not_fit_stops(good, tmp_path):
    out = _copy(good, tmp_path)
    log = os.path.join(out, "evaluations.jsonl")
    data = open(log, "rb").read()
    first = data.index(b"\n") + 1
    open(log, "wb").write(data[:first + 40])  # one record and a torn one
    msg = _fails(out, "evaluations.jsonl", "lacks 1 of the 2 records the optimiser state "
                 "was told (first g0000c001)")
    assert "--repair" in msg
    assert len(load_evaluations(out)) == 1  # the good prefix is kept
    open(log, "wb").write(b"")
    _fails(out, "evaluations.jsonl", "lacks 2 of the 2 records")


def test_the_cli_prints_one_line_and_repairs(good, tmp_path, capsys):
    out = _copy(good, tmp_path)
    open(os.path.join(out, "cma_state.pkl"), "wb").write(b"")
    argv = ["optimize", "--task", "quadratic", "--smoke", "--popsize", "2", "--seed", "3",
            "--budget", "3", "--no-progress", "--json", "--out", out]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("origami-mj: error: ")
    assert "cma_state.pkl: is empty" in err and "--repair" in err and "--out" in err
    assert main([*argv, "--repair"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["evaluations"] == 3 and "cma_state.pkl.rejected" in printed["set_aside"]
    assert main([*argv[:-1], ""]) == 2
    assert "out='' is invalid" in capsys.readouterr().err


# corrupting any file of the folder in any way: a resume works or stops with one line; a
# repair always works and keeps nothing that is not one of the run's records
_FILES = ("config.json", "evaluations.jsonl", "cma_state.pkl")
_damage = st.tuples(st.sampled_from(_FILES),
                    st.sampled_from(("cut", "garbage", "splice", "delete", "empty")),
                    st.floats(0.0, 1.0), st.binary(min_size=1, max_size=40))


@settings(max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 20)), deadline=None,
          derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damage=st.lists(_damage, min_size=1, max_size=2))
def test_any_damage_is_resumed_or_named_and_repair_keeps_only_this_runs_records(
        good, tmp_path_factory, damage):
    out = _copy(good, tmp_path_factory.mktemp("prop"))
    for name, op, where, junk in damage:
        path = os.path.join(out, name)
        if not os.path.exists(path):
            continue
        data = open(path, "rb").read()
        k = int(where * len(data))
        new = {"cut": data[:k], "garbage": junk, "splice": data[:k] + junk + data[k:],
               "empty": b""}.get(op)
        if new is None:
            os.remove(path)
        else:
            open(path, "wb").write(new)
    try:
        s = optimize(budget=1, out=out, **RUN)
        assert s["evaluations"] >= 1
    except RunFolderError as exc:
        assert "\n" not in str(exc) and os.path.basename(exc.path) in _FILES
        assert "--out" in str(exc)
    optimize(budget=1, out=out, repair=True, **RUN)
    originals = {json.dumps(r, sort_keys=True) for r in good[2]}
    kept = load_evaluations(out)
    fresh = [r for r in kept if json.dumps(r, sort_keys=True) not in originals]
    assert len(fresh) <= 1  # at most the one evaluation a repaired, emptied run makes
    assert all(r["design"]["task"] == "quadratic" and r["seed"] == 3 for r in kept)


# -- design studies ------------------------------------------------------------------------
def _study_record(i):
    d = dict(studies._base("quadratic", 5, 5), study="feedback", id=f"feedback-{i:03d}",
             reservoir_seed=i)
    return {"key": design_key(d), "id": d["id"], "study": "feedback", "design": d,
            "mse": 1e-5 * (i + 1), "failed": False, "wall_seconds": 1.0}


@pytest.mark.parametrize("edit, says", [
    (lambda ls: [ls[0], "garbage\n", ls[1]], "line 2 is not a JSON record"),
    (lambda ls: [ls[0], json.dumps({**json.loads(ls[1]), "key": "x"}) + "\n"],
     "line 2 has key='x', but its design hashes to"),
    (lambda ls: [ls[0], json.dumps({k: v for k, v in json.loads(ls[1]).items()
                                    if k != "failed"}) + "\n"], "line 2 lacks its 'failed'"),
    (lambda ls: [ls[0], json.dumps({"key": "g0000c000", "generation": 0}) + "\n", ls[1]],
     "line 2 lacks its 'design'"),
    (lambda ls: [ls[0], json.dumps({**json.loads(ls[1]), "mse": "NaN"}) + "\n"],
     "line 2 has mse='NaN'"),
])
def test_a_damaged_results_file_stops_and_repair_keeps_the_good_records(tmp_path, edit, says):
    recs = [_study_record(i) for i in range(2)]
    path = str(tmp_path / "results.jsonl")
    lines = [json.dumps(r) + "\n" for r in recs]
    open(path, "w").write("".join(edit(lines)))
    with pytest.raises(RunFolderError, match=says) as e:
        load_results(path)
    assert e.value.path == path and "--repair" in str(e.value)
    kept = run_study([r["design"] for r in recs[:1]], path, backend="serial",
                     progress=False, repair=True)  # the first is kept: nothing to compute
    assert kept == recs[:1] and os.path.exists(path + ".rejected")


def test_a_design_study_folder_of_another_run_is_refused(tmp_path, capsys):
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "reservoir_design_study", os.path.join(ROOT, "examples", "reservoir_design_study.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "study"
    out.mkdir()
    argv = ["--smoke", "--workers", "1", "--no-progress", "--out", str(out)]
    identity = {"study": "mass", "task": "quadratic", "rows": 5, "cols": 5, "base_seed": 0,
                "chi_fraction": 0.4, "smoke": True, "fields": {}}
    open_manifest(str(out / "manifest.json"), "design_study", identity, identity)
    with pytest.raises(RunFolderError, match="holds a run with study='mass', not 'stiffness'"):
        mod.main(["--study", "stiffness", *argv])
    os.remove(out / "manifest.json")
    (out / "results.jsonl").write_text(json.dumps(_study_record(0)) + "\n")
    with pytest.raises(RunFolderError, match="manifest.json: is missing, but the folder "
                                             "holds results.jsonl; rerun with --repair"):
        mod.main(["--study", "stiffness", *argv])
    with pytest.raises(ValueError, match="out='' is invalid"):
        mod.main(["--out", ""])
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples",
                                                     "reservoir_design_study.py"),
                        "--study", "stiffness", *argv], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and "--repair" in p.stderr


# -- PPO checkpoints -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    """A real (untrained) PPO model and VecNormalize saved as a CheckpointCallback does."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from origami_mj.envs import SB3VecEnv

    folder = tmp_path_factory.mktemp("ckpt")
    venv = VecNormalize(SB3VecEnv("origami_mj/KreslingCrawler-v0", 1, seed=0, nthread=0,
                                  max_episode_steps=10))
    model = PPO("MlpPolicy", venv, n_steps=32, batch_size=32, device="cpu")
    for steps in (64, 128):
        model.save(str(folder / f"ppo_crawler_{steps}_steps.zip"))
        venv.save(str(folder / f"ppo_crawler_vecnormalize_{steps}_steps.pkl"))
    venv.close()
    return folder


@pytest.mark.parametrize("which, damage, says", [
    ("zip", b"", "is not a whole SB3 model"), ("zip", "half", "is not a whole SB3 model"),
    ("zip", b"PK\x03\x04 garbage", "is not a whole SB3 model"),
    ("zip", "other-zip", "is not a whole SB3 model"),
    ("pkl", b"", "is empty"), ("pkl", "half", "cannot be unpickled"),
    ("pkl", pickle.dumps({"obs_rms": 1}), "holds a pickled dict, not a VecNormalize"),
])
def test_a_damaged_checkpoint_stops_and_repair_falls_back(checkpoint, tmp_path, which,
                                                           damage, says):
    import zipfile

    sys.path.insert(0, os.path.join(ROOT, "examples"))
    from ppo_speed import latest_checkpoint

    folder = tmp_path / "checkpoints"
    shutil.copytree(checkpoint, folder)
    path = folder / ("ppo_crawler_128_steps.zip" if which == "zip"
                     else "ppo_crawler_vecnormalize_128_steps.pkl")
    if damage == "half":
        damage = path.read_bytes()[:path.stat().st_size // 2]
    elif damage == "other-zip":
        with zipfile.ZipFile(path, "w") as z:
            z.writestr("notes.txt", "not a model")
        damage = path.read_bytes()
    path.write_bytes(damage)
    with pytest.raises(RunFolderError, match=says) as e:
        latest_checkpoint(str(folder), "ppo_crawler")
    assert e.value.path == str(path) and "resume from the newest good one, 64 steps" in str(e.value)
    steps, _, _ = latest_checkpoint(str(folder), "ppo_crawler", repair=True)
    assert steps == 64 and os.path.exists(str(path) + ".rejected")


def test_a_ppo_resume_into_another_runs_folder_or_a_bad_log_stops(tmp_path, capsys):
    pytest.importorskip("stable_baselines3")
    sys.path.insert(0, os.path.join(ROOT, "examples"))
    import train_ppo_kresling_crawler as train
    from ppo_speed import read_history

    out = tmp_path / "ppo"
    args = train.parse_args(["--smoke", "--out", str(out), "--resume"])
    out.mkdir()
    train.open_run(args, train.ENV_ID, "ppo_crawler")
    assert train.main(["--smoke", "--out", str(out), "--resume", "--seed", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "manifest.json: holds a run with seed=0, not 1" in err
    assert train.main(["--smoke", "--out", "", "--no-video"]) == 2
    assert "out='' is invalid" in capsys.readouterr().err
    log = out / "evaluations.jsonl"
    log.write_text('{"timesteps": 64, "mean_reward": 1.0}\n{"timesteps": 128}\n')
    with pytest.raises(RunFolderError, match="line 2 lacks a finite 'mean_reward'"):
        read_history(str(log))
    assert [r["timesteps"] for r in read_history(str(log), repair=True)] == [64]


def test_a_folder_written_before_the_manifest_resumes(tmp_path):
    """The committed runs (config.json without kind or schema, records without run ids)
    resume as they are, and new records get the run's id."""
    src = os.path.join(ROOT, "benchmarks", "results", "optimize_crawler_random")
    out = str(tmp_path / "legacy")
    shutil.copytree(src, out)
    before = load_evaluations(out)
    config = json.load(open(os.path.join(out, "config.json")))
    assert "kind" not in config and not any("run" in r for r in before)
    s = optimize("crawler-speed", len(before), out, seed=config["seed"],
                 popsize=config["popsize"], search="random", progress=False)
    assert s["evaluations"] == len(before) and load_evaluations(out) == before
    with pytest.raises(RunFolderError, match="holds a run with seed=0, not 1"):
        optimize("crawler-speed", len(before), out, seed=1, popsize=config["popsize"],
                 search="random", progress=False)
