#!/usr/bin/env python3
"""The robustness experiment of docs/benchmarks.md: false loop edges numbering 10 % of the edge count added
to sphere2500 and parking-garage -- random relative poses (`--false-loop-kind random`) or "the same place"
between two random nodes (`near-identity`, perceptual aliasing) -- solved from the files' own vertices with
and without robust losses and loop gates, compared with the clean least-squares solution. Prints a
Markdown table; solver seconds are the median over --runs runs.

  data_scripts/benchmark_robustness.py [--build DIR] [--seed N] [--runs N] [--graph NAME] [--gate-only]
  data_scripts/benchmark_robustness.py --consistency [--build DIR] [--seed N] [--graph NAME]

--consistency runs instead the pairwise-consistency gate (`--reject-inconsistent`) with ONE setting for
every graph (CONSISTENCY below: Cauchy 1, --reject-inconsistent 300, --reject-calibrated 2000) on
sphere2500, parking-garage and intel, clean and with 10 % false loops of each kind.
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# (graph, false-loop kind, loss, loss scale, reject chi2, reject calibrated, false-loop fraction, cap)
LOSS_ONLY = [
    ("sphere2500", "random", "none", 1.0, 0, 0, 0.1, 50),
    ("sphere2500", "random", "huber", 1.0, 0, 0, 0.1, 50),
    ("parking-garage", "random", "none", 1.0, 0, 0, 0.1, 50),
    ("parking-garage", "random", "cauchy", 1.0, 0, 0, 0.1, 50),
]
GATES = [
    ("sphere2500", "random", "cauchy", 1.0, 0, 0, 0.0, 1000),
    ("sphere2500", "random", "cauchy", 1.0, 0, 100, 0.0, 1000),
    ("parking-garage", "random", "cauchy", 0.03, 0, 0, 0.0, 1000),
    ("parking-garage", "random", "cauchy", 0.03, 0.09, 100, 0.0, 1000),
]
for kind in ("random", "near-identity"):
    GATES += [
        ("sphere2500", kind, "cauchy", 1.0, 0, 0, 0.1, 1000),
        ("sphere2500", kind, "cauchy", 1.0, 100, 0, 0.1, 1000),
        ("sphere2500", kind, "cauchy", 1.0, 100, 100, 0.1, 1000),
        ("parking-garage", kind, "cauchy", 0.03, 0, 0, 0.1, 1000),
        ("parking-garage", kind, "cauchy", 0.03, 0.09, 0, 0.1, 1000),
        ("parking-garage", kind, "cauchy", 0.03, 0.09, 100, 0.1, 1000),
    ]

# The one setting of the consistency rows (the same for every graph), and the graphs and kinds it runs on.
CONSISTENCY = ["--loss", "cauchy", "--loss-scale", "1", "--reject-inconsistent", "300", "--reject-calibrated", "2000"]
CONSISTENCY_CASES = [(graph, kind) for graph in ("sphere2500", "parking-garage", "intel")
                     for kind in ("-", "random", "near-identity")]


def pgo(binary, *args):
    out = subprocess.run([binary, "pgo", *args, "--threads", "1", "--json"], capture_output=True, text=True)
    if out.returncode not in (0, 3, 4):  # 3: no usable solution, 4: stopped on the iteration cap
        raise RuntimeError(out.stderr)
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build-posegraph"))
    parser.add_argument("--seed", default="1")
    parser.add_argument("--runs", type=int, default=1)
    parser.add_argument("--graph", help="only this graph")
    parser.add_argument("--gate-only", action="store_true", help="skip the slow rows without a gate or Cauchy")
    parser.add_argument("--consistency", action="store_true", help="the consistency-gate rows, one setting")
    args = parser.parse_args()
    binary = os.path.join(args.build, "bin", "topomap")
    data = os.path.join(ROOT, "..", "shared", "data", "posegraphs")
    if args.consistency:
        consistency_rows(binary, data, args)
        return
    print("| graph | false loops (kind) | loss (scale) | reject chi2 > | calibrated > | rejected (false) | "
          "converged | iterations | solver s | chi2 of true edges (clean optimum) | RMS / max position error, m | "
          "aligned RMS / max, m | max rotation error, rad |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    cases = (GATES if args.gate_only else LOSS_ONLY + GATES)
    with tempfile.TemporaryDirectory() as tmp:
        clean = {}
        for graph, kind, loss, scale, reject, calibrated, fraction, iterations in cases:
            if args.graph and graph != args.graph:
                continue
            path = os.path.join(data, graph + ".g2o")
            clean_solution(binary, path, graph, tmp, clean)
            extra = ["--false-loops", str(fraction), "--false-loop-kind", kind, "--seed", args.seed] if fraction > 0 else []
            runs = [pgo(binary, path, "--loss", loss, "--loss-scale", str(scale), "--reject-chi2", str(reject),
                        "--reject-calibrated", str(calibrated), "--iterations", str(iterations),
                        "--compare", clean[graph], *extra) for _ in range(args.runs)]
            r = runs[0]
            seconds = statistics.median(run["seconds"] for run in runs)
            print(f"| {graph} | {r['false_loops_added']} ({kind if fraction > 0 else '-'}) | {loss} ({scale:g}) | "
                  f"{reject:g} | {calibrated:g} | {r['rejected_loops']} ({r['rejected_false_loops']}) | "
                  f"{'yes' if r['converged'] else 'no'} | {r['iterations']} | {seconds:.1f} | "
                  f"{error_columns(r)}", flush=True)


def error_columns(r):
    """The last five columns of both tables: chi2 of the true edges, then the distance to the clean solution."""
    d, a = r["distance"], r["distance_aligned"]
    return (f"{r['compare_chi2_at_result']:.6g} ({r['compare_chi2']:.6g}) | "
            f"{d['rms_translation_m']:.3g} / {d['max_translation_m']:.3g} | "
            f"{a['rms_translation_m']:.3g} / {a['max_translation_m']:.3g} | {d['max_rotation_rad']:.3g} |")


def clean_solution(binary, path, graph, tmp, clean):
    """The graph solved without false loops, once per graph: the reference every row is compared with."""
    if graph not in clean:
        clean[graph] = os.path.join(tmp, graph + "-clean.g2o")
        pgo(binary, path, "--out", clean[graph])


def consistency_rows(binary, data, args):
    print("| graph | false loops (kind) | rejected (false) | by the consistency gate (false) | pairs tested | "
          "gate + solve s | converged | chi2 of true edges (clean optimum) | RMS / max position error, m | "
          "aligned RMS / max, m | max rotation error, rad |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        clean = {}
        for graph, kind in CONSISTENCY_CASES:
            if args.graph and graph != args.graph:
                continue
            path = os.path.join(data, graph + ".g2o")
            clean_solution(binary, path, graph, tmp, clean)
            extra = ["--false-loops", "0.1", "--false-loop-kind", kind, "--seed", args.seed] if kind != "-" else []
            r = pgo(binary, path, *CONSISTENCY, "--compare", clean[graph], *extra)
            print(f"| {graph} | {r['false_loops_added']} ({kind}) | {r['rejected_loops']} ({r['rejected_false_loops']}) | "
                  f"{r['rejected_inconsistent']} ({r['rejected_inconsistent_false']}) | {r['consistency_pairs_tested']} | "
                  f"{r['total_seconds']:.1f} | {'yes' if r['converged'] else 'no'} | "
                  f"{error_columns(r)}", flush=True)


if __name__ == "__main__":
    main()
