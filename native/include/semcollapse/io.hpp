// File formats: PLY meshes and point clouds, LAS point clouds.
#pragma once

#include <string>
#include <vector>

#include "classes.hpp"
#include "mesh.hpp"
#include "progress.hpp"

namespace semcollapse {

struct PointReadOptions {
  std::string label_property;     ///< empty: auto-detect a common name
  std::string instance_property;  ///< empty: auto-detect, none when nothing matches
};

/// The point properties read as labels (and as instances) when none is named, by priority,
/// matched case-insensitively: the one list the readers, the Python package and the add-on use.
const std::vector<std::string>& label_property_names();
const std::vector<std::string>& instance_property_names();

/// Triangle mesh from PLY (ascii, binary little/big endian; float or double
/// coordinates; polygons fan-triangulated). Face properties `label` and
/// `instance`, when present, are read into face_labels / face_instances.
Mesh read_mesh(const std::string& path);

/// Labeled point cloud from PLY (vertex element) or LAS 1.0-1.4 (by content, not
/// extension). LAZ is rejected with a message naming the Python reader (semcollapse.read_points).
PointCloud read_points(const std::string& path, const PointReadOptions& options = {});

/// read_mesh and read_points on a file's whole content `bytes` (`path` names it in
/// messages), for callers that hold the bytes already, such as the fuzz targets.
Mesh read_mesh_bytes(const std::string& path, const std::string& bytes);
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
