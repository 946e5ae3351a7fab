"""The README's and the docs' numbers, regenerated from the commands printed beside them.

    .venv/bin/python benchmarks/readme_numbers.py            # check: exit 1 on drift
    .venv/bin/python benchmarks/readme_numbers.py --write    # rewrite the README's numbers
    .venv/bin/python benchmarks/readme_numbers.py --only compliant_backward

Each claim names the sentence (a regular expression whose groups are the numbers) in the
README or in the docs page it moved to (``DOCS``),
the ``origami-mj ... --json`` command that prints them and how each number is read off
its output, with the README's formatting. ``--write`` puts the fresh values in place
(atomically, in each file); the check compares the formatted strings, so a claim drifts when the
command no longer prints what the README says at the README's precision.
``tests/test_readme.py`` checks that every claim still finds its sentence and re-runs the
quick ones.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from statistics import median
from typing import Callable

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
README = os.path.join(ROOT, "README.md")


def _mm(v: float) -> str:
    return f"{1e3 * v:+.0f}"


def _mm1(v: float) -> str:
    return f"{1e3 * v:.1f}"


def _e(v: float) -> str:
    return f"{v:.1e}".replace("e-0", "e-")


def _per_cycle(o: dict) -> float:
    # the per-cycle gait: the median of the cycles' gait lengths (the first cycle starts
    # from the initial state and may differ)
    return median(o["gait_lengths"])


@dataclass
class Claim:
    name: str
    pattern: str  # regex over the README; each group is one number
    argv: list    # origami-mj arguments (the README's command, with --json)
    read: list    # one (function of the JSON output -> number, formatter) per group
    quick: bool = False  # seconds, not minutes: the tests re-run it

    def values(self) -> list[str]:
        out = run(self.argv)
        return [fmt(get(out)) for get, fmt in self.read]


def run(argv: list) -> dict:
    exe = os.path.join(os.path.dirname(sys.executable), "origami-mj")
    res = subprocess.run([exe, *argv], capture_output=True, text=True, check=True)
    return json.loads(res.stdout)


CLAIMS = [
    Claim("kresling_crawler_gait", r"it gains ~(\d+\.\d) mm per\s+cycle at 4 s per cycle",
          ["robot", "kresling-crawler", "--cycles", "3", "--json"],
          [(lambda o: _per_cycle(o), _mm1)], quick=True),
    Claim("compliant_per_direction",
          r"the Cycle-1 design moves ([+-]\d+) mm per cycle, the Cycle-2 design ([+-]\d+) mm",
          None, []),  # two commands: filled in below
    Claim("compliant_bidirectional",
          r"Cycle-1's length range \(([+-]\d+) mm per\s+cycle\) or Cycle-2's \(([+-]\d+) mm "
          r"per cycle", None, []),
    Claim("miura_crawler", r"crawler crawls ([+-]\d+) mm in 60 s of closed loop "
          r"\((\d\.\d+) body lengths/s\) at MSE\s+(\d\.\de-\d+)",
          ["robot", "crawler", "--seconds", "60", "--json"],
          [(lambda o: o["displacement"], _mm),
           (lambda o: o["speed_body_lengths_per_s"], lambda v: f"{v:.3f}"),
           (lambda o: o["mse"], _e)]),
    Claim("quadruped_gaits", r"trot (\d\.\d+) body lengths/s \((\d\.\d) mm/s\),\s+walk "
          r"(\d\.\d+), bound (\d\.\d+)", None, []),  # three commands: below
]


class TwoRuns(Claim):
    """A claim whose two numbers come from two commands."""

    def __init__(self, name, pattern, argvs, get, fmt):
        super().__init__(name, pattern, argvs[0], [])
        self.argvs, self.get, self.fmt = argvs, get, fmt

    def values(self) -> list[str]:
        return [self.fmt(self.get(run(a))) for a in self.argvs]


CLAIMS[1] = TwoRuns(CLAIMS[1].name, CLAIMS[1].pattern,
                    [["robot", "compliant-crawler", "--direction", d, "--json"]
                     for d in ("forward", "backward")], _per_cycle, _mm)
CLAIMS[2] = TwoRuns(CLAIMS[2].name, CLAIMS[2].pattern,
                    [["crawl", "compliant", "--design", "bidirectional", "--direction", d,
                      "--json"] for d in ("forward", "backward")], _per_cycle, _mm)


class ManyRuns(Claim):
    """A claim whose numbers come from several commands: (argv, [(get, fmt), ...]) each."""

    def __init__(self, name, pattern, runs):
        super().__init__(name, pattern, runs[0][0], [])
        self.runs = runs

    def values(self) -> list[str]:
        out = []
        for argv, reads in self.runs:
            o = run(argv)
            out += [fmt(get(o)) for get, fmt in reads]
        return out


def _bl(v: float) -> str:
    return f"{v:.3f}"


CLAIMS[4] = ManyRuns(CLAIMS[4].name, CLAIMS[4].pattern, [
    (["robot", "quadruped", "--gait", "trot", "--json"],
     [(lambda o: o["speed_body_lengths_per_s"], _bl),
      (lambda o: o["mean_speed"], _mm1)]),
    (["robot", "quadruped", "--gait", "walk", "--json"],
     [(lambda o: o["speed_body_lengths_per_s"], _bl)]),
    (["robot", "quadruped", "--gait", "bound", "--json"],
     [(lambda o: o["speed_body_lengths_per_s"], _bl)]),
])

CLAIMS.append(TwoRuns(
    "miura_crawler_turn", r"`--turn left` / `right`\s+turn it ([+-]\d+\.\d) / ([+-]\d+\.\d) "
    r"deg in 60 s",
    [["robot", "crawler", "--turn", t, "--seconds", "60", "--json"] for t in ("left", "right")],
    lambda o: o["heading_change_deg"], lambda v: f"{v:+.1f}"))


class ScriptRun(ManyRuns):
    """A claim whose numbers benchmarks/ scripts print with --json (not the CLI): here the
    ESN baseline, whose committed results make each rerun a summary (seconds)."""

    def values(self) -> list[str]:
        out, seen = [], {}
        for argv, reads in self.runs:
            if tuple(argv) not in seen:
                res = subprocess.run([sys.executable, os.path.join(HERE, argv[0]), *argv[1:]],
                                     capture_output=True, text=True, check=True)
                seen[tuple(argv)] = json.loads(res.stdout)
            out += [fmt(get(seen[tuple(argv)])) for get, fmt in reads]
        return out


def _esn(task, config):
    return lambda o: o["tasks"][task][config]["median"]


_N = r"(\d\.\de-\d+)"
_CYCLES = ("quadratic", "vanderpol", "lissajous")
CLAIMS.append(ScriptRun(
    "esn_baseline",  # the README wraps lines anywhere: any whitespace between the words
    r"\s+".join(["untuned", r"\(the", "hand-picked", r"settings\):", "quadratic", _N + ",",
                 "Van", "der", "Pol", _N + ",", "Lissajous", _N + ",", "modulation", _N + ";",
                 "tuned", "by", "CMA-ES", r"\(300", "evaluations", "per", r"task\):", _N + ",",
                 _N, "and", _N, r"\(60", "settings,", "each", "scored", "on", "5", r"networks\),",
                 "modulation", _N]),
    [(["esn_baseline.py", "--tasks", *_CYCLES, "--json"],
      [(_esn(t, "untuned"), _e) for t in _CYCLES]),
     (["esn_baseline.py", "--tasks", "modulation", "--search-seeds", "1", "5:300", "--json"],
      [(_esn("modulation", "untuned"), _e)]),
     (["esn_baseline.py", "--tasks", *_CYCLES, "--json"],
      [(_esn(t, "tuned_k5"), _e) for t in _CYCLES]),
     (["esn_baseline.py", "--tasks", "modulation", "--search-seeds", "1", "5:300", "--json"],
      [(_esn("modulation", "tuned_k5"), _e)])]))


def _optimize(task: str, budget: int, robust: bool = False, popsize: int = 12,
              workers: int = 2, name: str | None = None) -> list:
    # the committed CMA-ES runs (in results/optimize_<name>[_robust]): a budget equal to
    # the records' count evaluates nothing
    out = f"optimize_{name or task}" + ("_robust" if robust else "")
    return ["optimize", "--task", task, "--budget", str(budget), "--workers", str(workers),
            "--popsize", str(popsize), "--seed", "0", "--out",
            os.path.join(HERE, "results", out), "--json"] + (["--robust"] if robust else [])


CLAIMS.append(ManyRuns(
    "optimized_designs",
    r"\s+".join([r"benchmarks/results/optimize_quadratic", "--json`", "prints", "best_mse",
                  _N + ",", r"\d+(?:\.\d)?x"]) + r"[\s\S]*?" + r"\s+".join(
        [r"benchmarks/results/optimize_vanderpol_robust`", "prints", _N + ","]),
    [(_optimize("quadratic", 300), [(lambda o: o["best_mse"], _e)]),
     (_optimize("vanderpol", 300, robust=True), [(lambda o: o["best_mse"], _e)])]))


CLAIMS.append(ManyRuns(
    "optimized_designs_72",
    r"\s+".join([r"benchmarks/results/optimize_lissajous_robust`", "prints", _N]) + r"[\s\S]*?"
    + r"\s+".join([r"benchmarks/results/optimize_modulation`", "prints", _N]),
    [(_optimize("lissajous", 72, robust=True), [(lambda o: o["best_mse"], _e)]),
     (_optimize("modulation", 72), [(lambda o: o["best_mse"], _e)])]))


CLAIMS.append(ManyRuns(
    "optimized_quadruped",
    r"\s+".join([r"benchmarks/results/optimize_quadruped", "--json`", "prints", "best_speed",
                 r"(\d\.\d{4})", "m/s"]),
    [(_optimize("quadruped-speed", 40, popsize=8, workers=1, name="quadruped"),
      [(lambda o: o["best_speed"], lambda v: f"{v:.4f}")])]))


class ResultFile(Claim):
    """A claim read from a committed result file that a benchmark script writes (the README
    names the script beside the number): ``read`` takes the file's JSON."""

    def __init__(self, name, pattern, path, read):
        super().__init__(name, pattern, [], read, quick=True)
        self.path = path

    def values(self) -> list[str]:
        with open(os.path.join(HERE, "results", self.path)) as f:
            out = json.load(f)
        return [fmt(get(out)) for get, fmt in self.read]


