#!/usr/bin/env python3
"""Reproduces the paper's Table 1 on the shared Bunny and Fandisk datasets.

Runs `semcollapse simplify` for the complete method and every ablation row, then
`semcollapse evaluate --json`, and prints a markdown table of our figures beside
the paper's, with wall time and peak memory of each simplification. The table
is also written to its section of docs/results.md.

usage: benchmarks/table1.py [--build DIR] [--datasets DIR] [--models bunny,fandisk] [--rows NAME,...]
"""
import argparse
import os
import sys
import tempfile
from pathlib import Path

from results_md import Table, built_cli, evaluate, run_measured, write_table

ROOT = Path(__file__).resolve().parents[1]

MODELS = {"bunny": 2500, "fandisk": 1000}  # edges kept, as in the paper
ROWS = ["complete", "without_point_cloud", "without_segmentation_placement", "without_direct_search",
        "without_initial_division", "without_edge_points"]
# The paper's Table 1: mean dist, max dist (x1000 of the unit), wrong point %, contour, time (s).
PAPER = {
    ("bunny", "complete"): (0.17, 1.9, 0.039, 0.7, 81.8),
    ("bunny", "without_point_cloud"): (0.23, 2.3, 1.702, 0.7, 5.2),
    ("bunny", "without_segmentation_placement"): (0.16, 1.6, 0.039, 0.7, 28.4),
    ("bunny", "without_direct_search"): (0.16, 2.2, 0.032, 0.7, 66.6),
    ("bunny", "without_initial_division"): (0.16, 1.9, 0.030, 0.7, 80.1),
    ("bunny", "without_edge_points"): (0.17, 2.3, 0.037, 0.7, 213.0),
    ("fandisk", "complete"): (1.16, 19.5, 0.001, 28.8, 450.1),
    ("fandisk", "without_point_cloud"): (0.42, 16.1, 5.006, 33.5, 1.3),
    ("fandisk", "without_segmentation_placement"): (4.16, 79.4, 0.018, 28.7, 91.1),
    ("fandisk", "without_direct_search"): (1.32, 25.6, 0.002, 28.8, 275.9),
    ("fandisk", "without_initial_division"): (0.63, 11.6, 0.043, 29.1, 930.9),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build")))
    parser.add_argument("--datasets", type=Path, default=ROOT.parent / "shared" / "datasets")
    parser.add_argument("--models", default=",".join(MODELS))
    parser.add_argument("--rows", default=",".join(ROWS))
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results.md")
    args = parser.parse_args()
    cli = built_cli(args.build, "table1")
    if not args.datasets.is_dir():
        sys.exit(f"table1: datasets not found at {args.datasets}")

    table = Table("model", "row", "mean dist", "max dist", "wrong point %", "contour", "time (s)", "peak MiB",
                  "paper: mean / max / wrong % / contour / time")
    with tempfile.TemporaryDirectory() as tmp:
        for model in args.models.split(","):
            mesh = args.datasets / f"{model}_mesh.ply"
            points = args.datasets / f"{model}_pc_labeled.ply"
            for row in args.rows.split(","):
                out = Path(tmp) / f"{model}_{row}.ply"
                wall, _, peak = run_measured([cli, "simplify", mesh, points, "-o", out, "--edges", str(MODELS[model]),
                                           "--preset", row, "--quiet", "--no-metrics"])
                m = evaluate(cli, mesh, points, out)
                paper = PAPER.get((model, row))
                paper_text = " / ".join(f"{v:g}" for v in paper) if paper else "-"
                table.add(model, row, f"{1000 * m['mean_distance']:.3f}", f"{1000 * m['max_distance']:.2f}",
                          f"{m['wrong_point_percent']:.3f}", f"{m['contour_length']:.2f}", f"{wall:.1f}",
                          f"{peak:.0f}", paper_text)

    write_table(args.out, "table1", "Table 1 reproduction",
                " on this project's machine (2 cores). Distances x1000 of the file's unit (mm for the Bunny); "
                "wrong point: % of labeled points whose nearest result face has another label; contour: length "
                "of edges between faces of different labels. Edges kept: 2,500 (Bunny), 1,000 (Fandisk).", table)


if __name__ == "__main__":
    main()
