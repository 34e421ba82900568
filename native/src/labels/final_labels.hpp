// Final face labels (paper section 7): majority vote, minimum occupancy,
// neighbour fill for faces too small to hold a point.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/pipeline.hpp"

namespace semcollapse {

/// One value per face of `mesh` from the values of the points associated with
/// it (`point_face[i]` is the face of point i, -1 for none), by LabelRule: the
/// density model (density.hpp) is fitted on `mesh` and the associated points; a
/// face with at least one point and at least min_occupancy x its expected points
/// takes the majority of its points (ties: smallest value). A face short of that
/// is unknown where the shortfall means something (LabelRule::label); else it
/// keeps its points' majority or, with no point, takes the value sharing most
/// edge length with it among its valued neighbours (ties: smallest), filled in
/// rounds through chains of such faces; none: unknown. With options.unlabeled_points, a point
/// of value options.unknown counts in its face's occupancy but votes for no value.
std::vector<int> label_faces(const Mesh& mesh, const std::vector<int>& point_face,
                             const std::vector<int>& point_values, const LabelingOptions& options);

/// How well each face's points support its value: of face f, count[f] points are
/// associated with it and share[f] of them carry face_values[f] (0 for a face whose
/// value no point has, such as unknown; NaN for a face without points).
struct FaceConfidence {
  std::vector<float> share;
  std::vector<int> count;
};
FaceConfidence face_confidence(const std::vector<int>& face_values, const std::vector<int>& point_face,
                         const std::vector<int>& point_values);

}  // namespace semcollapse
