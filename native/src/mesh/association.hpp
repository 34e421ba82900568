// Exact nearest-face association of points to a triangle mesh.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// Bounding-volume hierarchy over triangles answering exact closest-triangle
/// queries (true point-to-triangle distance). Degenerate triangles are allowed.
/// Throws InputError for a face index out of range.
class TriangleIndex {
 public:
  TriangleIndex(const std::vector<Vec3>& vertices, const std::vector<Face>& faces);
  struct Hit {
    int face = -1;  ///< -1 (and an infinite distance) only when the index holds no triangle
    double sq_distance = 0;
    Vec3 closest = Vec3::Zero();
  };
  /// The closest face; among equally close faces the smallest index.
  Hit nearest(const Vec3& p) const;

 private:
  // Stored depth first: an inner node's first child follows it, `second` is the
  // index of the other; a leaf (second < 0) holds stored triangles [begin, end).
  struct Node {
    Vec3 lo, hi;  // bounding box
    int begin, end, second;
  };
  std::vector<Node> nodes_;
  std::vector<Vec3> a_, b_, c_;  // triangle corners in node order
  std::vector<int> face_of_;     // original face index of each stored triangle
};

/// Nearest face of every point, on `threads` workers (0: every core); with
/// `closest`, also each point's nearest point on the mesh (its foot).
std::vector<int> associate(const TriangleIndex& index, const std::vector<Vec3>& points, int threads = 0,
                           std::vector<Vec3>* closest = nullptr);

}  // namespace semcollapse
