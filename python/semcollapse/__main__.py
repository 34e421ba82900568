"""python3 -m semcollapse tiles MESH POINTS -o OUT.ply: a whole city in tiles on Dask.

Errors end with one `semcollapse: error:` line and exit code 1 (bad input) or 2
(command-line mistake), Ctrl-C with exit code 130; no output file is written then.
"""

from __future__ import annotations

import argparse
import sys
import time

from ._tiles import check_inputs, local_client, simplify_tiled


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        print(f"semcollapse: error: {message} (see --help)", file=sys.stderr)
        sys.exit(2)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python3 -m semcollapse",
                                     description="semcollapse commands that need Python (the native "
                                                 "`semcollapse` command has the others).")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    tiles = commands.add_parser(
        "tiles", help="simplify a whole city in tiles on Dask into one seamless mesh",
        description="Simplifies a mesh of any size in square tiles, as Dask tasks, in two passes (the second "
                    "on tiles shifted by half a tile), and welds them into one mesh. MESH: binary PLY "
                    "triangle mesh; POINTS: labeled binary PLY or LAS cloud (both memory-mapped).")
    tiles.add_argument("mesh", metavar="MESH")
    tiles.add_argument("points", metavar="POINTS")
    tiles.add_argument("-o", "--output", required=True, metavar="OUT.ply", help="the welded result (binary PLY)")
    target = tiles.add_mutually_exclusive_group(required=True)
    target.add_argument("--ratio", type=float, help="share of the input faces kept, in (0, 1]")
    target.add_argument("--edges", type=int, help="about this many edges in the whole result")
    tiles.add_argument("--tile-size", type=float, default=100.0, metavar="METRES", help="tile side (default 100)")
    tiles.add_argument("--halo", type=float, default=3.0, metavar="METRES",
                       help="margin of locked neighbouring faces and their points each tile sees (default 3)")
    where = tiles.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="run on the Dask cluster of this scheduler")
    tiles.add_argument("--tiles-dir", metavar="DIR", help="also write each final tile as its own PLY here")
    tiles.add_argument("--preset", default="complete", help="parameters of a Table 1 row, or urban for cities in metres (default complete)")
    return parser


def _duration(seconds: float) -> str:
    minutes, seconds = divmod(int(round(seconds)), 60)
    return f"{minutes}m{seconds:02d}s" if minutes else f"{seconds}s"


class _ProgressLine:
    """tiles done/total and the time left, rewritten in place on the terminal."""

    shown = False

    def __call__(self, done: int, total: int, eta: float | None) -> None:
        left = "" if eta is None else f", about {_duration(eta)} left"
        print(f"\rtiles {done}/{total}{left}   ", end="", file=sys.stderr, flush=True)
        self.shown = True

    def end(self) -> None:
        if self.shown:
            print(file=sys.stderr)


def _client(args: argparse.Namespace):  # distributed.Client
    from distributed import Client

    return Client(args.scheduler, timeout=30) if args.scheduler else local_client(args.workers)


def _tiles(args: argparse.Namespace, progress: _ProgressLine) -> None:
    from . import Params

    params = Params.preset(args.preset)
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers: expected at least 1, got {args.workers}")
    check_inputs(args.mesh, args.points, args.output, tile_size=args.tile_size, halo=args.halo,
                 target_ratio=args.ratio, target_edges=args.edges, params=params)
    client = _client(args)
    try:
        print(f"semcollapse: Dask dashboard at {client.dashboard_link}", file=sys.stderr)
        start = time.perf_counter()
        result = simplify_tiled(args.mesh, args.points, args.output, tile_size=args.tile_size,
                                target_ratio=args.ratio, target_edges=args.edges, halo=args.halo, params=params,
                                client=client, progress=progress, tiles_dir=args.tiles_dir)
    finally:
        cluster = client.cluster
        client.close()
        if cluster is not None:
            cluster.close()
    progress.end()
    print(f"{args.output}: {len(result.faces)} faces from {result.input_faces} in {len(result.tiles)} tiles "
          f"({_duration(time.perf_counter() - start)})")


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    progress = _ProgressLine()
    try:
        _tiles(args, progress)
    except (ValueError, OSError, TypeError) as error:
        progress.end()
        print(f"semcollapse: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # Ctrl-C: the cluster is closed, no output written
        progress.end()
        print("semcollapse: cancelled", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