_ENVS = ("MiuraReservoir-v0", "KreslingCrawler-v0", "CompliantCrawler-v0", "MiuraCrawler-v0",
         "OrigamiQuadruped-v0", "OrigamiManipulator-v0", "OrigamiSheet-v0")
CLAIMS.append(ResultFile(  # the README's env table, steps/s column (benchmarks/env_steps.py)
    "env_steps_per_s",
    r"[\s\S]*?".join(rf"`origami_mj/{e}` \|(?:[^|\n]*\|){{3}} (\d+) \|" for e in _ENVS),
    "env_steps.json",
    [((lambda o, e=e: o["envs"][f"origami_mj/{e}"]["env_steps_per_s"]), lambda v: f"{v:.0f}")
     for e in _ENVS]))

#: claims whose sentence moved from the README to a docs page (path from the repository root)
DOCS = {
    "kresling_crawler_gait": "docs/guide/robots/kresling-crawler.md",
    "compliant_per_direction": "docs/guide/robots/compliant-crawler.md",
    "compliant_bidirectional": "docs/guide/robots/compliant-crawler.md",
    "miura_crawler": "docs/guide/robots/miura-crawler.md",
    "miura_crawler_turn": "docs/guide/robots/miura-crawler.md",
    "quadruped_gaits": "docs/guide/robots/quadruped.md",
    "esn_baseline": "docs/guide/reservoir.md",
    "optimized_designs": "docs/guide/optimize.md",
    "optimized_designs_72": "docs/guide/optimize.md",
    "optimized_quadruped": "docs/guide/optimize.md",
}


