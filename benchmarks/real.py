#!/usr/bin/env python3
"""Every case of ../shared/datasets/real/ (real meshes and real LiDAR), the one runner for real data.

Each case is simplified by geometry-only (`--preset without_point_cloud`, its faces labeled by
their points' majority at the end), the complete method with the paper's weights (the default),
`--preset urban` and `--preset lidar`; on the IGN tiles geometry-only and lidar run again with
ASPRS vegetation merged (`--class-map 3,4,5=4`: methods `geometry-only+merged`, `lidar+merged`,
compared with the first). Each is scored by `semcollapse evaluate` against the case's original mesh and
scored cloud. The floor is the original mesh itself, its faces labeled by their points' majority
(`label_faces`, as `evaluate` reports it): the wrong points no simplification of it can avoid.
Columns: what the run's repair did, the points its surface band left out, wrong points (all, on
and off the original surface) and their excess over the floor (all, on), the same for the IGN
tiles scored with ASPRS vegetation merged (3,4,5=4, floor and result alike), mean and max distance, each also
against geometry-only's, non-manifold and border edges, CPU time (user + system, one thread) and
peak memory of the simplification.

The cases:
- IGN LiDAR HD tiles: the cloud alone; its first-surface TIN (`semcollapse mesh --cell 0.5`) is
  the original, simplified with the tile's points to a tenth of its faces; read, run and scored
  with IGN's class table (`examples/classes/ign_lidar_hd.json`: its artefacts, 65, are noise, left
  out as ASPRS 7 and 18 are);
- CGAL's b9: the OFF mesh with the training file's points (shifted into the mesh's frame; its
  unlabeled points, -1, the unknown label, shape the mesh but neither vote nor are scored), at a tenth;
- the SUM crop: from its labeled mesh alone (a cloud sampled on the faces by the run), and with a
  cloud sampled evenly on the faces by trimesh (`sample_surface_even`, 20 points per face, seed 1,
  labels from the faces), at a quarter and a tenth; both scored against the trimesh cloud;
- the 3DBAG block: the OBJ alone, its `o` objects as instances whose boundaries are kept
  (`--boundaries instance`), at a tenth; scored against a cloud sampled on its faces.

Inputs and finished runs are kept in --work, one JSON file per run beside its result: an
interrupted benchmark resumes where it stopped (--fresh runs everything again); the scores are
measured again from the results each time. The whole St-Barthelemy tile takes
the complete method many minutes: leave it out with --cases.

usage: benchmarks/real.py [--build DIR] [--data DIR] [--work DIR] [--cases a,b] [--methods a,b] [--fresh]
"""
import argparse
import json
import os
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from results_md import Table, built_cli, evaluate, run_measured, write_table

ROOT = Path(__file__).resolve().parents[1]
METHODS = {"geometry-only": ["--preset", "without_point_cloud"], "complete": [], "urban": ["--preset", "urban"],
           "lidar": ["--preset", "lidar"]}
MERGED = "+merged"  # a method run with its case's class map: "geometry-only+merged", "lidar+merged"
B9_SHIFT = (596693.5, 243676.0, 85.3436)  # b9_training.ply's georeference, off the mesh's centred frame


@dataclass
class Inputs:
    """A case's files: the original mesh, the cloud given to the run (None: the mesh alone) and
    the cloud it is scored against."""

    original: Path
    points: Path | None
    scored: Path


@dataclass
class Case:
    name: str
    prepare: object  # (sc, cli, data, work) -> Inputs
    ratio: float
    flags: list = field(default_factory=list)    # options of the run
    scoring: list = field(default_factory=list)  # options of its scoring
    merged: str | None = None  # a class map the case is also scored with


IGN_CLASSES = ["--classes", ROOT / "examples" / "classes" / "ign_lidar_hd.json"]  # its artefacts, 65, are noise


def ign_tile(file):
    def prepare(sc, cli, data, work):
        tin = work / f"{Path(file).stem}_tin.ply"
        if not tin.is_file():
            run_measured([cli, "mesh", data / file, "-o", tin, "--cell", "0.5", "--quiet", *IGN_CLASSES])
        return Inputs(tin, data / file, data / file)
    return prepare


