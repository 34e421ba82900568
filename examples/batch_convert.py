"""Mesh + labeled point cloud -> structured mesh, with Blender in background mode.

    blender -b --python examples/batch_convert.py -- --mesh M.ply --points P.ply|P.las --edges N \
        --out OUT.glb|.blend|.ply [--ratio R] [--max-cost C] [--preset NAME] [--classes asprs|sum|FILE.json]

Runs the add-on's own operators (installed and enabled from dist/semcollapse_blender.zip):
the importers, Simplify (synchronous here, printing progress lines) and an exporter chosen by
the extension of --out. Any failure prints one "Error: ..." line and exits with status 1.
"""

import argparse
import os
import sys

import addon_utils
import bpy

ADDON = "semcollapse_blender"
OUTPUTS = (".glb", ".blend", ".ply")
TABLES = ("asprs", "sum", "generic")


def fail(message):
    print(f"Error: {message}", file=sys.stderr, flush=True)
    sys.exit(1)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        fail(message)


def parse_args(argv):
    parser = Parser(prog="batch_convert.py", description="Mesh + labeled point cloud -> structured mesh")
    parser.add_argument("--mesh", required=True, help="dense mesh (PLY)")
    parser.add_argument("--points", required=True, help="labeled point cloud (PLY or LAS)")
    parser.add_argument("--edges", type=int, help="target edge count")
    parser.add_argument("--ratio", type=float, help="target share of the faces")
    parser.add_argument("--max-cost", type=float, help="stop before a collapse costs more")
    parser.add_argument("--out", required=True, help="output: .glb, .blend or .ply")
    parser.add_argument("--preset", help="a row of the paper's Table 1, e.g. without_point_cloud")
    parser.add_argument("--classes", default="asprs", help="asprs, sum, generic or a JSON class table")
    args = parser.parse_args(argv)
    if args.edges is None and args.ratio is None and args.max_cost is None:
        fail("give a target: --edges, --ratio or --max-cost")
    if (args.edges is not None and args.edges < 1) or (args.ratio is not None and not 0 < args.ratio <= 1) \
            or (args.max_cost is not None and args.max_cost < 0):
        fail("--edges must be >= 1, --ratio in (0, 1] and --max-cost >= 0")
    if os.path.splitext(args.out)[1].lower() not in OUTPUTS:
        fail(f"--out must end in {', '.join(OUTPUTS)}: {args.out}")
    json_classes = args.classes.endswith(".json")
    if not json_classes and args.classes not in TABLES:
        fail(f"--classes must be {', '.join(TABLES)} or a .json file: {args.classes}")
    for path in (args.mesh, args.points, *([args.classes] if json_classes else [])):
        if not os.path.isfile(path):
            fail(f"no such file: {path}")
    return args


def run(operator, **properties):
    """An operator call; its error report (already printed by Blender) ends the script."""
    try:
        operator(**properties)
    except RuntimeError:
        sys.exit(1)


def main():
    args = parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    bpy.ops.wm.read_homefile(use_empty=True)
    if not addon_utils.enable(ADDON, default_set=False) or not hasattr(bpy.types, "SEMCOLLAPSE_OT_simplify"):
        fail(f"the {ADDON} add-on is not installed: install dist/semcollapse_blender.zip in Blender's preferences")
    from semcollapse_blender import semcollapse as sc
    if args.preset and args.preset not in sc.preset_names():
        fail(f"unknown preset {args.preset!r}; choose from {', '.join(sc.preset_names())}")

    config = bpy.context.scene.semcollapse
    run(bpy.ops.semcollapse.import_mesh, filepath=os.path.abspath(args.mesh))
    config.mesh_object = bpy.context.active_object
    run(bpy.ops.semcollapse.import_points, filepath=os.path.abspath(args.points))
    config.points_object = cloud = bpy.context.active_object
    config.label_attribute = "label"
    config.instance_attribute = "instance" if "instance" in cloud.data.attributes else "NONE"
    config.target_edges = args.edges or 0
    config.target_ratio = args.ratio or 0
    config.max_cost = args.max_cost or 0
    if args.classes in TABLES:
        config.classes = args.classes
    else:
        config.classes, config.classes_file = "file", os.path.abspath(args.classes)
    if args.preset:
        run(bpy.ops.semcollapse.load_preset, preset=args.preset)

    run(bpy.ops.semcollapse.simplify)
    out = os.path.abspath(args.out)
    extension = os.path.splitext(out)[1].lower()
    if extension == ".glb":
        run(bpy.ops.export_scene.gltf, filepath=out, export_format='GLB', use_selection=True,
            export_attributes=True)
    elif extension == ".blend":
        run(bpy.ops.wm.save_as_mainfile, filepath=out)
    else:
        run(bpy.ops.semcollapse.export_mesh, filepath=out)
    print(f"Wrote {out}")


main()
