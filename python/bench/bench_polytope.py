#!/usr/bin/env python3
"""Overhead of the Python binding: topomap.polytope() on the room scene against the program's own timing
of polytope::generate (`topomap polytope --repeat N --json`: median_ms), same file, same options.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_polytope.py build/bin/topomap \\
        ../shared/bench/polytope/room.xyz [--runs 5] [--repeat 20]

Each run: the program's median over --repeat calls, then the median over --repeat Python calls (each
includes the array check, the one copy of the points into C++ and building the result object). The runs
alternate so that the machine's load affects both alike; the medians of the runs are compared. On a
loaded machine the runs scatter more than the overhead, so the overhead is also measured within each
call: its wall time minus generate()'s own total (Polytope.timings_ms["total"]), i.e. the binding alone.
"""

import argparse
import json
import statistics
import subprocess
import time

import numpy as np

import topomap

BOX = (-10, -10, -1.5, 10, 10, 1.5)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli")
    parser.add_argument("cloud")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()

    points = np.loadtxt(args.cloud)
    command = [args.cli, "polytope", "--cloud", args.cloud, "--box", *map(str, BOX), "--repeat",
               str(args.repeat), "--json"]
    cpp, py, own = [], [], []
    for _ in range(args.runs):
        report = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)
        cpp.append(report["median_ms"])
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            result = topomap.polytope(points, (0.0, 0.0, 0.0), box=BOX)
            times.append((time.perf_counter() - start) * 1e3)
            own.append((times[-1] - result.timings_ms["total"]) / result.timings_ms["total"])
        py.append(statistics.median(times))
        assert result.planes == report["planes"], "the binding and the program disagree"
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"{len(points)} points, {result.planes} planes, {result.volume:.1f} m^3")
    print("C++ median ms per run:    " + " ".join(f"{v:.2f}" for v in cpp))
    print("Python median ms per run: " + " ".join(f"{v:.2f}" for v in py))
    print(f"median of runs: C++ {c:.2f} ms, Python {p:.2f} ms, overhead {100 * (p - c) / c:+.1f} %")
    print(f"binding alone (call wall time over generate's own total), median of {len(own)} calls: "
          f"{100 * statistics.median(own):+.1f} %, 90th percentile {100 * statistics.quantiles(own, n=10)[-1]:+.1f} %")


if __name__ == "__main__":
    main()