def b9(sc, cli, data, work):
    points = work / "b9_training.ply"
    if not points.is_file():
        cloud = sc.read_points(data / "cgal_b9" / "b9_training.ply")
        sc.write_points(points, cloud.points - np.array(B9_SHIFT), cloud.labels)
    return Inputs(data / "cgal_b9" / "b9_mesh.off", points, points)


def sum_cloud(sc, data, work):
    """The SUM crop's cloud sampled by trimesh, independently of semcollapse's own sampling."""
    points = work / "sum_trimesh.ply"
    if not points.is_file():
        import trimesh

        mesh = sc.read_mesh(data / "sum_crop" / "tiny_test_c.ply")
        surface = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
        samples, face = trimesh.sample.sample_surface_even(surface, 20 * len(mesh.faces), seed=1)
        sc.write_points(points, samples, mesh.face_labels[face])
    return points


def sum_alone(sc, cli, data, work):
    return Inputs(data / "sum_crop" / "tiny_test_c.ply", None, sum_cloud(sc, data, work))


def sum_with_cloud(sc, cli, data, work):
    cloud = sum_cloud(sc, data, work)
    return Inputs(data / "sum_crop" / "tiny_test_c.ply", cloud, cloud)


def bag(sc, cli, data, work):
    points = work / "3dbag_sampled.ply"
    if not points.is_file():
        mesh = sc.read_mesh(data / "3dbag_gelderseplein.obj")
        cloud = sc.sample_faces(mesh.vertices, mesh.faces, np.zeros(len(mesh.faces), np.int32))
        sc.write_points(points, cloud.points, cloud.labels)
    return Inputs(data / "3dbag_gelderseplein.obj", None, points)


VEGETATION = "3,4,5=4"  # ASPRS low, medium and high vegetation: one class a surface can show
CASES = [Case("ign_myria3d_100x62m", ign_tile("ign_myria3d_100x62m.las"), 0.1, IGN_CLASSES, IGN_CLASSES, VEGETATION),
         Case("ign_building_50m", ign_tile("ign_building_50m.laz"), 0.1, IGN_CLASSES, IGN_CLASSES, VEGETATION),
         Case("ign_water_50m", ign_tile("ign_water_50m.laz"), 0.1, IGN_CLASSES, IGN_CLASSES, VEGETATION),
         Case("ign_stbarth_100m", ign_tile("ign_stbarth_100m.laz"), 0.1, IGN_CLASSES, IGN_CLASSES, VEGETATION),
         Case("cgal_b9", b9, 0.1),
         Case("sum_alone_quarter", sum_alone, 0.25), Case("sum_alone_tenth", sum_alone, 0.1),
         Case("sum_cloud_quarter", sum_with_cloud, 0.25), Case("sum_cloud_tenth", sum_with_cloud, 0.1),
         Case("3dbag_gelderseplein", bag, 0.1, ["--boundaries", "instance"])]


def flags(case, method):
    """The command-line options of a method (a METHODS key, or one + MERGED) on a case."""
    base = method.removesuffix(MERGED)
    return [*case.flags, *METHODS[base], *(["--class-map", case.merged] if method != base else [])]


def measure(args, sc, cli, case, method):
    """One run's figures: the run's own (from --work when an earlier run left them) and its scores,
    measured again each time from the result it left."""
    inputs = case.prepare(sc, cli, args.data, args.work)
    out, summary = args.work / f"{case.name}_{method}.ply", args.work / f"{case.name}_{method}.txt"
    record = args.work / f"run_{case.name}_{method}.json"
    if record.is_file() and out.is_file() and not args.fresh:
        run = json.loads(record.read_text())
    else:
        command = [cli, "simplify", inputs.original, *([inputs.points] if inputs.points else []), "-o", out,
                   "--ratio", case.ratio, "--no-metrics", "--threads", "1", *flags(case, method)]
        _, cpu, peak = run_measured(command, stdout_path=summary)
        text = summary.read_text()
        repaired = re.search(r"^repaired:\s*(.*)$", text, re.M)
        band = re.search(r"^band:\s*(\d+) points beyond (\S+)", text, re.M)
        run = dict(case=case.name, method=method, input_faces=len(sc.read_mesh(inputs.original).faces),
                   points=len(sc.read_points(inputs.scored).points), repaired=repaired[1] if repaired else "-",
                   band=f"{band[1]} beyond {float(band[2]):.2f}" if band else "-", cpu=cpu, peak=peak)
        record.write_text(json.dumps(run, indent=1))
    scores = evaluate(cli, inputs.original, inputs.scored, out, *case.scoring)
    merged = evaluate(cli, inputs.original, inputs.scored, out, *case.scoring, "--class-map", case.merged) \
        if case.merged else None
    return dict(run, scores=scores, merged=merged)


