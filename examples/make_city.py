#!/usr/bin/python3
"""Generates a synthetic city of any size for tiled runs and their benchmark: a street
grid around square blocks, each with buildings and trees, as a dense 2.5-D mesh and a
labeled point cloud (binary PLY, the same classes and coordinates as make_example.py).

    /usr/bin/python3 examples/make_city.py SIZE OUTPUT_DIR [--spacing 0.7] [--density 4]
        [--sampling uniform|airborne] [--label-flips SHARE]

SIZE is the side in metres; --spacing the mesh grid spacing (m): two faces per
spacing^2 (0.7 m: about 4 faces per m2, a million faces at 500 m); --density the
points per m2 (of surface; airborne: of horizontal footprint). --sampling airborne
spreads the points as an airborne scanner does (sampling.py: walls get few, flight
strips differ, the blocks' ponds, class water, almost none); --label-flips gives that
share of the points another class at random and keeps the class they had before in
the point property true_label. Deterministic; a block's buildings, trees and pond depend only
on its position, so a larger city has the smaller one's layout. Only numpy is needed.
"""
import argparse
from pathlib import Path

import numpy as np

from make_example import (ABOVE, BUILDING, GROUND, HIGH_VEGETATION, LABEL_NOISE, POSITION_NOISE, REACH, ROAD,
                          building_frame, building_roof, grid_mesh, terrain, write_scene)
from sampling import ASPRS_WATER, flip_labels, sample_airborne, sample_uniform

SEED = 20240601
BLOCK = 60.0        # street grid period (m); streets run along x, y = k * BLOCK
STREET_WIDTH = 8.0
MARGIN = STREET_WIDTH / 2 + REACH + 1  # features keep this far from the block's streets
POND_CHANCE = 0.5   # share of the blocks with a pond (water in airborne scenes)


def block_features(column, row):
    """Buildings (as make_example's tuples), trees (x, y, r, h) and ponds (x, y, r) of one
    block, from its own seed. The ponds are drawn last: the other features do not depend on them."""
    rng = np.random.default_rng([SEED, column, row])
    x0, y0 = column * BLOCK, row * BLOCK
    lo, hi = MARGIN, BLOCK - MARGIN
    buildings, trees = [], []
    for _ in range(40):  # tries
        if len(buildings) == 3:
            break
        length, width = rng.uniform(8, 20), rng.uniform(7, 12)
        half = np.hypot(length, width) / 2
        if hi - lo < 2 * half:
            continue
        cx, cy = rng.uniform(lo + half, hi - half, 2)
        if all(np.hypot(cx - b[0] + x0, cy - b[1] + y0) > half + np.hypot(b[2], b[3]) / 2 + 2 * REACH
               for b in buildings):
            ridge = rng.choice([0.0, rng.uniform(2, 4)])
            buildings.append((x0 + cx, y0 + cy, length, width, rng.uniform(-90, 90), rng.uniform(6, 18), ridge))
    for _ in range(40):
        if len(trees) == 4:
            break
        r, h = rng.uniform(2.5, 4.0), rng.uniform(5, 10)
        tx, ty = rng.uniform(lo + r, hi - r, 2) + (x0, y0)
        clear = all(np.hypot(*building_frame(b, tx, ty)) > np.hypot(b[2], b[3]) / 2 + r + 2 * REACH for b in buildings)
        if clear and all(np.hypot(tx - t[0], ty - t[1]) > r + t[2] + 2 * REACH for t in trees):
            trees.append((tx, ty, r, h))
    ponds = []
    tries = 100 if rng.random() < POND_CHANCE else 0
    for _ in range(tries):
        r = rng.uniform(3.0, 6.0)
        px, py = rng.uniform(lo + r, hi - r, 2) + (x0, y0)
        clear = all(np.hypot(*building_frame(b, px, py)) > np.hypot(b[2], b[3]) / 2 + r + 2 * REACH for b in buildings)
        if clear and all(np.hypot(px - t[0], py - t[1]) > r + t[2] + 2 * REACH for t in trees):
            ponds.append((px, py, r))
            break
    return buildings, trees, ponds


def street_distance(x, y):
    return np.minimum(np.abs(x - np.round(x / BLOCK) * BLOCK), np.abs(y - np.round(y / BLOCK) * BLOCK))


