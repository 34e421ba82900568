// File formats: PLY meshes and point clouds, LAS point clouds.
#pragma once

#include <string>

#include "classes.hpp"
#include "mesh.hpp"

namespace semcollapse {

struct PointReadOptions {
  std::string label_property;     ///< empty: auto-detect a common name
  std::string instance_property;  ///< empty: auto-detect, none when nothing matches
};

/// Triangle mesh from PLY (ascii, binary little/big endian; float or double
/// coordinates; polygons fan-triangulated). Face properties `label` and
/// `instance`, when present, are read into face_labels / face_instances.
Mesh read_mesh(const std::string& path);

/// Labeled point cloud from PLY (vertex element) or LAS 1.2-1.4 (by content, not
/// extension). LAZ is rejected with a message to decompress it first.
PointCloud read_points(const std::string& path, const PointReadOptions& options = {});

/// Writes a binary little-endian PLY (ascii when `binary` is false): vertices in
/// the mesh's precision, faces with `int label` (-1 when the mesh has no labels),
/// `int instance` when present, and `uchar red, green, blue` from `classes`.
/// The file appears complete or not at all (written to a temporary, then renamed).
void write_mesh(const std::string& path, const Mesh& mesh, const ClassTable& classes, bool binary = true);

/// Writes the cloud as a vertex-only PLY (binary little-endian, or ascii):
/// `double x, y, z`, `int label`, and `int instance` when present. Atomic like write_mesh.
void write_points(const std::string& path, const PointCloud& cloud, bool binary = true);

}  // namespace semcollapse
