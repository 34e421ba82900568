"""glTF export hook: File > Export > glTF keeps each face's class and instance, with default settings.

Blender's glTF exporter (glTF-Blender-IO) calls the hooks of the class that an enabled add-on
exposes as ``glTF2ExportUserExtension``. For every mesh with the face attribute
``semantic_label`` (and ``instance_id``), the hook

- un-indexes the exporter's triangle primitives, so each face has its own three vertices, and
  adds the EXT_mesh_features attribute ``_FEATURE_ID_0``: the face's row in
- an EXT_structural_metadata property table (class code, class name, instance id) built by
  the semcollapse library itself, so Blender's files and the library's hold the same table;
- when the mesh also has the face attributes ``label_share`` and ``point_count`` (a result's
  confidence), adds them per corner as the float attributes ``_LABEL_SHARE`` (-1, the noData, for
  a face without points: point count 0) and ``_POINT_COUNT``, the property attribute of the class
  ``face_confidence``, both as the library describes them (``sc._gltf.confidence_metadata``);
- moves the scene to a local origin (the root nodes' whole-unit centre) and records where that
  origin truly is (adding the scene's ``semcollapse_offset``, set by the add-on's importers) and
  the scene's ``semcollapse_crs`` custom property, when set, in the scene's extras.

Materials stay the exporter's: the add-on gives each class one material. The exporter builds one
primitive per used material slot in slot order, each holding that slot's loop triangles in
order; the hook relies on that and checks it against the positions: a mesh that does not match
(an exporter that groups differently) is exported without semantics and a warning is printed.
"""

import bpy
import numpy as np

from . import scene_io
from .class_tables import class_table
from .native import sc

ARRAY_BUFFER = 34962
FLOAT = 5126
_NUMPY = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
METADATA = "EXT_structural_metadata"
FEATURES = "EXT_mesh_features"


def _warn(message):
    print(f"semcollapse glTF export: {message}")


def _values(accessor):
    """An accessor's elements as an (count, width) numpy array (the exporter's accessors are tightly packed)."""
    dtype = _NUMPY[int(accessor.component_type)]
    width = _WIDTH[str(getattr(accessor.type, "value", accessor.type))]
    return np.frombuffer(accessor.buffer_view.data, dtype, accessor.count * width).reshape(accessor.count, width)


def _class_table():
    """The add-on's class table (the panel's choice), for the class names."""
    try:
        return class_table(bpy.context.scene.semcollapse)
    except (ValueError, OSError) as error:  # a broken class file: names are generated, the export goes on
        _warn(f"class table: {error}; class names are generated")
        return sc.ClassTable.generic()