class City:
    """The features of every block; evaluated block by block (a feature stays inside its block)."""

    def __init__(self, size):
        blocks = int(np.ceil(size / BLOCK))
        self.features = {(c, r): block_features(c, r) for c in range(blocks) for r in range(blocks)}

    def by_block(self, x, y):
        """(indices, buildings, trees, ponds) of the items at x, y in each block."""
        column, row = np.floor(x / BLOCK).astype(int), np.floor(y / BLOCK).astype(int)
        key = column * 100_000 + row
        order = np.argsort(key, kind="stable")
        bounds = np.flatnonzero(np.r_[True, np.diff(key[order]) != 0, True])
        for start, stop in zip(bounds[:-1], bounds[1:]):
            index = order[start:stop]
            features = self.features.get((column[index[0]], row[index[0]]), ([], [], []))
            yield index, *features

    def surface(self, x, y):
        z = terrain(x, y)
        for index, buildings, trees, _ in self.by_block(x, y):
            bx, by, bz = x[index], y[index], z[index]
            for tx, ty, r, h in trees:
                q = 1 - ((bx - tx) ** 2 + (by - ty) ** 2) / r**2
                bz = np.maximum(bz, terrain(bx, by) + h * np.sqrt(np.clip(q, 0, None)))
            for b in buildings:
                roof, inside = building_roof(b, bx, by)
                bz = np.where(inside, np.maximum(bz, roof), bz)
            z[index] = bz
        return z

    def classify(self, x, y, z):
        """ASPRS class and instance (unique per feature) of surface points."""
        label = np.where(street_distance(x, y) < STREET_WIDTH / 2, ROAD, GROUND)
        instance = np.zeros_like(label)
        raised = z - terrain(x, y) > ABOVE
        for index, buildings, trees, _ in self.by_block(x, y):
            if not buildings and not trees:
                continue
            first = 1 + 10 * (int(np.floor(x[index[0]] / BLOCK)) * 1000 + int(np.floor(y[index[0]] / BLOCK)))
            bx, by, up = x[index], y[index], raised[index]
            for i, (tx, ty, r, _) in enumerate(trees):
                crown = index[up & (np.hypot(bx - tx, by - ty) < r + REACH)]
                label[crown], instance[crown] = HIGH_VEGETATION, first + 5 + i
            for i, b in enumerate(buildings):
                u, v = building_frame(b, bx, by)
                near = (np.abs(u) <= b[2] / 2 + REACH) & (np.abs(v) <= b[3] / 2 + REACH)
                wall_or_roof = index[up & near]
                label[wall_or_roof], instance[wall_or_roof] = BUILDING, first + i
        return label, instance

    def in_pond(self, x, y):
        wet = np.zeros(len(x), bool)
        for index, _, _, ponds in self.by_block(x, y):
            for px, py, r in ponds:
                wet[index] |= np.hypot(x[index] - px, y[index] - py) < r
        return wet


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("size", type=float, help="side of the city (m)")
    parser.add_argument("out", type=Path, help="output folder (city_mesh.ply, city_points.ply)")
    parser.add_argument("--spacing", type=float, default=0.7, help="mesh grid spacing (m), default 0.7")
    parser.add_argument("--density", type=float, default=4.0,
                        help="points per m2 (airborne: of horizontal footprint), default 4")
    parser.add_argument("--sampling", choices=["uniform", "airborne"], default="uniform")
    parser.add_argument("--label-flips", type=float, default=0.0, metavar="SHARE",
                        help="share of the points given another class at random (default 0)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    city = City(args.size)
    rng = np.random.default_rng([SEED, int(args.size * 1000)])
    vertices, faces = grid_mesh(rng, city.surface, args.size, args.spacing)
    airborne = args.sampling == "airborne"
    if airborne:
        points = sample_airborne(rng, vertices, faces, args.density, water=city.in_pond)
    else:
        points = sample_uniform(rng, vertices, faces, int(args.density * args.size**2))
    points += rng.normal(0, POSITION_NOISE, points.shape)
    x, y, z = points.T
    dx, dy, dz = rng.normal(0, LABEL_NOISE, points.shape).T  # label noise near boundaries, as in make_example
    label, instance = city.classify(x + dx, y + dy, z + dz)
    if airborne:  # as in make_example: ground points in a pond are water where the scanner sees it
        label[(label == GROUND) & city.in_pond(x, y)] = ASPRS_WATER
    true_label = None
    if args.label_flips > 0:
        true_label, label = label, flip_labels(rng, label, args.label_flips)
    what = f"synthetic city of {args.size:g} m" + (", airborne sampling" if airborne else "")
    write_scene(args.out, what, vertices, faces, points, label, instance, true_label=true_label)

    buildings, trees, ponds = (sum(len(f[k]) for f in city.features.values()) for k in range(3))
    print(f"city {args.size:g} m: {len(vertices)} vertices, {len(faces)} faces, {len(points)} points, "
          f"{buildings} buildings, {trees} trees" + (f", {ponds} ponds" if airborne else "")
          + (f", {np.mean(label != true_label):.2%} of the labels flipped" if true_label is not None else ""))


if __name__ == "__main__":
    main()
