#!/usr/bin/env python3
"""Times semcollapse against plain geometric decimation, with the quality of each result.

For each case (the Bunny at 2,500 edges, the Fandisk at 1,000, the generated cities of 60, 120 and
240 m at 15,000 edges per 120 m square, 4 million points over 200 faces) it runs CGAL's
Lindstrom-Turk edge collapse, meshoptimizer's simplifier, semcollapse geometry-only
(`--preset without_point_cloud`) and the complete method, each several times, and prints CPU and
wall time (min and median), peak RSS and the paper's quality columns. The baselines' faces are
labeled by majority vote (semcollapse.label_faces) before their wrong points are counted. The
table is also written to docs/speed.md, above the sections written by hand there (from its first
"## " heading), which are kept.

The baselines are built on first use from benchmarks/baselines; `scripts/setup.sh --bench`
installs what they need (CGAL, meshoptimizer). The cities come from examples/make_city.py and the
dense cloud from benchmarks/dense_cloud.py, generated into a temporary folder; the dense case runs
once per tool (minutes), the others --runs times.

usage: benchmarks/speed.py [--build DIR] [--datasets DIR] [--runs 3] [--cases bunny,fandisk,city60,...] [--tools ...]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from results_md import Table, run_measured

ROOT = Path(__file__).resolve().parents[1]
DATASETS = ROOT.parent / "shared" / "datasets"  # --datasets overrides
TOOLS = ["cgal-lt", "meshopt", "geometry-only", "complete"]


def dataset_case(name, edges):
    def make(_tmp):
        mesh, points = DATASETS / f"{name}_mesh.ply", DATASETS / f"{name}_pc_labeled.ply"
        if not mesh.exists():
            sys.exit(f"speed: {mesh} not found (the shared datasets)")
        return mesh, points, edges
    return make


def city_case(size):
    def make(tmp):
        folder = tmp / f"city{size}"
        subprocess.run([sys.executable, ROOT / "examples" / "make_city.py", str(size), folder], check=True,
                       stdout=subprocess.DEVNULL)
        return folder / "city_mesh.ply", folder / "city_points.ply", round(15000 * (size / 120) ** 2)
    return make


def dense_case(count):
    def make(tmp):
        sys.path.insert(0, str(ROOT / "benchmarks"))
        import dense_cloud
        return (*dense_cloud.write(tmp / "dense", count), dense_cloud.TARGET_EDGES)
    return make


CASES = {"bunny": dataset_case("bunny", 2500), "fandisk": dataset_case("fandisk", 1000),
         "city60": city_case(60), "city120": city_case(120), "city240": city_case(240),
         "dense4m": dense_case(4_000_000)}
SINGLE_RUN = {"dense4m"}  # minutes per run


def baselines(build):
    """The decimate binary of benchmarks/baselines, configured and built once in BUILD/baselines."""
    binary = build / "baselines" / "decimate"
    subprocess.run(["cmake", "-S", ROOT / "benchmarks" / "baselines", "-B", build / "baselines",
                    "-DCMAKE_BUILD_TYPE=Release"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build / "baselines"], check=True, stdout=subprocess.DEVNULL)
    return binary


def command(tool, cli, decimate, mesh, points, out, edges, threads):
    if tool in ("cgal-lt", "meshopt"):
        return [decimate, tool, mesh, out, str(edges)]
    preset = "complete" if tool == "complete" else "without_point_cloud"
    return [cli, "simplify", mesh, points, "-o", out, "--edges", str(edges), "--preset", preset,
            "--quiet", "--no-metrics", "--threads", str(threads)]


def quality(sc, original, cloud, out):
    result = sc.read_mesh(out)
    labels = result.face_labels
    if labels is None:  # a baseline: its faces take their points' majority
        labels = sc.label_faces(result.vertices, result.faces, cloud.points, cloud.labels)
    m = sc.evaluate(original.vertices, original.faces, cloud.points, cloud.labels,
                    result.vertices, result.faces, labels)
    edges = len({tuple(sorted(e)) for f in result.faces for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))})
    return edges, m


def main():
    global DATASETS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build")))
    parser.add_argument("--datasets", type=Path, default=DATASETS, help="folder of the Bunny and Fandisk")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--threads", type=int, default=0, help="semcollapse's --threads (0: every core)")
    parser.add_argument("--tools", default=",".join(TOOLS))
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "speed.md")
    args = parser.parse_args()
    DATASETS = args.datasets
    build = args.build.resolve()
    sys.path.insert(0, str(build / "python"))
    import semcollapse as sc

    cli = build / "bin" / "semcollapse"
    decimate = baselines(build)
    table = Table("case", "tool", "CPU s min / median", "wall s min / median", "peak MiB", "edges", "mean dist",
                  "max dist", "wrong point %", "contour", "CPU / CGAL LT")
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases.split(","):
            mesh, points, edges = CASES[case](Path(tmp))
            original, cloud = sc.read_mesh(mesh), sc.read_points(points)
            reference = None
            for tool in args.tools.split(","):
                out = Path(tmp) / f"{case}_{tool}.ply"
                runs = [run_measured(command(tool, cli, decimate, mesh, points, out, edges, args.threads))
                        for _ in range(1 if case in SINGLE_RUN else args.runs)]
                wall = sorted(r[0] for r in runs)
                cpu = sorted(r[1] for r in runs)
                peak = max(r[2] for r in runs)
                if tool == "cgal-lt":
                    reference = statistics.median(cpu)
                kept, m = quality(sc, original, cloud, out)
                ratio = f"{statistics.median(cpu) / reference:.1f}x" if reference else "-"
                table.add(case, tool, f"{cpu[0]:.2f} / {statistics.median(cpu):.2f}",
                          f"{wall[0]:.2f} / {statistics.median(wall):.2f}", f"{peak:.0f}", kept,
                          f"{m.mean_distance:.4g}", f"{m.max_distance:.4g}", f"{m.wrong_point_percent:.3f}",
                          f"{m.contour_length:.4g}", ratio)

    load = os.getloadavg()[0]
    header = ("# Speed\n\nGenerated by `benchmarks/speed.py` on this project's machine (2 cores, load "
              f"{load:.1f} at the end). Each tool ran {args.runs} times (the dense case once), semcollapse with "
              f"`--threads {args.threads}`; CPU is user + system time of the process. Baseline faces are labeled by majority vote before their wrong points are counted. "
              "Distances in the file's unit (metres for the Bunny and the cities).\n\n")
    # The hand-written sections after the table (from the first "## " heading) stay.
    old = args.out.read_text() if args.out.exists() else ""
    notes = old[old.index("\n## "):] if "\n## " in old else ""
    args.out.write_text(header + str(table) + "\n" + notes)
    print(f"\nwritten to {args.out}")


if __name__ == "__main__":
    main()
