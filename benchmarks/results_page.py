"""RESULTS.md: the current numbers, generated from the committed result files.

    .venv/bin/python benchmarks/results_page.py            # check: exit 1 if RESULTS.md differs
    .venv/bin/python benchmarks/results_page.py --write    # rewrite RESULTS.md

Each row reads one number (or a few) from one file in ``benchmarks/results/`` and states
the command that wrote the file, the commit, the MuJoCo version and the machine. A file
written since results record their provenance (``origami_mj.provenance``) gives them
itself; for an older file they are derived, and marked so: the commit is the last one that
changed the file (``git log -1 -- FILE``), the MuJoCo version the one pyproject.toml pins at
that commit, and the machine the shared 2-core machine that the lab log states for every
run. Each topic links to the lab log's section with the story behind its numbers.
``tests/test_results_page.py`` checks that RESULTS.md is what this script writes.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from typing import Callable

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RESULTS = os.path.join(HERE, "results")
PAGE = os.path.join(ROOT, "RESULTS.md")
LAB_LOG = os.path.join(ROOT, "docs", "lab-log.md")
PY = ".venv/bin/python benchmarks/"
CLI = ".venv/bin/origami-mj "
DERIVED = "\u2020"  # marks a field derived from git, not recorded by the run


@dataclass
class Row:
    what: str
    file: str                       # relative to benchmarks/results
    value: Callable[[object], str]  # the file's content -> the number(s), formatted
    command: str
    section: str = ""  # a lab-log heading with this row's story, beside the topic's


@dataclass
class Topic:
    title: str
    section: str  # a heading of the lab log, verbatim
    rows: list


def load(rel: str):
    """A result file's content: JSON, or a list of records for JSONL."""
    path = os.path.join(RESULTS, rel)
    with open(path) as f:
        if rel.endswith(".jsonl"):
            return [json.loads(line) for line in f if line.strip()]
        return json.load(f)


def _git(*args) -> str:
    res = subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True,
                         check=True)
    return res.stdout.strip()


@functools.lru_cache(maxsize=None)
def _pinned_mujoco(commit: str) -> str:
    text = _git("show", f"{commit}:pyproject.toml")
    return re.search(r'"mujoco==([0-9.]+)"', text).group(1)


def provenance(rel: str, data) -> tuple[str, str, str]:
    """(commit, MuJoCo version, machine) of a result file, derived ones marked."""
    rec = data[-1] if isinstance(data, list) and data and isinstance(data[-1], dict) else data
    p = rec.get("provenance") if isinstance(rec, dict) else None
    if isinstance(p, dict):
        return p["commit"], p["mujoco"], f"{p['cores']} core{'' if p['cores'] == 1 else 's'}"
    commit = _git("log", "-1", "--format=%h", "--", os.path.join(RESULTS, rel))
    if not commit:
        raise ValueError(f"{rel} is not committed: commit it before generating RESULTS.md")
    return commit + DERIVED, _pinned_mujoco(commit) + DERIVED, "2 cores" + DERIVED


