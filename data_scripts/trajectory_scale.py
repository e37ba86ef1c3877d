#!/usr/bin/env python3
"""How much of a trajectory's ATE is a scale error: compares an estimated KITTI-format trajectory with the
ground truth, both starting at the same first pose (as `topomap build` writes them and as its
metrics.json's ate_* figures align them), and prints

  - the path-length ratio estimate / truth (a drifting odometry's scale bias shows here),
  - the least-squares scale s about the first position (sum p_est . p_true / sum |p_true|^2),
  - the position RMSE as is (first pose aligned: the ate_frames_* definition) and after dividing the
    estimate's positions by s.

A loop closure cannot observe a scale error: a closed loop scaled about any point is still closed, so a
pose graph of scale-biased odometry and loop edges keeps the bias, and the ATE keeps it too.

  data_scripts/trajectory_scale.py ESTIMATE.txt TRUTH.txt

Pure Python (no numpy): the files are one 3x4 row-major pose per line.
"""
import math
import sys


USAGE = "usage: data_scripts/trajectory_scale.py ESTIMATE.txt TRUTH.txt"


def positions(path):
    out = []
    try:
        f = open(path)
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    with f:
        for number, line in enumerate(f, 1):
            values = line.split()
            if not values:
                continue
            if len(values) != 12:
                sys.exit(f"{path}:{number}: {len(values)} numbers, a KITTI pose has 12")
            v = [float(x) for x in values]
            out.append((v[3], v[7], v[11]))
    return out


def path_length(points):
    return sum(math.dist(points[i], points[i + 1]) for i in range(len(points) - 1))


def rmse(a, b):
    return math.sqrt(sum(math.dist(p, q) ** 2 for p, q in zip(a, b)) / len(a))


def main():
    if len(sys.argv) != 3:
        sys.exit(USAGE)
    estimate, truth = positions(sys.argv[1]), positions(sys.argv[2])
    if len(estimate) != len(truth) or not truth:
        sys.exit(f"{len(estimate)} estimated poses against {len(truth)} true ones: not comparable")
    origin = truth[0]
    e = [tuple(x - o for x, o in zip(p, origin)) for p in estimate]
    t = [tuple(x - o for x, o in zip(p, origin)) for p in truth]
    scale = sum(sum(x * y for x, y in zip(p, q)) for p, q in zip(e, t)) / sum(sum(y * y for y in q) for q in t)
    print(f"poses {len(truth)}")
    print(f"path length ratio (estimate / truth) {path_length(estimate) / path_length(truth):.5f}")
    print(f"least-squares scale about the first position {scale:.5f}")
    print(f"position RMSE {rmse(e, t):.3f} m, after removing that scale {rmse([tuple(x / scale for x in p) for p in e], t):.3f} m")


if __name__ == "__main__":
    main()
