// Semantic glTF: a binary glTF (.glb) whose faces carry their class and instance the
// standard way (EXT_mesh_features + EXT_structural_metadata), and a 3D Tiles 1.1
// tileset that places it on the globe.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "classes.hpp"
#include "mesh.hpp"

namespace semcollapse {

/// One feature of the property table: a class and an instance (-1: none).
struct Feature {
  int label;
  int instance;
  bool operator<(const Feature& other) const {
    return label != other.label ? label < other.label : instance < other.instance;
  }
  bool operator==(const Feature& other) const { return label == other.label && instance == other.instance; }
};

/// The EXT_structural_metadata content for a list of features: the schema and one
/// property table as JSON text, and the table's columns as little-endian bytes, each
/// to be stored in a buffer view of its own. Row i describes features[i].
struct FeatureTable {
  std::string schema_json;          ///< the root extension's "schema"
  std::string property_table_json;  ///< a "propertyTables" entry; column k is bufferView first_view + k
  /// class_code (int32), class_name (UTF-8), class_name's string offsets (uint32), instance (int32)
  std::array<std::string, 4> columns;
};
FeatureTable feature_table(const std::vector<Feature>& features, const ClassTable& classes, int first_view);

/// The EXT_structural_metadata description of the faces' confidence as write_gltf stores it: the
/// schema class and a "propertyAttributes" entry giving both its properties, label_share (noData -1:
/// a face without points) on the float vertex attribute _LABEL_SHARE and point_count on
/// _POINT_COUNT, each a face's value on its three corners. For writers of their own glTF.
struct ConfidenceMetadata {
  std::string class_id;                 ///< the class's key in the schema's "classes"
  std::string class_json;               ///< its definition
  std::string property_attribute_json;  ///< a "propertyAttributes" entry of that class
};
ConfidenceMetadata confidence_metadata();

struct GltfOptions {
  /// The point of the source coordinates that becomes the glTF origin. Default: the
  /// centre of the faces' bounding box rounded to whole units, so that float32
  /// vertices keep their precision at national-grid coordinates.
  std::optional<Vec3> origin;
  /// The coordinate reference system of the source coordinates ("EPSG:2154"), recorded as given.
  std::string crs;
  /// Source coordinates to Earth-centred, Earth-fixed ones (EPSG:4978). When set,
  /// tileset_path(path) is written too, its root transform from this function.
  std::function<Vec3(const Vec3&)> to_ecef;
};

/// Writes a glb: one primitive and one material (named and coloured after the class)
/// per class present; vertices unshared, three per face, at (x, z, -y) - origin
/// (glTF is y-up); the attribute _FEATURE_ID_0 gives each face's row in the property
/// table (class code, class name, instance). A mesh's face_label_share and face_point_counts,
/// when present, become EXT_structural_metadata property attributes (class face_confidence) on
/// the float attributes _LABEL_SHARE (-1, its noData, for NaN) and _POINT_COUNT, per corner;
/// a point count beyond 2^24 (not exact as a float) is refused. The scene's extras hold
/// {"georeference": {"origin": [x, y, z], "crs": ...}}. Like write_mesh, the files
/// appear complete or not at all.
void write_gltf(const std::string& path, const Mesh& mesh, const ClassTable& classes,
                const GltfOptions& options = {});

/// "<dir>/<stem>.tileset.json" for "<dir>/<stem>.glb".
std::string tileset_path(const std::string& glb_path);

/// A glb of a tileset: its path relative to the tileset, its glTF origin (source coordinates)
/// and its vertices' box around that origin (x east, y north, z up).
struct TileContent {
  std::string file;
  Vec3 origin;
  BoundingBox local_box;
};

/// Writes a 3D Tiles 1.1 tileset of the contents (tiles of one city, say): the root placed
/// on the globe at the first content's origin (ecef_transform), each content a tile of its
/// own, moved from there by the difference of the origins. One content is the root itself.
void write_tileset(const std::string& path, const std::vector<TileContent>& contents,
                   const std::function<Vec3(const Vec3&)>& to_ecef);

/// The 3D Tiles root transform (column-major 4x4) taking local coordinates around
/// `origin` (x east, y north, z up, in the source CRS's units) to ECEF: the
/// derivative of to_ecef at the origin, so exact there and off by about
/// d^2 / (2 * Earth radius) at a distance d (5 mm at 250 m) from the Earth's curvature.
std::array<double, 16> ecef_transform(const Vec3& origin, const std::function<Vec3(const Vec3&)>& to_ecef);

}  // namespace semcollapse