def slug(heading: str) -> str:
    """The anchor MkDocs and GitHub give a heading (lower case, punctuation dropped)."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def _headings() -> set[str]:
    with open(LAB_LOG) as f:
        return {m.group(1).strip() for m in re.finditer(r"^#+ (.+)$", f.read(), re.M)}


# formatting helpers: the page shows what the lab log's tables show
def e1(v: float) -> str:
    return f"{v:.1e}".replace("e-0", "e-")


def x1(v: float) -> str:
    return f"{v:.1f}x"


def mm(v: float) -> str:
    return f"{1e3 * v:.1f} mm"


def mm_s(v: float) -> str:
    return f"{1e3 * v:.2f} mm/s"


def _preset(name):
    return lambda d: (f"{x1(d['presets'][name]['real_time_factor'])} real time, "
                      f"{e1(d['presets'][name]['max_error_rad'])} rad over 2 s")


def _best(rel_mse):
    ok = [r["mse"] for r in load(rel_mse) if not r["failed"] and r["mse"] is not None]
    return min(ok)


def _optimized(study: str):
    def value(d):
        random = _best(f"{study}/results.jsonl")
        return (f"best MSE {e1(d['best_mse'])} after {d['evaluations']} evaluations; "
                f"best of 72 random designs {e1(random)} ({x1(random / d['best_mse'])} lower)")
    return value


def _optimized_speed(random_rel: str):
    def value(d):
        ok = [r["speed"] for r in load(random_rel) if not r["failed"] and r["speed"] is not None]
        return (f"best {mm_s(d['best_speed'])} after {d['evaluations']} evaluations; "
                f"best of {len(load(random_rel))} random designs {mm_s(max(ok))}")
    return value


def _opt_cmd(task, budget, out, extra=""):
    return (f"{CLI}optimize --task {task} --budget {budget} {extra}--seed 0 "
            f"--out benchmarks/results/{out} --json")


def _esn(task):
    def value(d):
        t = d["tasks"][task]
        best = _best(f"study_feedback{'' if task == 'quadratic' else '_' + task}/results.jsonl")
        return (f"ESN untuned {e1(t['untuned']['median'])}, tuned {e1(t['tuned_k5']['median'])}; "
                f"origami median design {e1(t['origami']['median'])}, best {e1(best)}")
    return value


def _learning(key):
    def value(d):
        s = d[key]
        goal = s["goal_speed"]
        steady = [x["steady_speed"] for x in s["seeds"] if x.get("steady_speed") is not None]
        after = (f"; after the training horizon {1e3 * min(steady):.2f}-"
                 f"{1e3 * max(steady):.2f} mm/s" if steady else "")
        return (f"PPO {mm_s(s['final_speed_mean'])} (mean of {len(s['seeds'])} seeds, "
                f"{s['seeds_at_goal']} at the goal){after}; goal {mm_s(goal)}")
    return value


def _env(env):
    def value(d):
        r = d["envs"][env]
        rtf = "" if r["real_time_factor"] is None else f", {x1(r['real_time_factor'])} real time"
        return (f"{r['env_steps_per_s']:.0f} steps/s{rtf}; "
                f"{r['ratio_to_reference']:.2e} of the reference model's "
                f"{d['reference']['steps_per_s'] / 1e3:.0f}k steps/s")
    return value


def _vector(env):
    def value(d):
        r = next(r for r in d["results"] if r["env"] == env)
        return (f"{r['thread_speedup']['median']:.2f}x on 2 threads "
                f"(bare C stepping {r['raw_thread_speedup']['median']:.2f}x), N = {r['num_envs']}")
    return value


def _gait(label):
    def value(rows):
        r = next(r for r in rows if r["label"] == label)
        return f"{r['speed_body_lengths_per_s']:.3f} body lengths/s ({mm_s(r['mean_speed'])})"
    return value


def _fps(config):
    return lambda d: f"{next(r['fps'] for r in d['rows'] if r['config'] == config):.1f} frames/s"


def _catch(dt):
    def value(d):
        c = d["catches"][dt]
        if c["default"]["raised"]:
            return (f"DivergenceError at t = {c['default']['time']:.3f} s "
                    f"({c['default']['reason']}); unwatched: bar strain {c['off']['max_strain']:.2f}")
        return f"runs clean (max bar strain {c['off']['max_strain']:.3f})"
    return value


def _reduced_env_steps(records):
    d = records[-1]["variants"]
    lat, red = d["lattice"], d["reduced"]
    return (f"lattice {lat['median']:.1f}, reduced {red['median']:.0f} steps/s "
            f"({red['median'] / lat['median']:.0f}x; ratios to the reference model "
            f"{lat['ratio_to_reference']:.2e} and {red['ratio_to_reference']:.2e})")


def _reduced_gaits(records):
    r = [r for r in records if r["key"] == "calibrated"][-1]["gaits"]
    return "; ".join(f"{g} {r[g]['speed_error']:+.1%}, {r[g]['heading_error_deg']:+.1f} deg"
                     for g in ("trot", "walk", "bound"))


def _reduced_closed_loop(records):
    by = {r["gait"]: r for r in records}
    return ", ".join(f"{g} {by[g]['speed_body_lengths_per_s']:.3f}"
                     for g in ("trot", "walk", "bound")) + " body lengths/s"


def _transfer(records):
    """Each PPO seed's policy on the lattice, by configuration (the run folder's parent):
    its speed after the start-up, or its fall."""
    out = []
    for r in records:
        if r["model"] != "lattice" or "seed" not in r["policy"] or "replayed" in r["policy"]:
            continue
        config, seed = r["policy"].rstrip("/").split("/")[-2:]
        out.append(f"{config} {seed}: " + (r["terminated_by"] if r["terminated_by"]
                                           else f"{r['steady_speed_mm_per_s']:+.2f} mm/s"))
    return "; ".join(out)


VECTOR_CMD = (f"{PY}vector_throughput.py --envs KreslingCrawler-v0 CompliantCrawler-v0 "
              "MiuraReservoir-v0 MiuraCrawler-v0 OrigamiManipulator-v0 --num-envs 64 --rounds 9 "
              "--steps 4 --json benchmarks/results/vector_step_end/five_n64_b.json")

TOPICS = [
    Topic("Lattice speed and accuracy (9 x 9 Table 5.1 sheet, 2 s, one core)",
          "Lattice core: the 9x9 Table 5.1 baseline", [
              Row("preset `fast` (Euler, 0.4 ms)", "lattice_speed.json", _preset("fast"),
                  f"{PY}lattice_speed.py"),
              Row("preset `balanced` (RK4, 0.5 ms)", "lattice_speed.json", _preset("balanced"),
                  f"{PY}lattice_speed.py"),
              Row("preset `reference` (RK4, 0.1 ms)", "lattice_speed.json",
                  _preset("reference"), f"{PY}lattice_speed.py"),
              Row("hinge overhead on a step (Euler / RK4)", "lattice_speed.json",
                  lambda d: " / ".join(f"+{100 * d['step_cost_us'][k]['hinge_overhead']:.0f} %"
                                       for k in ("Euler", "RK4")), f"{PY}lattice_speed.py"),
              Row("divergence watch, cost per step (RK4 0.5 ms / Euler 0.4 ms)",
                  "watch_cost.json",
                  lambda d: " / ".join(f"{100 * d['results'][k]['watch_cost']:+.1f} %"
                                       for k in ("RK4 0.5 ms", "Euler 0.4 ms")),
                  f"{PY}watch_cost.py"),
          ]),
    Topic("Against the dissertation's code", "Against the dissertation's MATLAB code (GNU Octave)", [
        Row("one simulated second: Octave (appendix code) / origami_mj, Euler 0.4 ms",
            "lattice_speed.json",
            lambda d: (f"{d['vs_octave']['octave_cpu_s_per_sim_s'][0]:.0f}-"
                       f"{d['vs_octave']['octave_cpu_s_per_sim_s'][1]:.0f} s / "
                       f"{d['vs_octave']['ours_s_per_sim_s']:.3f} s: "
                       f"{d['vs_octave']['speedup_range'][0]:.0f}-"
                       f"{d['vs_octave']['speedup_range'][1]:.0f}x faster"),
            f"{PY}lattice_speed.py"),
        Row("the same equations in numpy, scipy RK45 at rtol 1e-3 (0.2 s)", "anchors.json",
            lambda d: (f"{x1(d['rows']['numpy/scipy solve_ivp RK45 rtol=0.001']['relative_to_origami_mj'])}"
                       " slower than origami_mj"), "cd benchmarks && ../.venv/bin/python anchors.py"),
    ]),
    Topic("Each robot's gait", "Kresling crawler", [
        Row("Kresling crawler, gait per 4 s cycle (RK4, 25 us)", "crawler_accuracy.json",
            lambda d: f"{mm(d['reference']['gait'][-1])} per cycle", f"{PY}crawler_accuracy.py"),
        Row("Kresling crawler, preset `fast` against RK4", "crawler_accuracy.json",
            lambda d: (f"gait within {mm(d['presets']['fast']['gait_error_m'])}, "
                       f"{d['presets']['fast']['real_time_factor']:.0f}x real time"),
            f"{PY}crawler_accuracy.py"),
        Row("compliant crawler (bidirectional), forward / backward per 8 s cycle",
            "compliant_accuracy.json",
            lambda d: " / ".join(f"{1e3 * d['runs'][k]['gait'][-1]:+.1f} mm" for k in
                                 ("forward/RK4/2.5e-05", "backward/RK4/2.5e-05")),
            f"{PY}compliant_accuracy.py", "Compliant crawler: accuracy against time"),
        Row("Miura crawler, closed loop, 60 s", "crawler_turning.json",
            lambda d: (f"{d['levers'][0]['travel_mm_per_min']:.1f} mm/min, heading drift "
                       f"{d['levers'][0]['heading_deg_per_min']:.1f} deg/min"),
            f"{PY}crawler_turning.py --part levers --json", "Miura crawler: turning"),
        Row("quadruped, closed-loop trot / walk / bound, 20 s", "quadruped_walking_gaits.jsonl",
            lambda d: "; ".join(_gait(f"closed loop: {g}")(d) for g in ("trot", "walk", "bound")),
            f"{PY}quadruped_walking.py gaits", "Closed loops (the CLI's runs)"),
        Row("manipulator, 4 mm circle at 0.5 Hz over 600 s", "manipulator/steady.json",
            lambda d: (f"tip RMS error {1e6 * d['tip_rms_error']:.0f} um "
                       f"({100 * d['relative_error']:.2f} % of the path)"),
            f"nice -n 10 {PY}manipulator.py steady", "Steady over 600 s; the figure-eight; the switch"),
    ]),
    Topic("Env throughput (single env, one core, uniform random actions)",
          "Env steps per second of every env: the ground robots fast (issue 31)", [
        Row(env.split("/")[1], "env_steps.json", _env(env), f"{PY}env_steps.py")
        for env in ("origami_mj/MiuraReservoir-v0", "origami_mj/KreslingCrawler-v0",
                    "origami_mj/CompliantCrawler-v0", "origami_mj/MiuraCrawler-v0",
                    "origami_mj/OrigamiQuadruped-v0", "origami_mj/OrigamiManipulator-v0",
                    "origami_mj/OrigamiSheet-v0")
    ]),
    Topic("Fast quadruped: the reduced model (OrigamiQuadruped-v0, model='reduced')",
          "A reduced quadruped calibrated to the lattice (issue 31, the quadruped half, continued)", [
              Row("env steps/s, one process, one core: lattice / reduced",
                  "quadruped_reduced_env_steps.jsonl", _reduced_env_steps,
                  f"{PY}quadruped_reduced_checks.py env_steps"),
              Row("teacher-forced gaits, 20 s, friction 0.4: speed and heading against the "
                  "lattice's", "quadruped_reduced_table.jsonl", _reduced_gaits,
                  f"{PY}quadruped_reduced_checks.py table"),
              Row("reservoir closed loop on the reduced model, 20 s",
                  "quadruped_reduced_closed_loop.jsonl", _reduced_closed_loop,
                  f"{PY}quadruped_reduced_checks.py closed_loop"),
              Row("PPO from scratch on the reduced model, 3 seeds of ~1070 s",
                  "learning_curves/summary.json", _learning("quadruped_reduced"),
                  f"nice -n 10 {PY}learning_curves.py --envs quadruped_reduced --seeds 0,1,2",
                  "PPO from scratch on the reduced quadruped, and its policies on the lattice "
                  "(issue 31, item 3)"),
              Row("those policies, those of the recalibrated model (_wide, _box1, _slow) and "
                  "the _wide ones fine-tuned on the lattice (quadruped_finetune), run on the "
                  "lattice, 16 s (speed after 8 s)",
                  "quadruped_reduced_transfer.jsonl", _transfer,
                  f"{PY}quadruped_policy_transfer.py "
                  "out/learning_curves/quadruped_reduced{,_wide,_box1,_slow}/seed{0,1,2} "
                  "--teacher-scales none --replay",
                  "PPO from scratch on the reduced quadruped, and its policies on the lattice "
                  "(issue 31, item 3)"),
          ]),
    Topic("Native vector envs: thread speedup (shared machine, other tenants present)",
          "The other envs, N = 256, and the targets", [
              Row(env, "vector_step_end/five_n64_b.json", _vector(env), VECTOR_CMD)
              for env in ("KreslingCrawler-v0", "CompliantCrawler-v0", "MiuraReservoir-v0",
                          "MiuraCrawler-v0", "OrigamiManipulator-v0")
          ]),
    Topic("Learning curves (PPO, native vector env)", "Learning curves (issue 15, item 4)", [
        Row("KreslingCrawler-v0, 16 s episodes, entropy 0.01", "learning_curves/summary.json",
            _learning("kresling_ent"), f"{PY}learning_curves.py --plot-only"),
        Row("MiuraCrawler-v0, 200 s of training (the env's default: 10 ms step, elliptic cone)",
            "learning_curves/summary.json", _learning("miura_fast"),
            f"nice -n 10 {PY}learning_curves.py --envs miura_fast --seeds 0,1,2"),
        Row("OrigamiQuadruped-v0 from scratch (gait clock)", "learning_curves/summary.json",
            _learning("quadruped_phase"), f"{PY}learning_curves.py --plot-only"),
        Row("OrigamiQuadruped-v0 cloned from the teacher, then PPO", "learning_curves/summary.json",
            _learning("quadruped_bc"), f"{PY}learning_curves.py --plot-only"),
        Row("OrigamiQuadruped-v0 (the lattice): PPO from scratch on the reduced model (7 min), "
            "then 10-17 min of PPO on the lattice", "learning_curves/summary.json",
            _learning("quadruped_finetune"),
            f"nice -n 10 {PY}learning_curves.py --envs quadruped_finetune --seeds 0,1,2",
            "PPO on the lattice quadruped: pretrained on the reduced model, fine-tuned on the "
            "lattice (issue 31, item 3, continued)"),
    ]),
    Topic("Design optimisation against random search", "Design optimisation with CMA-ES (issue 16)", [
        Row("quadratic limit cycle, CMA-ES", "optimize_quadratic/report.json",
            _optimized("study_feedback"),
            _opt_cmd("quadratic", 300, "optimize_quadratic", "--workers 2 --popsize 12 ")),
        Row("Van der Pol, CMA-ES, robust objective", "optimize_vanderpol_robust/report.json",
            _optimized("study_feedback_vanderpol"),
            _opt_cmd("vanderpol", 300, "optimize_vanderpol_robust",
                     "--robust --workers 2 --popsize 12 ")),
        Row("Lissajous, CMA-ES, robust objective", "optimize_lissajous_robust/report.json",
            _optimized("study_feedback_lissajous"),
            _opt_cmd("lissajous", 72, "optimize_lissajous_robust",
                     "--robust --workers 2 --popsize 12 "),
            "Design optimisation: Lissajous and output modulation (issue 16, continued)"),
        Row("output modulation, CMA-ES", "optimize_modulation/report.json",
            _optimized("study_feedback_modulation"),
            _opt_cmd("modulation", 72, "optimize_modulation", "--workers 2 --popsize 12 ")),
        Row("quadruped speed, CMA-ES", "optimize_quadruped/report.json",
            _optimized_speed("optimize_quadruped_random/evaluations.jsonl"),
            _opt_cmd("quadruped-speed", 40, "optimize_quadruped", "--workers 1 --popsize 8 "),
            "quadruped-speed: CMA-ES 3.2x the issue 9 trot"),
    ]),
    Topic("The ESN comparison (closed-loop MSE of the first 10 s, medians over 5 seeds)",
          "ESN baseline: ReservoirPy tuned by CMA-ES, against the origami (issue 16)", [
              Row(task, "esn_baseline/summary.json", _esn(task),
                  f"{PY}esn_baseline.py --tasks quadratic vanderpol lissajous --json")
              for task in ("quadratic", "vanderpol", "lissajous")
          ] + [Row("modulation", "esn_baseline/summary.json", _esn("modulation"),
                   f"{PY}esn_baseline.py --tasks modulation --search-seeds 1 5:300 --json")]),
    Topic("Rendering (640 x 480, software GL)", "Rendering: frames per second at 640x480", [
        Row(cfg, "render_fps.json", _fps(cfg), f"{PY}render_fps.py")
        for cfg in ("floor + sky + role colours (default)", "strain colouring",
                    "+ shadows + 4x AA (--quality high)", "default + time stamp + live plot")
    ]),
    Topic("Reliability", "What the per-step divergence watch costs", [
        Row(f"Euler at {1e3 * float(dt):g} ms (stable step ~0.44 ms)", "watch_cost.json",
            _catch(dt), f"{PY}watch_cost.py") for dt in ("0.0005", "0.00047", "0.0004")
    ] + [
        Row("quadruped trot over 600 s of closed loop", "quadruped_walking_long.jsonl",
            lambda d: (f"{d[-1]['speed_body_lengths_per_s']:.3f} body lengths/s; phase-aligned "
                       f"MSE per minute {min(w['mse_phase_aligned'] for w in d[-1]['mse_windows']):.3f}-"
                       f"{max(w['mse_phase_aligned'] for w in d[-1]['mse_windows']):.3f}"),
            f"{PY}quadruped_walking.py long", "600 s of closed loop (Fig. 5.12's length)"),
    ]),
]


def _cell(s: str) -> str:
    return s.replace("|", "\\|")


def render() -> str:
    """The page's text."""
    headings = _headings()
    lines = ["# Results: the current numbers", "",
             "Generated by `benchmarks/results_page.py` from the committed files in "
             "`benchmarks/results/` (do not edit by hand; `--write` regenerates it, "
             "`tests/test_results_page.py` checks it). The story behind each number, with "
             "the runs that led to it, is in the [lab log](docs/lab-log.md). Absolute "
             "timings come from a shared machine and drift by ~10 % between runs; ratios "
             "within one run are the reliable part.", "",
             f"{DERIVED} derived, not recorded by the run (files from before results recorded "
             "their provenance): the commit is the last one that changed the file, the "
             "MuJoCo version the one pinned at that commit, the machine the shared 2-core "
             "machine the lab log states for its runs.", ""]
    for topic in TOPICS:
        sections = list(dict.fromkeys([topic.section] + [r.section for r in topic.rows
                                                          if r.section]))
        for sec in sections:
            if sec not in headings:
                raise ValueError(f"topic {topic.title!r}: the lab log has no heading {sec!r}")
        story = ", ".join(f"[{sec}](docs/lab-log.md#{slug(sec)})" for sec in sections)
        lines += [f"## {topic.title}", "", f"The story in the lab log: {story}.", "",
                  "| what | number | command | file | commit | MuJoCo | machine |",
                  "|---|---|---|---|---|---|---|"]
        for row in topic.rows:
            data = load(row.file)
            commit, mj, machine = provenance(row.file, data)
            lines.append("| " + " | ".join(_cell(c) for c in (
                row.what, row.value(data), f"`{row.command}`", f"`{row.file}`", commit, mj,
                machine)) + " |")
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write", action="store_true", help="rewrite RESULTS.md")
    args = ap.parse_args(argv)
    text = render()
    if args.write:
        sys.path.insert(0, ROOT)
        from origami_mj.atomic import atomic_write_text

        atomic_write_text(PAGE, text)
        return 0
    try:
        with open(PAGE) as f:
            old = f.read()
    except FileNotFoundError:
        old = ""
    if old != text:
        print("RESULTS.md differs from the result files: run benchmarks/results_page.py --write")
        return 1
    print("RESULTS.md is current")
    return 0


if __name__ == "__main__":
    sys.exit(main())