def labels(m):
    """Wrong points (on / off the surface), the floor (on) and the excess over it (on), in points."""
    return (f"{m['wrong_point_percent']:.3f} ({m['on_surface_wrong_point_percent']:.2f} / "
            f"{m['off_surface_wrong_point_percent']:.2f})",
            f"{m['floor_wrong_point_percent']:.3f} ({m['floor_on_surface_wrong_point_percent']:.2f})",
            f"{m['wrong_point_percent'] - m['floor_wrong_point_percent']:+.2f} "
            f"({m['on_surface_wrong_point_percent'] - m['floor_on_surface_wrong_point_percent']:+.2f})")


def cells(f, geometry_only):
    g = geometry_only or f
    m, gm = f["scores"], g["scores"]
    return (f["case"], f"{f['input_faces']} / {f['points']}", f["repaired"], f["method"], f["band"], m["faces"],
            *labels(m), *(labels(f["merged"]) if f["merged"] else ("-",) * 3),
            f"{m['mean_distance']:.4f} ({m['mean_distance'] / gm['mean_distance']:.2f}x)", f"{m['max_distance']:.3f}",
            f"{m['non_manifold_edges']} / {m['border_edges']}", f"{f['cpu']:.1f} ({f['cpu'] / g['cpu']:.1f}x)",
            f"{f['peak']:.0f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build")))
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "datasets" / "real")
    parser.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "semcollapse-real",
                        help="inputs made from the data and finished runs (kept: a new run resumes)")
    parser.add_argument("--cases", default=",".join(c.name for c in CASES), help="comma-separated case names")
    methods = [*METHODS, "geometry-only" + MERGED, "lidar" + MERGED]
    parser.add_argument("--methods", default=",".join(methods),
                        help="comma-separated: " + ", ".join(METHODS) + f", each also with {MERGED} (the case's class "
                        "map in the run: the IGN tiles')")
    parser.add_argument("--fresh", action="store_true", help="run again what --work already holds")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results.md")
    args = parser.parse_args()
    cli = built_cli(args.build, "real")
    if not args.data.is_dir():
        sys.exit(f"real: {args.data} not found: the real datasets are not on this machine")
    sys.path.insert(0, str(args.build / "python"))
    import semcollapse as sc

    args.work.mkdir(parents=True, exist_ok=True)
    chosen = args.cases.split(",")
    table = Table("case", "input faces / cloud points", "repaired", "method", "points left out (band)", "faces",
                  "wrong % (on / off the surface)", "floor % (on)", "excess over floor, pp (on)",
                  "merged: wrong % (on / off)", "merged: floor % (on)", "merged: excess, pp (on)",
                  "mean dist (vs geometry-only)", "max dist", "non-manifold / border edges",
                  "CPU s (vs geometry-only)", "peak MiB")
    for case in (c for c in CASES if c.name in chosen):
        baselines = {}  # geometry-only's figures, unmerged and merged: what the ratios compare with
        for method in args.methods.split(","):
            if method.endswith(MERGED) and not case.merged:
                continue
            figures = measure(args, sc, cli, case, method)
            merged = method.endswith(MERGED)
            if method.removesuffix(MERGED) == "geometry-only":
                baselines[merged] = figures
            table.add(*cells(figures, baselines.get(merged)))
    write_table(args.out, "real", "Real data", " on `../shared/datasets/real/` (see the module's docstring for the "
                "cases), one thread. Wrong points and their excess over the floor in percentage points of the "
                "scored cloud, and among its points on and off the original surface (within 0.3 of it, or "
                "beyond); merged: the IGN tiles scored again, floor and result alike, with ASPRS vegetation "
                f"({VEGETATION}) as one class; points left out: beyond the run's surface band; distances in the data's units "
                "(metres); x: the ratio to geometry-only's.", table)


if __name__ == "__main__":
    main()
