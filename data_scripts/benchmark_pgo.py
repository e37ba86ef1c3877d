#!/usr/bin/env python3
"""Runs `topomap pgo` on the benchmark graphs, single-threaded, several times each, and prints a
Markdown table: final chi2 and the medians of the solver's wall time (Ceres' own clock), the process's
wall time (read + solve + write) and the process's CPU time (user + system; less sensitive than wall
time to other processes sharing the machine).

  data_scripts/benchmark_pgo.py [--build DIR] [--runs N] [GRAPH ...]
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
GRAPHS = ["parking-garage", "intel", "sphere2500", "city10000", "torus3D"]


def run_once(binary, graph_path, out_path):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    result = subprocess.run([binary, "pgo", graph_path, "--out", out_path, "--threads", "1", "--json"],
                            check=True, capture_output=True, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    report = json.loads(result.stdout)
    report["process_wall"] = wall
    report["process_cpu"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return report


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build-posegraph"))
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("graphs", nargs="*", default=GRAPHS)
    args = parser.parse_args()
    binary = os.path.join(args.build, "bin", "topomap")
    data = os.path.join(ROOT, "..", "shared", "data", "posegraphs")
    print(f"| graph | nodes / edges | chi2 initial | chi2 final | iterations | solver wall s | "
          f"process wall s | process CPU s |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as out:
        for name in args.graphs:
            rows = [run_once(binary, os.path.join(data, name + ".g2o"), os.path.join(out, name + ".g2o"))
                    for _ in range(args.runs)]
            med = lambda key: statistics.median(row[key] for row in rows)
            r = rows[0]
            print(f"| {name} | {r['nodes']} / {r['edges']} | {r['chi2_initial']:.7g} | {r['chi2_final']:.7g} | "
                  f"{r['iterations']} | {med('seconds'):.3f} | {med('process_wall'):.3f} | "
                  f"{med('process_cpu'):.3f} |", flush=True)


if __name__ == "__main__":
    main()
