// Each face's semantic state while the mesh is edited: its points, its label by the
// rule (labels/rule.hpp), each point's squared distance to its face.
#pragma once

#include <utility>
#include <vector>

#include "labels/rule.hpp"
#include "semcollapse/params.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

/// The points of each face of a TriMesh, with each face's label and each point's squared distance to its face. Indexed by face and
/// point id; grows as division adds faces.
class LabeledFaces {
 public:
  /// `values`: what mesh boundaries follow (labels, instances or both), one per point.
  LabeledFaces(const std::vector<Vec3>& points, const std::vector<int>& values) : points_(points), values_(values) {}

  const std::vector<Vec3>& cloud() const { return points_; }
  const std::vector<int>& values() const { return values_; }
  bool empty() const { return points_.empty(); }

  /// Each point's nearest point on the input surface, one per point, or none.
  /// When set, C_g measures these feet instead of the points (Params::surface_distances):
  /// the points keep their own positions for their faces and labels.
  void set_feet(std::vector<Vec3> feet) { feet_ = std::move(feet); }
  const std::vector<Vec3>& feet() const { return feet_; }
  bool measures_feet() const { return !feet_.empty(); }

  /// Lists point i in face point_face[i].
  void assign(const std::vector<int>& point_face);
  std::vector<int>& points(OpenMesh::FaceHandle f);
  const std::vector<int>& points(OpenMesh::FaceHandle f) const {  // inline: every star reads it per face
    return static_cast<std::size_t>(f.idx()) < face_points_.size() ? face_points_[f.idx()] : no_points_;
  }

  /// Fits the rule's density model (params.occupancy) on the live faces of `mesh`
  /// and their points, labels every live face by the rule (params.min_occupancy)
  /// and fills the empty ones; computes every point's distance.
  void label_all(const TriMesh& mesh, const Params& params);
  const LabelRule& rule() const { return rule_; }
  int label(OpenMesh::FaceHandle f) const { return label_[f.idx()]; }
  double sq_distance(int point) const { return sq_distance_[point]; }

  /// After a collapse of the star `faces`: point_ids[i] goes to survivors[assignment[i]]
  /// at squared distance sq[i]; survivor k takes labels[k].
  void take_star(const std::vector<OpenMesh::FaceHandle>& faces, const std::vector<OpenMesh::FaceHandle>& survivors,
                 const std::vector<int>& point_ids, const std::vector<int>& assignment, const std::vector<double>& sq,
                 const std::vector<int>& labels);

 private:
  const std::vector<Vec3>& points_;
  const std::vector<int>& values_;
  std::vector<Vec3> feet_;
  std::vector<std::vector<int>> face_points_;
  std::vector<int> no_points_;  ///< of a face past face_points_
  std::vector<int> label_;
  std::vector<double> sq_distance_;
  LabelRule rule_;
};

}  // namespace semcollapse
