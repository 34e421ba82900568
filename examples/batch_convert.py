"""Mesh + labeled point cloud -> structured mesh, with Blender in background mode.

    blender -b --python examples/batch_convert.py -- --mesh M.ply --points P.ply|P.las --edges N \
        --out OUT.glb|.blend|.ply [--ratio R] [--max-cost C] [--preset NAME] [--classes asprs|sum|FILE.json]

Blender as a Python module (bpy 4.2+) runs it too: python examples/batch_convert.py -- --mesh ...

Runs the add-on's own operators, found whether it is installed as an extension (Blender 4.2+,
module bl_ext.<repository>.semcollapse_blender) or as a legacy add-on (semcollapse_blender):
the importers, Simplify (synchronous here, printing progress lines) and an exporter chosen by
the extension of --out. Any failure prints one "Error: ..." line and exits with status 1.
"""

import argparse
import importlib
import os
import sys

import bpy
import addon_utils  # after bpy: Blender as a module provides it from there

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
    parser.add_argument("--preset", help="a row of the paper's Table 1 (e.g. without_point_cloud), or urban for cities in metres")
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


def enable_addon():
    """Enables the installed add-on, as an extension or a legacy add-on; returns its semcollapse package."""
    names = [m.__name__ for m in addon_utils.modules() if m.__name__.rsplit(".", 1)[-1] == ADDON]
    for name in names:
        if addon_utils.enable(name, default_set=False) and hasattr(bpy.types, "SEMCOLLAPSE_OT_simplify"):
            return importlib.import_module(f"{name}.native").sc
    found = f" ({', '.join(names)} did not load: see the message above)" if names else ""
    fail(f"the {ADDON} add-on is not installed{found}: install dist/{ADDON}-<version>.zip (Blender 4.2+) "
         f"or dist/{ADDON}.zip (3.x)")


def main():
    args = parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    bpy.ops.wm.read_homefile(use_empty=True)
    sc = enable_addon()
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
    print(f"Wrote {out}", flush=True)
    if not bpy.app.binary_path and bpy.app.version[:2] == (4, 2):
        # Blender 4.2 as a Python module (it has no binary) crashes in its exit handlers after a glTF
        # export, freeing Python classes once Python has shut down: end here, everything is written.
        sys.stderr.flush()
        os._exit(0)


main()
