// The mesh model users exchange: a plain indexed triangle mesh and a labeled
// point cloud, in double precision (the algorithm's half-edge form is internal:
// src/trimesh.hpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace semcollapse {

using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;

/// Indexed triangle mesh with optional per-face semantics.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  std::vector<int> face_labels;     ///< empty, or one per face
  std::vector<int> face_instances;  ///< empty, or one per face
  /// Empty, or one per face: the share of the face's points that carry its label
  /// (0 for an unknown face, NaN for a face without points), a label's confidence.
  std::vector<float> face_label_share;
  std::vector<int> face_point_counts;  ///< empty, or one per face: the points associated with it
  bool double_precision = false;    ///< the source file stored doubles: write doubles back
};

/// Labeled point cloud. `instances` is empty when the source has none.
struct PointCloud {
  std::vector<Vec3> points;
  std::vector<int> labels;
  std::vector<int> instances;
  std::string label_property;     ///< the property the labels were read from
  std::string instance_property;  ///< empty when there are no instances
  /// Points the file flags withheld (LAS, LAZ), left out: the LAS specification's deleted points.
  std::size_t withheld = 0;
  /// Points of noise classes (LAS, LAZ: PointReadOptions::noise_labels) left out: class -> count.
  std::map<int, std::size_t> noise;
};

/// Largest coordinate magnitude accepted. Far below overflow on purpose: squared
/// distances, areas and the placement's normal equations (fourth and fifth powers
/// of lengths) of coordinates up to this stay finite and meaningful.
constexpr double kMaxCoordinate = 1e15;

/// Throws InputError when the mesh is empty, has a coordinate that is NaN,
/// infinite or beyond kMaxCoordinate, or face indices out of range.
void validate(const Mesh& mesh);
/// Throws InputError when the cloud is empty, has a coordinate that is NaN,
/// infinite or beyond kMaxCoordinate, or a label (or instance) array of the wrong length.
void validate(const PointCloud& cloud);

/// Throws InputError when every point carries `unknown_label`: a point of the unknown label is
/// unlabeled (a sample of the surface that votes for no label and is not scored), and a cloud
/// needs labeled ones.
void check_some_labeled(const PointCloud& cloud, int unknown_label);

struct BoundingBox {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  /// The local origin all computation is done around, so that national-grid
  /// coordinates (x ~ 6.5e5, y ~ 6.9e6) keep their precision.
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};
/// Of no point: lo = +inf, hi = -inf.
BoundingBox bounding_box(const std::vector<Vec3>& points);
/// Of the vertices the faces use: a vertex no face refers to plays no part in the mesh.
BoundingBox bounding_box(const Mesh& mesh);
void translate(std::vector<Vec3>& points, const Vec3& offset);

}  // namespace semcollapse
