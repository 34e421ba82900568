# Types of the native module; the public API (semcollapse/*.py) is annotated inline.
# Arrays arrive checked by the package: C-contiguous float64 (n, 3) and int32.
from typing import Any, Callable, Literal, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

_Float = npt.NDArray[np.float64]
_Int = npt.NDArray[np.int32]
_Boundaries = Literal["label", "instance", "both"]
_Occupancy = Literal["paper", "auto", "poisson"]

class Cancelled(Exception): ...

class Params:
    _fields: tuple[str, ...]
    lambda1: float
    lambda2: float
    lambda3: float
    lambda4: float
    lambda5: float
    lambda6: float
    lambda7: float
    alpha: float
    beta: float
    gamma: float
    delta: float
    surface_distances: bool
    unsampled_surface: bool
    geometric_candidate: bool
    svm_c: float
    svm_max_error: float
    edge_point_neighbours: int
    label_support: int
    max_fold_angle: float
    division_angle: float
    max_division_rounds: int
    use_point_cloud: bool
    segmentation_placement: bool
    direct_search: bool
    initial_division: bool
    edge_points: bool
    point_fraction: float
    boundaries: _Boundaries
    surface_band: float
    repair: bool
    weld_distance: float
    lock_border: bool
    occupancy: _Occupancy
    min_occupancy: float
    unknown_label: int
    target_edges: int
    target_ratio: float
    max_cost: float
    seed: int
    threads: int
    def __init__(self) -> None: ...
    def validate(self) -> None: ...

param_table: tuple[dict[str, Any], ...]
metric_fields: tuple[str, ...]

def preset(name: str) -> Params: ...
def preset_names() -> list[str]: ...
def preset_description(name: str) -> str: ...

class Progress:
    def __init__(self) -> None: ...
    @property
    def fraction(self) -> float: ...
    @property
    def phase(self) -> str: ...
    @property
    def cancelled(self) -> bool: ...
    def cancel(self) -> None: ...

_RGB = tuple[int, int, int]

class ClassTable:
    def __init__(self, classes: dict[int, tuple[str, _RGB]]) -> None: ...
    @staticmethod
    def asprs() -> ClassTable: ...
    @staticmethod
    def sum() -> ClassTable: ...
    @staticmethod
    def named(name: str) -> ClassTable: ...
    @staticmethod
    def from_json(path: str) -> ClassTable: ...
    @staticmethod
    def load(name_or_path: str) -> ClassTable: ...
    @staticmethod
    def standard_tables() -> list[tuple[str, str, str]]: ...
    def lookup(self, id: int) -> tuple[str, _RGB]: ...
    def items(self) -> list[tuple[int, str, _RGB]]: ...

def simplify(vertices: _Float, faces: _Int, points: _Float, labels: _Int, instances: _Int | None,
             locked: npt.NDArray[np.uint8] | None, params: Params, progress: Progress) -> dict[str, Any]: ...
def label_faces(vertices: _Float, faces: _Int, points: _Float, labels: _Int, occupancy: _Occupancy,
                min_occupancy: float, unknown: int) -> _Int: ...
def evaluate(original_vertices: _Float, original_faces: _Int, points: _Float, labels: _Int,
             result_vertices: _Float, result_faces: _Int, result_face_labels: _Int, samples: int, seed: int,
             unknown: int, on_surface: float) -> dict[str, Any]: ...
def read_mesh(path: str, classes: ClassTable) -> dict[str, Any]: ...
def check_overlap(vertices: _Float, faces: _Int, points: _Float) -> None: ...
def read_points(path: str, label_property: str, instance_property: str, class_map: str) -> dict[str, Any]: ...
def label_property_names() -> list[str]: ...
def instance_property_names() -> list[str]: ...
def write_mesh(path: str, vertices: _Float, faces: _Int, face_labels: _Int | None, face_instances: _Int | None,
               face_label_share: npt.NDArray[np.float32] | None, face_point_counts: _Int | None,
               classes: ClassTable, double_precision: bool) -> None: ...
def write_points(path: str, points: _Float, labels: _Int, instances: _Int | None) -> None: ...
def mesh_from_points(points: _Float, labels: _Int, cell: float, max_edge_cells: float,
                     excluded_labels: Sequence[int]) -> dict[str, Any]: ...
def sample_faces(vertices: _Float, faces: _Int, face_labels: _Int, face_instances: _Int | None, density: float,
                 seed: int) -> dict[str, Any]: ...
def weld_by_id(vertices: _Float, faces: _Int, ids: npt.NDArray[np.int64], order: str) -> dict[str, Any]: ...
def write_gltf(path: str, vertices: _Float, faces: _Int, face_labels: _Int | None, face_instances: _Int | None,
               face_label_share: npt.NDArray[np.float32] | None, face_point_counts: _Int | None,
               classes: ClassTable, origin: Sequence[float] | None, crs: str,
               to_ecef: Callable[[float, float, float], tuple[float, float, float]] | None) -> None: ...
def tileset_path(glb_path: str) -> str: ...
def write_tileset(path: str, tiles: list[tuple[str, Sequence[float], Sequence[float], Sequence[float]]],
                  to_ecef: Callable[[float, float, float], tuple[float, float, float]]) -> None: ...
def feature_table(labels: _Int, instances: _Int, classes: ClassTable) -> tuple[str, str, list[bytes]]: ...
def confidence_metadata() -> tuple[str, str, str]: ...
