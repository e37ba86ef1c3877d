#!/usr/bin/env python3
"""Writes a simulated confined lidar scan as a KITTI .bin file (float32 x, y, z, intensity 0; sensor frame,
metres), for the polytope benchmarks on confined spaces (docs/benchmarks.md, issue 16 round 3).

The scene is a lane of a parking garage along x: floor and ceiling, walls `half_width + 5.5` m to each
side, parked cars (boxes 1.8 m long, 4.5 m deep, 1.3-1.9 m high, four bays in five taken) beyond the lane's
edges and a pillar every third bay. The sensor is an HDL-32E-like pattern at the origin: 32 rings from
-30.67 to +10.67 degrees, 1800 azimuth steps, 1 cm range noise. A narrow lane (--half-width 1.3, floor
-1.1, ceiling 1.0) puts about half of the points within 3 m of the sensor.

  data_scripts/confined_scan.py SEED OUT.bin [--half-width M] [--floor Z] [--ceiling Z]
"""
import argparse

import numpy as np


def ray_directions():
    elevation = np.deg2rad(np.linspace(-30.67, 10.67, 32))
    azimuth = np.deg2rad(np.arange(0.0, 360.0, 0.2))
    e, a = np.meshgrid(elevation, azimuth, indexing="ij")
    return np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], -1).reshape(-1, 3)


def scene_boxes(rng, half_width, floor, ceiling):
    """Axis-aligned boxes (lo, hi): cars in the bays on both sides, pillars between bays."""
    boxes = []
    for side in (-1.0, 1.0):
        for bay in range(-12, 13):
            x0 = 2.5 * bay + rng.uniform(-0.2, 0.2)
            if rng.uniform() < 0.8:
                y0, height = half_width + rng.uniform(0.1, 0.5), rng.uniform(1.3, 1.9)
                boxes.append(([x0 - 0.9, y0, floor], [x0 + 0.9, y0 + 4.5, floor + height], side))
            if bay % 3 == 0:
                boxes.append(([x0 + 1.0, half_width, floor], [x0 + 1.6, half_width + 0.6, ceiling], side))
    # Mirror the boxes of the right side (side -1) to negative y.
    out = []
    for lo, hi, side in boxes:
        lo, hi = np.array(lo), np.array(hi)
        if side < 0:
            lo[1], hi[1] = -hi[1], -lo[1]
        out.append((lo, hi))
    return out


def ranges(d, boxes, half_width, floor, ceiling):
    """Distance along each unit direction to the first surface (inf where none)."""
    t = np.full(len(d), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for axis, value in ((2, floor), (2, ceiling), (1, half_width + 5.5), (1, -half_width - 5.5),
                            (0, 40.0), (0, -40.0)):
            s = value / d[:, axis]
            t = np.minimum(t, np.where(s > 0, s, np.inf))
        inverse = 1.0 / d
        for lo, hi in boxes:  # slab test
            t1, t2 = lo * inverse, hi * inverse
            near = np.nanmax(np.minimum(t1, t2), axis=1)
            far = np.nanmin(np.maximum(t1, t2), axis=1)
            t = np.where((near <= far) & (near > 0), np.minimum(t, near), t)
    return t


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("seed", type=int)
    parser.add_argument("out")
    parser.add_argument("--half-width", type=float, default=1.3, help="half width of the lane, m")
    parser.add_argument("--floor", type=float, default=-1.1, help="floor height below the sensor, m")
    parser.add_argument("--ceiling", type=float, default=1.0, help="ceiling height above the sensor, m")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    floor = args.floor + rng.uniform(-0.1, 0.1)
    ceiling = args.ceiling + rng.uniform(-0.1, 0.2)
    half_width = args.half_width + rng.uniform(-0.2, 0.2)
    d = ray_directions()
    t = ranges(d, scene_boxes(rng, half_width, floor, ceiling), half_width, floor, ceiling)
    hit = np.isfinite(t) & (t < 70.0)
    points = d[hit] * (t[hit] + rng.normal(0.0, 0.01, hit.sum()))[:, None]
    out = np.zeros((len(points), 4), np.float32)
    out[:, :3] = points
    out.tofile(args.out)
    near = int((np.linalg.norm(points, axis=1) < 3.0).sum())
    print(f"{args.out}: {len(points)} points, {near} within 3 m")


if __name__ == "__main__":
    main()
