// File formats: meshes from PLY, OBJ, OFF, STL and glTF; PLY, LAS and LAZ point clouds.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "classes.hpp"
#include "mesh.hpp"
#include "progress.hpp"

namespace semcollapse {

struct PointReadOptions {
  std::string label_property;     ///< empty: auto-detect a common name
  std::string instance_property;  ///< empty: auto-detect, none when nothing matches
  ClassMap class_map;             ///< classes merged as the labels are read (parse_class_map)
  /// LAS and LAZ (ASPRS classes): points of these classes are left out, counted in
  /// PointCloud::noise, before the class map applies. Other formats keep every label.
  std::vector<int> noise_labels = ClassTable::asprs().noise_labels();
};

/// The point properties read as labels (and as instances) when none is named, by priority,
/// matched case-insensitively: the one list the readers, the Python package and the add-on use.
const std::vector<std::string>& label_property_names();
const std::vector<std::string>& instance_property_names();

/// How read_mesh gives class names their labels.
struct MeshReadOptions {
  /// The class names of OBJ materials and glTF files are looked up in it (ClassTable::find); a name
  /// it lacks gets a new id (ClassTable::add), reported in MeshReadReport::added_classes.
  ClassTable classes = ClassTable::asprs();
};

/// What read_mesh found besides the mesh.
struct MeshReadReport {
  std::string format;              ///< "PLY", "OBJ", "OFF", "STL" or "glTF"
  std::size_t welded_corners = 0;  ///< STL and glTF: corners merged into an identical earlier position
  /// Classes the options' table lacked, name -> id: names given a new id, and ids a glTF file
  /// named that the table did not have.
  std::map<std::string, int> added_classes;
  ClassTable classes;  ///< the options' table with added_classes: for writing the mesh with its names
};

/// Triangle mesh from a file. The format is told by content where it is certain (PLY's and glb's
/// magic, an OFF header, a binary STL's exact size), else by the extension (.ply, .obj, .off,
/// .stl, .glb, .gltf), else by the look of the content ("solid", JSON, OBJ keywords). Polygons are
/// fan-triangulated; faces are kept as the file has them (duplicates, repeated corners and
/// non-manifold edges too: repair is not reading's business).
/// - PLY: ascii, binary little/big endian; float or double coordinates. Face properties `label`,
///   `instance`, `label_share` and `point_count`, when present, fill the mesh's face arrays.
/// - OBJ (doubles, exact): a face's material (`usemtl`) is its class; instances are the `o`
///   objects, each `o` statement one, numbered 0, 1, ... as they get faces; when no face is in an
///   object, the `g` groups (by name: `g wall` again adds to wall). Faces before the first usemtl
///   (or o / g) have none: label (instance) -1. mtllib files are not read.
/// - OFF (ascii; COFF, NOFF, STOFF headers: what follows a vertex's x y z is ignored): no labels.
/// - STL, ascii and binary: no labels; identical positions welded into one vertex.
/// - glTF 2.0 (.glb, .gltf with embedded or relative buffers): the triangles of every mesh of the
///   scene, node transforms applied in double, y-up turned to z-up (x, -z, y) and moved by the
///   scene's extras.georeference.origin when there is one (write_gltf's), identical positions
///   welded. Classes and instances come from EXT_mesh_features feature ids and their
///   EXT_structural_metadata property table (class_code, class_name, instance as write_gltf
///   writes them, or a common label / instance property), else the class from the material's name.
/// Labels (instances) are left empty when no face has one. InputError, starting with the path,
/// for anything wrong with the file.
Mesh read_mesh(const std::string& path, const MeshReadOptions& options = {}, MeshReadReport* report = nullptr);

/// Labeled point cloud from PLY (vertex element), LAS 1.0-1.4 or LAZ (COPC too; a LAS file whose
/// point format has a compression bit, decompressed by the vendored LASzip), by content, not
/// extension. LAS and LAZ: labels from the classification, no instances; points flagged withheld
/// and points of the noise classes left out. InputError naming the file when that leaves none.
PointCloud read_points(const std::string& path, const PointReadOptions& options = {});

/// read_mesh and read_points on a file's whole content `bytes` (`path` names it in messages and
/// gives the extension), for callers that hold the bytes already, such as the fuzz targets.
Mesh read_mesh_bytes(const std::string& path, const std::string& bytes, const MeshReadOptions& options = {},
                     MeshReadReport* report = nullptr);
PointCloud read_points_bytes(const std::string& path, const std::string& bytes, const PointReadOptions& options = {});

/// Throws InputError when writing `path` would fail for a reason known in advance:
/// its directory is missing or read-only, its name too long, it is a directory,
/// a symbolic link to nothing, or a special file other than a character device
/// or FIFO. Lets a long run fail before it starts rather than after.
void check_output(const std::string& path);

/// Writes a binary little-endian PLY (ascii when `binary` is false): vertices in
/// the mesh's precision, faces with `int label` (-1 when the mesh has no labels),
/// `int instance` when present, and `uchar red, green, blue` from `classes`.
/// A regular file appears complete or not at all (written to a temporary, then
/// renamed over it); a symbolic link is followed, a character device or FIFO
/// written through; see check_output for what is refused. Coordinates that would
/// be stored as NaN or infinity are refused. Throws Cancelled, leaving the
/// previous file as it was, when `progress` is cancelled before the file is in place.
void write_mesh(const std::string& path, const Mesh& mesh, const ClassTable& classes, bool binary = true,
                const Progress* progress = nullptr);

/// Writes the cloud as a vertex-only PLY (binary little-endian, or ascii):
/// `double x, y, z`, `int label`, and `int instance` when present. Written like write_mesh.
void write_points(const std::string& path, const PointCloud& cloud, bool binary = true);

}  // namespace semcollapse
