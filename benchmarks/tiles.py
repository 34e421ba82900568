#!/usr/bin/env python3
"""Scaling of tiled runs on generated cities (examples/make_city.py).

For each city side, a single simplify() run (where asked) against simplify_tiled()
with 1 and 2 workers: input faces and points, wall and CPU time, peak RSS of the
client and of each worker, result edges, wrong-point %, mean distance, non-manifold
and border edges, and the machine's load. The single run keeps the tiled run's edge
count. Each run is its own process (clean peak RSS). Writes docs/scaling.md and the
log-log plot docs/media/scaling.png; every result also goes to --results (JSON) so
that an interrupted benchmark resumes where it stopped.

usage: .venv/bin/python benchmarks/tiles.py [--runs 250:single,1,2 500:single,1,2 700:1,2]
       [--data DIR] [--tile-size 100] [--ratio 0.1] [--results FILE]
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BUILD = Path(os.environ.get("SEMCOLLAPSE_BUILD", ROOT / "build"))
DEFAULT_RUNS = ["250:single,1,2", "500:single,1,2", "700:1,2"]


def city(data, size):
    folder = data / f"city_{size}"
    if not (folder / "city_points.ply").is_file():
        subprocess.run([sys.executable, ROOT / "examples" / "make_city.py", str(size), folder], check=True,
                       stdout=subprocess.DEVNULL)
    return folder / "city_mesh.ply", folder / "city_points.ply"


def edges_of(faces):
    """(edges, border edges) of a triangle mesh."""
    import numpy as np

    pairs = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1).astype(np.int64)
    _, counts = np.unique(pairs[:, 0] * (faces.max() + 1) + pairs[:, 1], return_counts=True)
    return len(counts), int(np.count_nonzero(counts == 1))


def cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def measure_one(size, mode, args):
    """One run in this process; returns its figures."""
    sys.path.insert(0, str(BUILD / "python"))
    import semcollapse as sc

    mesh_path, points_path = city(args.data, size)
    load = os.getloadavg()[0]
    start, cpu = time.perf_counter(), cpu_seconds()
    workers_rss, workers_cpu, each_cpu = [], 0.0, []
    if mode == "single":
        mesh, cloud = sc.read_mesh(mesh_path), sc.read_points(points_path)
        result = sc.simplify(mesh.vertices, mesh.faces, cloud.points, cloud.labels, target_edges=args.edges)
        wall = time.perf_counter() - start
        vertices, faces, labels = result.vertices, result.faces, result.face_labels
        input_faces, input_points = len(mesh.faces), len(cloud.points)
    else:
        from distributed import Client, LocalCluster

        with LocalCluster(n_workers=int(mode), threads_per_worker=1, processes=True) as cluster, \
                Client(cluster) as client:
            result = sc.simplify_tiled(mesh_path, points_path, args.data / f"result_{size}_{mode}.ply",
                                       tile_size=args.tile_size, target_ratio=args.ratio, client=client)
            wall = time.perf_counter() - start
            usage = client.run(lambda: resource.getrusage(resource.RUSAGE_SELF))
            workers_rss = sorted(u.ru_maxrss / 1024 for u in usage.values())
            each_cpu = sorted(u.ru_utime + u.ru_stime for u in usage.values())
            workers_cpu = sum(each_cpu)
        vertices, faces, labels = result.vertices, result.faces, result.face_labels
        input_faces, input_points = result.input_faces, result.input_points
    client_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # before the evaluation
    if mode != "single":
        mesh, cloud = sc.read_mesh(mesh_path), sc.read_points(points_path)
    figures = {"size": size, "mode": mode, "input_faces": input_faces, "input_points": input_points,
               "wall": wall, "cpu": cpu_seconds() - cpu + workers_cpu, "client_cpu": cpu_seconds() - cpu, "load_before": load,
               "load_after": os.getloadavg()[0],
               "client_rss": client_rss, "workers_rss": workers_rss, "workers_cpu": each_cpu}
    metrics = sc.evaluate(mesh.vertices, mesh.faces, cloud.points, cloud.labels, vertices, faces, labels)
    edges, border = edges_of(faces)
    figures.update(edges=edges, border_edges=border, input_border_edges=edges_of(mesh.faces)[1],
                   wrong_point_percent=metrics.wrong_point_percent, mean_distance=metrics.mean_distance,
                   non_manifold_edges=metrics.non_manifold_edges)
    return figures


def run_child(size, mode, args, edges):
    command = [sys.executable, __file__, "--one", f"{size}:{mode}", "--data", str(args.data),
               "--tile-size", str(args.tile_size), "--ratio", str(args.ratio), "--edges", str(edges or 0)]
    out = subprocess.run(command, check=True, stdout=subprocess.PIPE, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def write_report(results, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    media = ROOT / "docs" / "media"
    media.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    for mode in sorted({r["mode"] for r in results}):
        rows = sorted((r for r in results if r["mode"] == mode), key=lambda r: r["input_faces"])
        label = "single run" if mode == "single" else f"tiled, {mode} worker{'s' if mode != '1' else ''}"
        faces = [r["input_faces"] for r in rows]
        line, = ax.plot(faces, [r["wall"] for r in rows], "o-", label=f"{label}, wall")
        ax.plot(faces, [r["cpu"] for r in rows], "s--", color=line.get_color(), label=f"{label}, CPU")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("input faces")
    ax.set_ylabel("time (s)")
    ax.set_title(f"semcollapse on generated cities ({args.tile_size:g} m tiles, ratio {args.ratio:g})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(media / "scaling.png", dpi=110)

    lines = ["# Scaling: whole cities in tiles", "",
             f"`benchmarks/tiles.py` on cities from `examples/make_city.py` (0.7 m mesh spacing: about 4 faces "
             f"and 4 points per m2), simplified to {args.ratio:g} of their faces in {args.tile_size:g} m tiles; "
             "the single run keeps the tiled run's edge count. Each run is a fresh process (and a fresh "
             "LocalCluster of one-thread workers, whose start counts in the wall time). CPU is the client's "
             "and the workers' user + system time (the client's alone in brackets). "
             "Load is the 1-minute load average before and after the run (2 cores: above 2 means other "
             "work competed for the cores, and wall times grow with it).", "",
             "![time against faces](media/scaling.png)", "",
             "| side (m) | run | faces | points | wall (s) | CPU (client) (s) | load | client RSS (MiB) | worker RSS "
             "(MiB) | edges | wrong points % | mean distance (m) | non-manifold | border (input) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(results, key=lambda r: (r["size"], r["mode"] != "single", r["mode"])):
        run = "single" if r["mode"] == "single" else f"tiled, {r['mode']}w"
        workers = ", ".join(f"{x:.0f}" for x in r["workers_rss"]) or "-"
        lines.append(f"| {r['size']} | {run} | {r['input_faces']} | {r['input_points']} | {r['wall']:.1f} | "
                     f"{r['cpu']:.0f} ({r['client_cpu']:.0f}) | {r['load_before']:.1f}-{r['load_after']:.1f} | {r['client_rss']:.0f} | "
                     f"{workers} | {r['edges']} | {r['wrong_point_percent']:.3f} | {r['mean_distance']:.4f} | "
                     f"{r['non_manifold_edges']} | {r['border_edges']} ({r['input_border_edges']}) |")
    lines += ["", "## Against the acceptance figures", ""] + (checks(results) or ["(not enough runs yet)"])
    (ROOT / "docs" / "scaling.md").write_text("\n".join(lines) + "\n")


def checks(results):
    """The issue's acceptance ratios, from the runs there are."""
    run = {(r["size"], r["mode"]): r for r in results}
    lines = []
    tiled, single = run.get((250, "2")) or run.get((250, "1")), run.get((250, "single"))
    if tiled and single:
        lines.append(f"- 250 m, tiled against single at {single['edges']} / {tiled['edges']} edges: wrong points "
                     f"{tiled['wrong_point_percent'] / max(single['wrong_point_percent'], 1e-12):.2f}x, mean distance "
                     f"{tiled['mean_distance'] / single['mean_distance']:.2f}x (at most 1.2x); "
                     f"{tiled['non_manifold_edges']} non-manifold edges.")
    for workers in ("1", "2"):
        small, large = run.get((250, workers)), run.get((500, workers))
        if small and large:
            lines.append(f"- 500 m against 250 m, {workers} worker(s): wall {large['wall'] / small['wall']:.2f}x, "
                         f"CPU {large['cpu'] / small['cpu']:.2f}x (at most 4.5x).")
        small, large = run.get((250, workers)), run.get((700, workers))
        if small and large:
            lines.append(f"- Peak RSS per worker, 700 m against 250 m, {workers} worker(s): "
                         f"{max(large['workers_rss']) / max(small['workers_rss']):.2f}x (at most 1.3x).")
    for size in (250, 500, 700):
        one, two = run.get((size, "1")), run.get((size, "2"))
        if one and two:
            lines.append(f"- {size} m, 2 workers against 1: {one['wall'] / two['wall']:.2f}x faster (at least 1.7x).")
        if (size, "2") in run and size == 500:
            lines.append(f"- 500 m with 2 workers: {run[(size, '2')]['wall']:.0f} s (under 300 s), "
                         f"{run[(size, '2')]['input_faces']} input faces.")
    busy = [r for r in results if max(r["load_before"], r["load_after"]) > (os.cpu_count() or 1)]
    if busy:
        lines.append(f"- {len(busy)} of {len(results)} runs had a load above the machine's {os.cpu_count()} cores: "
                     "their wall times, and the ratios of them, measure how the cores were shared more than "
                     "semcollapse; their CPU times still hold.")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", nargs="+", default=DEFAULT_RUNS,
                        help="SIDE:MODE,... with MODE single or a worker count (default: %(default)s)")
    parser.add_argument("--data", type=Path, default=Path("/tmp/semcollapse-cities"),
                        help="generated cities and results (default: %(default)s)")
    parser.add_argument("--tile-size", type=float, default=100.0)
    parser.add_argument("--ratio", type=float, default=0.1)
    parser.add_argument("--results", type=Path, help="JSON of finished runs (default: DATA/results.json)")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    parser.add_argument("--edges", type=int, default=0, help=argparse.SUPPRESS)
    args = parser.parse_args()
    args.data.mkdir(parents=True, exist_ok=True)
    if args.one:
        size, mode = args.one.split(":")
        print(json.dumps(measure_one(int(size), mode, args)))
        return

    path = args.results or args.data / "results.json"
    results = json.loads(path.read_text()) if path.is_file() else []
    for spec in args.runs:
        size, modes = spec.split(":")
        # Tiled runs first: the single run keeps the edge count of the tiled one.
        for mode in sorted(modes.split(","), key=lambda m: m == "single"):
            if any(r["size"] == int(size) and r["mode"] == mode for r in results):
                continue
            tiled = [r for r in results if r["size"] == int(size) and r["mode"] != "single"]
            edges = tiled[0]["edges"] if tiled else 0
            if mode == "single" and not edges:
                sys.exit(f"tiles: the single run of {size} m needs a tiled run of the same city first")
            figures = run_child(int(size), mode, args, edges)
            results.append(figures)
            path.write_text(json.dumps(results, indent=1))
            print(json.dumps(figures), flush=True)
            write_report(results, args)
    write_report(results, args)


if __name__ == "__main__":
    main()
