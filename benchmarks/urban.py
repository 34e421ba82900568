#!/usr/bin/env python3
"""Geometry-only against the complete method on generated cities (examples/make_city.py).

For each city side, area-uniform and airborne sampling, without and with 0.5 % of
the labels flipped at random: geometry-only, the complete method with the paper's
weights and with the urban preset (beta and gamma a thousandth of the paper's, the
Poisson occupancy test), each at a tenth of the input's edges, and their wrong-point %
against the labels given and against the noise-free ones (make_city's true_label),
unknown-face %, mean and max distance, contour length, CPU time of the simplification
(user + system), and the sanity counts. The table
goes to its section of docs/results.md, beside Table 1.

Scenes and results are kept in --work, one JSON file per run: an interrupted or
extended benchmark resumes where it stopped (--fresh runs everything again). The
250 m cities take minutes per complete run on a loaded machine: ask for them with
--sizes 120,250.

usage: benchmarks/urban.py [--build DIR] [--sizes 120] [--work DIR] [--threads 1] [--fresh]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from results_md import built_cli, evaluate, run_measured, write_section
from tiles import edges_of

ROOT = Path(__file__).resolve().parents[1]
SAMPLINGS = ["uniform", "airborne"]
FLIPS = [0.0, 0.005]
METHODS = {"geometry-only": ["--preset", "without_point_cloud"], "complete": [], "urban": ["--preset", "urban"]}
RATIO = 10  # the result keeps 1 / RATIO of the input's edges
# The acceptance: airborne 120 m city, 0.5 % flips, a tenth of its edges.
ACCEPTANCE = (120, "airborne", 0.005)


def scene(work, size, sampling, flips):
    folder = work / f"city_{size:g}_{sampling}_{flips:g}"
    if not (folder / "city_points.ply").is_file():
        subprocess.run([sys.executable, ROOT / "examples" / "make_city.py", f"{size:g}", folder, "--sampling", sampling,
                        "--label-flips", str(flips)], check=True, stdout=subprocess.DEVNULL)
    return folder


def input_edges(cli_build, mesh):
    sys.path.insert(0, str(cli_build / "python"))
    import semcollapse as sc

    return edges_of(sc.read_mesh(mesh).faces)[0]


def measure(args, cli, size, sampling, flips, method):
    """One run's figures, from --work when an earlier run left them."""
    record = args.work / f"run_{size:g}_{sampling}_{flips:g}_{method}.json"
    if record.is_file() and not args.fresh:
        return json.loads(record.read_text())
    folder = scene(args.work, size, sampling, flips)
    mesh, points = folder / "city_mesh.ply", folder / "city_points.ply"
    edges = input_edges(args.build, mesh) // RATIO
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "result.ply"
        wall, cpu, peak = run_measured([cli, "simplify", mesh, points, "-o", out, "--edges", str(edges), "--quiet",
                                        "--no-metrics", "--threads", str(args.threads)] + METHODS[method])
        given = evaluate(cli, mesh, points, out)
        clean = evaluate(cli, mesh, points, out, "--label-property", "true_label") if flips > 0 else given
    figures = dict(size=size, sampling=sampling, flips=flips, method=method, edges=given["edges"],
                   faces=given["faces"], wrong_given=given["wrong_point_percent"],
                   wrong_clean=clean["wrong_point_percent"], unknown=100 * given["unknown_faces"] / given["faces"],
                   mean=given["mean_distance"], max=given["max_distance"], contour=given["contour_length"],
                   non_manifold=given["non_manifold_edges"], degenerate=given["degenerate_faces"], cpu=cpu,
                   wall=wall, peak=peak)
    record.write_text(json.dumps(figures, indent=1))
    return figures


def row(f):
    return (f"| {f['size']:g} m | {f['sampling']} | {100 * f['flips']:g} % | {f['method']} | {f['edges']} | "
            f"{f['wrong_given']:.3f} | {f['wrong_clean']:.3f} | {f['unknown']:.2f} | {1000 * f['mean']:.2f} | "
            f"{1000 * f['max']:.0f} | {f['contour']:.0f} | {f['cpu']:.1f} | {f['non_manifold']} / {f['degenerate']} |")