def doc_of(claim: Claim) -> str:
    """The file that holds the claim's sentence: the README, or the docs page in ``DOCS``."""
    return os.path.join(ROOT, DOCS[claim.name]) if claim.name in DOCS else README


def find(text: str, claim: Claim) -> re.Match:
    hits = list(re.finditer(claim.pattern, text))
    if len(hits) != 1:
        raise ValueError(f"claim {claim.name!r}: its sentence in {doc_of(claim)} matches {len(hits)} "
                         f"times (pattern {claim.pattern!r}), must match once")
    return hits[0]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write", action="store_true", help="rewrite the numbers in place")
    ap.add_argument("--only", action="append", help="claim name (repeatable)")
    ap.add_argument("--quick", action="store_true", help="only the claims that take seconds")
    args = ap.parse_args(argv)
    texts = {}
    drift = 0
    for claim in CLAIMS:
        if (args.only and claim.name not in args.only) or (args.quick and not claim.quick):
            continue
        path = doc_of(claim)
        if path not in texts:
            with open(path) as f:
                texts[path] = f.read()
        text = texts[path]
        m = find(text, claim)
        fresh = claim.values()
        old = list(m.groups())
        same = fresh == old
        drift += not same
        where = os.path.relpath(path, ROOT)
        print(f"{claim.name}: {where} {old}, now {fresh}{'' if same else '  <- drift'}")
        if not same and args.write:
            start, end = m.span()
            piece = text[start:end]
            for k in range(len(old) - 1, -1, -1):  # right to left keeps the offsets
                a, b = m.span(k + 1)
                piece = piece[:a - start] + fresh[k] + piece[b - start:]
            texts[path] = text[:start] + piece + text[end:]
    if args.write:
        from origami_mj.atomic import atomic_write_text

        for path, text in texts.items():
            atomic_write_text(path, text)
    return 1 if drift and not args.write else 0


if __name__ == "__main__":
    sys.exit(main())
