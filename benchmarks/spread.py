#!/usr/bin/env python3
"""How far Table 1's figures move under rotations that cannot change them.

Rotates the Bunny and the Fandisk (mesh and points together) by a tiny angle about seeded
random axes through their bounding-box centre, runs a Table 1 row on each copy and evaluates
it against the rotated input. In exact arithmetic every figure is that of the unrotated run;
in floating point the greedy collapse takes another path. The spread is how much a change to
the core can move a figure without being better or worse: judge a change by its spread
against this one (pass its options after `--`), not by one run against one run.

With no options after `--` the table is also written to its section of docs/results.md.

usage: benchmarks/spread.py [--build DIR] [--datasets DIR] [--models bunny,fandisk] [--row ROW]
                            [--rotations K] [--angle RADIANS] [--jobs N] [-- SIMPLIFY OPTIONS]
"""
import argparse
import os
import statistics
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from results_md import Table, built_cli, evaluate, run_measured, write_table
from table1 import MODELS

ROOT = Path(__file__).resolve().parents[1]
FIGURES = [("mean dist", "mean_distance", 1000, 3), ("max dist", "max_distance", 1000, 2),
           ("wrong point %", "wrong_point_percent", 1, 4), ("contour", "contour_length", 1, 3)]


def rotation(seed: int, angle: float) -> np.ndarray:
    """Rodrigues' rotation by `angle` about a random axis drawn from `seed`."""
    axis = np.random.default_rng(seed).normal(size=3)
    axis /= np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def write_rotated(sc, mesh, cloud, r: np.ndarray, directory: Path):
    """Both rounded to float32 as the datasets are: the result is written in the input's precision."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    centre = 0.5 * (vertices.min(axis=0) + vertices.max(axis=0))
    sc.write_mesh(directory / "mesh.ply", (vertices - centre) @ r.T + centre, mesh.faces, None)
    points = ((np.asarray(cloud.points) - centre) @ r.T + centre).astype(np.float32)
    sc.write_points(directory / "points.ply", points, cloud.labels)


def run(cli: Path, directory: Path, edges: int, row: str, options: list) -> dict:
    mesh, points, out = directory / "mesh.ply", directory / "points.ply", directory / "result.ply"
    run_measured([cli, "simplify", mesh, points, "-o", out, "--edges", edges, "--preset", row, "--quiet",
                  "--no-metrics", "--threads", 1, *options])
    return evaluate(cli, mesh, points, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build")))
    parser.add_argument("--datasets", type=Path, default=ROOT.parent / "shared" / "datasets")
    parser.add_argument("--models", default=",".join(MODELS))
    parser.add_argument("--row", default="complete")
    parser.add_argument("--rotations", type=int, default=10)
    parser.add_argument("--angle", type=float, default=1e-3, help="radians (default 1e-3)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results.md")
    parser.add_argument("options", nargs=argparse.REMAINDER, help="after --: options for every simplify")
    args = parser.parse_args()
    options = args.options[1:] if args.options[:1] == ["--"] else args.options
    cli = built_cli(args.build, "spread")
    if not args.datasets.is_dir():
        sys.exit(f"spread: datasets not found at {args.datasets}")
    if args.rotations < 2:
        sys.exit("spread: --rotations must be at least 2")
    sys.path.insert(0, str(args.build / "python"))
    import semcollapse as sc

    table = Table("model", "figure", "unrotated", "min", "median", "max", f"mean of {args.rotations} rotations")
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(args.jobs) as pool:
        for model in args.models.split(","):
            mesh = sc.read_mesh(args.datasets / f"{model}_mesh.ply")
            cloud = sc.read_points(args.datasets / f"{model}_pc_labeled.ply")
            directories = []
            for k in range(args.rotations + 1):  # copy 0 is the input itself, written the same way
                directory = Path(tmp) / f"{model}{k}"
                directory.mkdir()
                write_rotated(sc, mesh, cloud, rotation(k, args.angle) if k else np.eye(3), directory)
                directories.append(directory)
            results = list(pool.map(lambda d: run(cli, d, MODELS[model], args.row, options), directories))
            for title, key, scale, digits in FIGURES:
                values = [scale * r[key] for r in results[1:]]
                cells = [scale * results[0][key], min(values), statistics.median(values), max(values),
                         statistics.fmean(values)]
                table.add(model, title, *(f"{v:.{digits}f}" for v in cells))

    if options:
        print(f"\nwith {' '.join(options)}: not written to {args.out}")
        return
    write_table(args.out, "spread", "Table 1 under rotation",
                f": the `{args.row}` row on the input and on {args.rotations} copies rotated by {args.angle:g} rad "
                "about random axes through the bounding-box centre (one thread). A rotation changes no figure in "
                "exact arithmetic; the spread is the floating-point path of the greedy collapse, what any change "
                "to the core may move a figure by without being better or worse. Units as in Table 1.", table)


if __name__ == "__main__":
    main()
