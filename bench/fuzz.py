"""Fuzz: every loader fed thousands of hostile inputs (errand_lab.fuzz's targets, the same the
suite runs 30 to 150 of): mutated office, scenario and MDP files, damaged bags, sequences of task
requests. Each input must load (within range) or be refused by the loader's own error naming
the file and key path; anything else is a failure, and the first falsifying input found is kept
in the JSON. Reports per target the inputs tried, loaded and refused, and the wall time.

    python bench/fuzz.py [--quick] [--examples N] [--mdp-examples N]

writes bench/results/fuzz.json and .png with the full settings (3,000 inputs a target, 300 for
the MDPs, whose files are 150 and 225 kB each); --quick (100 and 20) or other counts write
runs/bench/fuzz-....json.
"""

from __future__ import annotations

import sys
import time
from collections import Counter

from errand_lab.bench.results import header, parser, results_path, write
from errand_lab.fuzz import TARGETS
from hypothesis import HealthCheck, given, settings

FULL, FULL_MDP = 3000, 300


def run_target(name: str, examples: int) -> dict:
    """Outcomes of ``examples`` inputs of target ``name`` (hypothesis, derandomized: the same
    inputs each run)."""
    strategy, check = TARGETS[name]
    seen: Counter = Counter()
    slow = [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much]

    @settings(max_examples=examples, deadline=None, derandomize=True, database=None,
              suppress_health_check=slow, print_blob=False)  # fmt: skip
    @given(strategy)
    def run(case):
        seen[check(case)] += 1

    t0 = time.monotonic()
    failure = ""
    try:
        run()
    except Exception as exc:  # noqa: BLE001 - a failure is the bench's finding, not its end
        failure = f"{type(exc).__name__}: {str(exc)[:2000]}"
    row = {"target": name, "examples": examples, "tried": sum(seen.values()),
           "loaded": seen["loaded"], "refused": seen["refused"],
           "wall_s": round(time.monotonic() - t0, 1), "failure": failure}  # fmt: skip
    print(f"{name}: {row['tried']} tried, {row['loaded']} loaded, {row['refused']} refused, "
          f"{row['wall_s']} s{', FAILED: ' + failure[:200] if failure else ''}")  # fmt: skip
    return row


def plot(out: dict, plt):
    rows = out["targets"]
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    names = [r["target"] for r in rows]
    loaded = [r["loaded"] for r in rows]
    refused = [r["refused"] for r in rows]
    ax.bar(names, loaded, label="loaded (within range)", color="#4c72b0")
    ax.bar(names, refused, bottom=loaded, label="refused, naming file and key", color="#dd8452")
    ax.set_ylabel("inputs")
    ax.set_title("fuzzed inputs per loader; unhandled exceptions: "
                 f"{sum(bool(r['failure']) for r in rows)}")  # fmt: skip
    ax.legend(fontsize=8)
    return fig


def main(argv=None) -> int:
    ap = parser(__doc__)
    ap.add_argument("--examples", type=int, default=None, help=f"per target (full: {FULL})")
    ap.add_argument("--mdp-examples", type=int, default=None, help=f"(full: {FULL_MDP})")
    a = ap.parse_args(argv)
    n = a.examples or (100 if a.quick else FULL)
    n_mdp = a.mdp_examples or (20 if a.quick else FULL_MDP)
    short = ["quick"] if a.quick else []
    if not a.quick and (n, n_mdp) != (FULL, FULL_MDP):
        short.append(f"examples{n}-mdp{n_mdp}")
    path = results_path("fuzz", a.out, short)
    rows = [run_target(name, n_mdp if name == "mdp" else n) for name in TARGETS]
    out = {**header("fuzz"), "command": " ".join(["python bench/fuzz.py", *sys.argv[1:]]),
           "targets": rows}  # fmt: skip
    if short:
        out["short_of_full"] = short
    write(out, path, plot)
    return 1 if any(r["failure"] for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