class glTF2ExportUserExtension:
    def __init__(self):
        # The exporter's own types, imported when the exporter runs (their module names are stable
        # from Blender 3.4 to 5.x).
        from io_scene_gltf2.io.com import gltf2_io
        from io_scene_gltf2.io.com.gltf2_io_extensions import ChildOfRootExtension, Extension

        self.Accessor = gltf2_io.Accessor
        self.Extension = Extension
        self.ChildOfRootExtension = ChildOfRootExtension
        self.schema = None
        self.confidence = None  # the confidence's class id, definition and property attribute, once a mesh has it

    # -- meshes

    def gather_mesh_hook(self, gltf2_mesh, blender_mesh, blender_object, *args):
        # Arguments differ between exporter versions; the materials per slot and the settings come last.
        materials, export_settings = args[-2], args[-1]
        attribute = blender_mesh.attributes.get(scene_io.LABEL_ATTRIBUTE)
        if attribute is None or attribute.domain != 'FACE':
            return
        triangles, polygons = scene_io.triangles(blender_mesh)
        primitives = [p for p in gltf2_mesh.primitives if p.mode in (None, 4)]  # not loose edges or points
        groups = self._triangles_of(primitives, blender_mesh, triangles, len(materials), export_settings)
        if groups is None:
            return
        labels = scene_io.int_values(blender_mesh, scene_io.LABEL_ATTRIBUTE)[polygons]
        instances = (scene_io.int_values(blender_mesh, scene_io.INSTANCE_ATTRIBUTE)[polygons]
                     if scene_io.INSTANCE_ATTRIBUTE in blender_mesh.attributes else np.full_like(labels, -1))
        features, ids = np.unique(np.column_stack([labels, instances]), axis=0, return_inverse=True)
        ids = ids.reshape(-1)
        confidence = self._confidence(blender_mesh, polygons)
        if confidence and self.confidence is None:
            self.confidence = sc._gltf.confidence_metadata()

        binary = type(primitives[0].attributes["POSITION"].buffer_view)  # the exporter's BinaryData
        self.schema, table, columns = sc._gltf.feature_table(features[:, 0], features[:, 1], _class_table())
        for prop in table["properties"].values():  # bufferView k is columns[k]: here its BinaryData
            for key in ("values", "stringOffsets"):
                if key in prop:
                    prop[key] = binary(columns[prop[key]])
        property_table = self.ChildOfRootExtension(name=METADATA, path=["propertyTables"], extension=table,
                                                   required=False)
        for primitive, group in zip(primitives, groups):
            self._unshare(primitive)
            face_ids = ids[group]
            primitive.attributes["_FEATURE_ID_0"] = self._accessor(np.repeat(face_ids, 3).astype(np.float32), binary)
            primitive.extensions = primitive.extensions or {}
            primitive.extensions[FEATURES] = self.Extension(FEATURES, {"featureIds": [{
                "featureCount": int(len(np.unique(face_ids))), "attribute": 0, "propertyTable": property_table}]},
                required=False)
            for name, values in confidence.items():
                semantic = self.confidence[2]["properties"][name]["attribute"]  # the property's vertex attribute
                primitive.attributes[semantic] = self._accessor(np.repeat(values[group], 3), binary)
            if confidence:
                primitive.extensions[METADATA] = self.Extension(METADATA, {"propertyAttributes": [0]}, required=False)

    @staticmethod
    def _confidence(blender_mesh, polygons):
        """Each loop triangle's label share (-1 without points) and point count, as float32, by their
        face attribute's name (that of the property too); empty when the mesh lacks either."""
        names = (scene_io.SHARE_ATTRIBUTE, scene_io.POINT_COUNT_ATTRIBUTE)
        if not all(n in blender_mesh.attributes and blender_mesh.attributes[n].domain == 'FACE' for n in names):
            return {}
        counts = scene_io.int_values(blender_mesh, scene_io.POINT_COUNT_ATTRIBUTE)[polygons]
        if counts.min(initial=0) < 0 or counts.max(initial=0) > 1 << 24:  # float counts are exact up to 2^24
            _warn(f"mesh '{blender_mesh.name}': a point count is outside 0 .. 2^24; exported without confidence")
            return {}
        shares = scene_io.float_values(blender_mesh, scene_io.SHARE_ATTRIBUTE)[polygons]
        return {scene_io.SHARE_ATTRIBUTE: np.where(counts == 0, np.float32(-1), shares).astype(np.float32),
                scene_io.POINT_COUNT_ATTRIBUTE: counts.astype(np.float32)}

    def _triangles_of(self, primitives, blender_mesh, triangles, slot_count, export_settings):
        """For each triangle primitive, the indices of its loop triangles (those of one material slot, in
        slot order); None, with a warning, when the exporter's primitives are not these."""
        slots = np.empty(len(blender_mesh.loop_triangles), np.int32)
        blender_mesh.loop_triangles.foreach_get("material_index", slots)
        slots = np.minimum(slots, max(slot_count, 1) - 1)  # Blender draws an index past the last slot with it
        groups = [np.flatnonzero(slots == slot) for slot in np.unique(slots)]
        co = np.empty(len(blender_mesh.vertices) * 3, np.float32)
        blender_mesh.vertices.foreach_get("co", co)
        co = co.reshape(-1, 3)
        if export_settings.get("gltf_yup", True):
            co = np.column_stack([co[:, 0], co[:, 2], -co[:, 1]])
        if len(primitives) != len(groups) or not all(
                self._matches(p, co[triangles[g]]) for p, g in zip(primitives, groups)):
            _warn(f"mesh '{blender_mesh.name}': the exporter's primitives are not its material slots' triangles; "
                  "exported without semantics")
            return None
        return groups

    @staticmethod
    def _matches(primitive, expected):
        if primitive.indices is None or any(a.sparse for a in primitive.attributes.values()):
            return False
        corners = _values(primitive.indices).reshape(-1)
        positions = _values(primitive.attributes["POSITION"])
        if len(corners) != 3 * len(expected):
            return False
        scale = max(1.0, float(np.abs(expected).max())) if len(expected) else 1.0
        return bool(np.abs(positions[corners].reshape(-1, 3, 3) - expected).max() <= 1e-6 * scale)

    def _unshare(self, primitive):
        """Every attribute (and morph target) per corner instead of per shared vertex."""
        corners = _values(primitive.indices).reshape(-1)
        primitive.attributes = {name: self._reindexed(a, corners) for name, a in primitive.attributes.items()}
        if primitive.targets:
            primitive.targets = [{name: self._reindexed(a, corners) for name, a in target.items()}
                                 for target in primitive.targets]
        primitive.indices = None

    def _reindexed(self, accessor, corners):
        values = np.ascontiguousarray(_values(accessor)[corners])
        binary = type(accessor.buffer_view)
        bounds = accessor.min is not None
        return self.Accessor(
            buffer_view=binary(values.tobytes(), ARRAY_BUFFER), byte_offset=None,
            component_type=accessor.component_type, count=len(values), extensions=accessor.extensions,
            extras=accessor.extras, max=values.max(axis=0).tolist() if bounds else None,
            min=values.min(axis=0).tolist() if bounds else None, name=accessor.name,
            normalized=accessor.normalized, sparse=None, type=accessor.type)

    def _accessor(self, values, binary):
        return self.Accessor(buffer_view=binary(values.tobytes(), ARRAY_BUFFER), byte_offset=None,
                             component_type=FLOAT, count=len(values), extensions=None, extras=None, max=None,
                             min=None, name=None, normalized=None, sparse=None, type="SCALAR")

    # -- the scene and the root extension

    def gather_gltf_hook(self, active_scene_idx, scenes, animations, export_settings):
        """Root nodes moved by their whole-unit centre, so that vertices stay near the origin."""
        scene = bpy.context.scene
        roots = [node for s in scenes for node in s.nodes if node.translation]
        shift = np.zeros(3)
        if roots:
            t = np.array([node.translation for node in roots], dtype=np.float64)
            shift = np.round((t.min(axis=0) + t.max(axis=0)) / 2)
            for node in roots:
                node.translation = (np.array(node.translation) - shift).tolist()
        if export_settings.get("gltf_yup", True):
            shift = np.array([shift[0], -shift[2], shift[1]])  # glTF y-up to the scene's z-up
        origin = scene_io.offset(scene) + shift
        georeference = {"origin": origin.tolist()}
        if scene.get("semcollapse_crs"):
            georeference["crs"] = str(scene["semcollapse_crs"])
        for s in scenes:
            s.extras = {**(s.extras or {}), "georeference": georeference}

    def gather_gltf_extensions_hook(self, gltf2_plan, export_settings):
        if self.schema is None:
            return
        metadata = gltf2_plan.extensions.setdefault(METADATA, {})  # holding the exporter's property tables
        metadata["schema"] = self.schema
        if self.confidence is not None:  # every primitive with confidence names property attribute 0
            class_id, definition, attribute = self.confidence
            self.schema.setdefault("classes", {})[class_id] = definition
            metadata["propertyAttributes"] = [attribute]
