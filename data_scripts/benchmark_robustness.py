#!/usr/bin/env python3
"""The robustness experiment of docs/benchmarks.md: 10 % random false loop edges (of the edge count)
added to sphere2500 and parking-garage, solved from the files' own vertices with and without robust
losses, compared with the clean least-squares solution. Prints a Markdown table.

  data_scripts/benchmark_robustness.py [--build DIR] [--seed N]
"""
import argparse
import json
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# (graph, loss, loss scale, reject chi2, false-loop fraction, iteration cap)
CASES = [
    ("sphere2500", "none", 1.0, 0.0, 0.1, 50),
    ("sphere2500", "huber", 1.0, 0.0, 0.1, 50),
    ("sphere2500", "cauchy", 1.0, 0.0, 0.0, 100),
    ("sphere2500", "cauchy", 1.0, 0.0, 0.1, 100),
    ("sphere2500", "cauchy", 1.0, 100.0, 0.1, 100),
    ("parking-garage", "none", 1.0, 0.0, 0.1, 50),
    ("parking-garage", "cauchy", 1.0, 0.0, 0.1, 50),
    ("parking-garage", "cauchy", 0.03, 0.0, 0.0, 100),
    ("parking-garage", "cauchy", 0.03, 0.0, 0.1, 100),
    ("parking-garage", "cauchy", 0.03, 0.09, 0.1, 100),
]


def pgo(binary, *args):
    out = subprocess.run([binary, "pgo", *args, "--threads", "1", "--json"], capture_output=True, text=True)
    if out.returncode not in (0, 3):
        raise RuntimeError(out.stderr)
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build-posegraph"))
    parser.add_argument("--seed", default="1")
    args = parser.parse_args()
    binary = os.path.join(args.build, "bin", "topomap")
    data = os.path.join(ROOT, "..", "shared", "data", "posegraphs")
    print("| graph | false loops | loss (scale) | reject chi2 > | rejected (false) | iterations | solver s | "
          "chi2 of true edges (clean optimum) | RMS / max position error, m | aligned RMS / max, m | "
          "max rotation error, rad |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        clean = {}
        for graph, loss, scale, reject, fraction, iterations in CASES:
            path = os.path.join(data, graph + ".g2o")
            if graph not in clean:
                clean[graph] = os.path.join(tmp, graph + "-clean.g2o")
                pgo(binary, path, "--out", clean[graph])
            extra = ["--false-loops", str(fraction), "--seed", args.seed] if fraction > 0 else []
            r = pgo(binary, path, "--loss", loss, "--loss-scale", str(scale), "--reject-chi2", str(reject),
                    "--iterations", str(iterations), "--compare", clean[graph], *extra)
            d, a = r["distance"], r["distance_aligned"]
            print(f"| {graph} | {r['false_loops_added']} | {loss} ({scale:g}) | {reject:g} | "
                  f"{r['rejected_loops']} ({r['rejected_false_loops']}) | {r['iterations']} | {r['seconds']:.1f} | "
                  f"{r['compare_chi2_at_result']:.6g} ({r['compare_chi2']:.6g}) | "
                  f"{d['rms_translation_m']:.3g} / {d['max_translation_m']:.3g} | "
                  f"{a['rms_translation_m']:.3g} / {a['max_translation_m']:.3g} | {d['max_rotation_rad']:.3g} |",
                  flush=True)


if __name__ == "__main__":
    main()
