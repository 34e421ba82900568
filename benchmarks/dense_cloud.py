"""Time per point on a tiny mesh under a dense cloud: a 200-face plane and 25k-200k points
(two labels split by a wavy line), each phase's seconds per 100k points. Prints a table.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/dense_cloud.py [--threads N] [COUNT ...]
    PYTHONPATH=build/python /usr/bin/python3 benchmarks/dense_cloud.py --write DIR COUNT

With --write, writes the scene of COUNT points as DIR/dense_mesh.ply and DIR/dense_points.ply
instead (for the CLI, benchmarks/speed.py's dense case and profilers). A count's points depend
only on the count.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
from scenes import make_plane  # noqa: E402

import semcollapse as sc  # noqa: E402

TARGET_EDGES = 100


def scene(count):
    """The 200-face unit square and `count` points just off it, labeled 1 left of a wavy line, else 2."""
    mesh = make_plane(cells=10, samples=2)
    rng = np.random.default_rng([1, count])
    points = np.column_stack([rng.uniform(0, 1, (count, 2)), rng.normal(0, 0.001, count)])
    labels = np.where(points[:, 0] + 0.03 * np.sin(10 * points[:, 1]) < 0.5, 1, 2).astype(np.int32)
    return mesh, points, labels


def write(folder, count):
    """The scene as PLY files; returns (mesh path, points path)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    mesh, points, labels = scene(count)
    mesh_path, points_path = folder / "dense_mesh.ply", folder / "dense_points.ply"
    sc.write_mesh(mesh_path, mesh.vertices, mesh.faces, None, double_precision=True)
    sc.write_points(points_path, points, labels)
    return mesh_path, points_path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("counts", nargs="*", type=int, default=[25000, 50000, 100000, 200000])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--write", type=Path, help="write the scene of the one COUNT to this folder")
    args = parser.parse_args()
    if args.write:
        if len(args.counts) != 1:
            sys.exit("dense_cloud: --write takes exactly one COUNT")
        print(*write(args.write, args.counts[0]))
        return
    print("points   association  division  collapse  labeling  (s per 100k points)  faces after division  collapses"
          "  largest star  stars on a sample")
    for count in args.counts:
        mesh, points, labels = scene(count)
        result = sc.simplify(mesh.vertices, mesh.faces, points, labels, target_edges=TARGET_EDGES,
                             params=sc.Params(threads=args.threads))
        s = result.stats
        per = 1e5 / count
        print(f"{count:7d}  {s.seconds_association * per:11.2f}  {s.seconds_division * per:8.2f}  "
              f"{s.seconds_collapse * per:8.2f}  {s.seconds_labeling * per:8.2f}  {'':19}  "
              f"{s.faces_after_division:20d}  {s.collapses:9d}  {s.largest_star_points:12d}  {s.thinned_stars:17d}")


if __name__ == "__main__":
    main()
