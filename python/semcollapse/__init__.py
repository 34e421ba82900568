"""semcollapse: dense mesh + labeled point cloud -> simplified, semantically labeled mesh.

An implementation of "Semantic Edge Collapse" on numpy arrays::

    import semcollapse as sc

    mesh = sc.read_mesh("city_mesh.ply")
    cloud = sc.read_points("city_points.ply")
    result = sc.simplify(mesh.vertices, mesh.faces, cloud.points, cloud.labels, target_edges=5000,
                         progress=lambda fraction, phase: print(f"{phase} {fraction:.0%}"))
    sc.write_mesh("structured.ply", result.vertices, result.faces, result.face_labels,
                  classes=sc.ClassTable.asprs())

Long calls release the GIL. Bad input raises ValueError with a message naming the argument.
"""

from . import _core
from ._analysis import Metrics, check_overlap, evaluate, label_faces
from ._classes import ClassTable
from ._gltf import tileset_path, write_gltf, write_tileset
from ._io import (Mesh, PointCloud, instance_property_names, label_property_names, read_mesh, read_points, write_mesh,
                  write_points)
from ._params import Params, preset_description, preset_names
from ._pipeline import CancelToken, Cancelled, Result, RunStats, simplify
from ._surface import mesh_from_points, sample_faces
from ._tiles import TiledResult, TileStats, simplify_tiled

__version__: str = _core.__version__

__all__ = [
    "CancelToken",
    "Cancelled",
    "ClassTable",
    "Mesh",
    "Metrics",
    "Params",
    "PointCloud",
    "Result",
    "RunStats",
    "TileStats",
    "TiledResult",
    "__version__",
    "check_overlap",
    "evaluate",
    "instance_property_names",
    "label_faces",
    "label_property_names",
    "mesh_from_points",
    "preset_description",
    "preset_names",
    "read_mesh",
    "read_points",
    "sample_faces",
    "simplify",
    "simplify_tiled",
    "tileset_path",
    "write_gltf",
    "write_mesh",
    "write_points",
    "write_tileset",
]
