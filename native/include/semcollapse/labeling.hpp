// Final face labels (paper section 7): majority vote, minimum occupancy,
// neighbour fill for faces too small to hold a point.
#pragma once

#include <vector>

#include "mesh.hpp"

namespace semcollapse {

struct LabelingOptions {
  double min_occupancy = 0.1;  ///< share of the expected point count below which a face is unknown
  int unknown = -1;
};

/// One value per face of `mesh` from the values of the points associated with
/// it (`point_face[i]` is the face of point i, -1 for none).
/// Density = points / mesh area. A face expected to hold fewer than one point
/// takes the value sharing most edge length with it among its labeled
/// neighbours (recursively); otherwise a face with fewer than min_occupancy x
/// expected points is unknown; otherwise the majority (ties: smallest value).
std::vector<int> label_faces(const Mesh& mesh, const std::vector<int>& point_face,
                             const std::vector<int>& point_values, const LabelingOptions& options);

}  // namespace semcollapse