def acceptance(runs):
    """The issue's criteria on the acceptance case, as lines of text (empty if it was not run)."""
    case = {r["method"]: r for r in runs if (r["size"], r["sampling"], r["flips"]) == ACCEPTANCE}
    if len(case) < len(METHODS):
        return []
    lines = []
    for method in ("complete", "urban"):
        lines += ["", f"Acceptance case (airborne 120 m city, 0.5 % flips, a tenth of its edges), {method}:", ""]
        lines += [f"- {'met' if ok else 'NOT met'}: {text}" for text, ok in checks(case[method], case["geometry-only"])]
    return lines[1:]


def checks(c, g):
    """The issue's criteria, for the result c against geometry-only's g."""
    return [(f"unknown faces {c['unknown']:.2f} % (below 2 %)", c["unknown"] < 2),
            (f"wrong points against the noise-free labels {c['wrong_clean']:.3f} % against geometry-only's "
             f"{g['wrong_clean']:.3f} % (at most half)", c["wrong_clean"] <= 0.5 * g["wrong_clean"]),
            (f"mean distance {1000 * c['mean']:.2f} mm, {c['mean'] / g['mean']:.2f}x geometry-only's "
             f"{1000 * g['mean']:.2f} mm (at most 1.5x)", c["mean"] <= 1.5 * g["mean"]),
            (f"{c['non_manifold']} non-manifold edges, {c['degenerate']} degenerate faces (none)",
             c["non_manifold"] == 0 and c["degenerate"] == 0)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build")))
    parser.add_argument("--sizes", default="120", help="city sides (m), comma-separated; 120,250 for the whole table")
    parser.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "semcollapse-urban",
                        help="scenes and finished runs (kept: a new run resumes)")
    parser.add_argument("--threads", type=int, default=1, help="worker threads of each run (CPU time is reported)")
    parser.add_argument("--fresh", action="store_true", help="run again what --work already holds")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results.md")
    args = parser.parse_args()
    cli = built_cli(args.build, "urban")
    args.work.mkdir(parents=True, exist_ok=True)

    lines = ["| city | sampling | flips | method | edges | wrong % (given) | wrong % (noise-free) | unknown faces % | "
             "mean dist (mm) | max dist (mm) | contour (m) | CPU (s) | non-manifold / degenerate |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    print("\n".join(lines), flush=True)
    runs = []
    for size in (float(s) for s in args.sizes.split(",")):
        for sampling in SAMPLINGS:
            for flips in FLIPS:
                for method in METHODS:
                    runs.append(measure(args, cli, size, sampling, flips, method))
                    lines.append(row(runs[-1]))
                    print(lines[-1], flush=True)
    verdict = acceptance(runs)
    print("\n".join([""] + verdict))

    header = ("## Generated cities: geometry-only against the complete method\n\n"
              "Generated by `benchmarks/urban.py` on cities from `examples/make_city.py` (0.7 m mesh spacing, "
              "4 points per m2 of surface, or of horizontal footprint when airborne: walls 5 %, flight strips 1, "
              "0.55 and 1.6 times, ponds 2 %), each simplified to a tenth of its edges with the default parameters "
              "(complete, the paper's weights), the `urban` preset (complete, beta and gamma a thousandth of the "
              "paper's, `--occupancy poisson`) or the `without_point_cloud` preset (geometry-only, whose faces "
              "take their points' majority at the end). Flips: share of the points given another class at random; wrong points "
              "against the labels given and against the noise-free ones (`true_label`; the boundary noise both "
              "share stays). Distances in mm; CPU: user + system time of the simplification, one thread.\n\n")
    write_section(args.out, "urban", header + "\n".join(lines + [""] + verdict))
    print(f"\nwritten to {args.out}")


if __name__ == "__main__":
    main()
