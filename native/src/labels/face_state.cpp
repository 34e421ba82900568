#include "labels/face_state.hpp"


#include "mesh/geometry.hpp"

namespace semcollapse {

void LabeledFaces::assign(const std::vector<int>& point_face) {
  for (std::size_t p = 0; p < point_face.size(); ++p)
    points(OpenMesh::FaceHandle(point_face[p])).push_back(static_cast<int>(p));
}

std::vector<int>& LabeledFaces::points(OpenMesh::FaceHandle f) {
  if (static_cast<std::size_t>(f.idx()) >= face_points_.size()) face_points_.resize(f.idx() + 1);
  return face_points_[f.idx()];
}

void LabeledFaces::label_all(const TriMesh& mesh, const Params& params) {
  face_points_.resize(mesh.n_faces());
  const auto corners = [&](OpenMesh::FaceHandle f, Vec3* c) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) c[k++] = to_eigen(mesh.point(v));
  };
  // The rule's density model first: fitted on every live face and its points.
  DensityFit fit;
  Vec3 c[3];
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    corners(f, c);
    fit.add(c[0], c[1], c[2], points(f).size());
  }
  rule_ = LabelRule(fit.model(params.occupancy), params.min_occupancy);
  sq_distance_.assign(points_.size(), 0);
  label_.assign(mesh.n_faces(), kNoLabel);
  std::vector<int> labels;
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    corners(f, c);
    labels.clear();
    for (int p : points(f)) {
      sq_distance_[p] = point_triangle_sq_distance(points_[p], c[0], c[1], c[2]);
      labels.push_back(values_[p]);
    }
    label_[f.idx()] = rule_.label(labels.data(), labels.size(), c[0], c[1], c[2]);
  }
  // Deleted faces stay kNoLabel but never vote: the fill only visits live faces' neighbours.
  EmptyFaceFill fill;
  fill.run(label_, [&](int f, LengthVote& vote, bool relaxed) {
    const OpenMesh::FaceHandle face(f);
    if (mesh.status(face).deleted()) return;
    corners(face, c);
    for (auto he : mesh.fh_range(face)) {
      const OpenMesh::FaceHandle g = mesh.opposite_face_handle(he);
      if (!g.is_valid()) continue;
      const double length = rule_.fill_length(c[0], c[1], c[2], to_eigen(mesh.point(mesh.from_vertex_handle(he))),
                                              to_eigen(mesh.point(mesh.to_vertex_handle(he))), relaxed);
      if (length >= 0) vote.add(label_[g.idx()], length);
    }
  });
}

void LabeledFaces::take_star(const std::vector<OpenMesh::FaceHandle>& faces,
                             const std::vector<OpenMesh::FaceHandle>& survivors, const std::vector<int>& point_ids,
                             const std::vector<int>& assignment, const std::vector<double>& sq,
                             const std::vector<int>& labels) {
  for (OpenMesh::FaceHandle f : faces) points(f).clear();
  for (std::size_t i = 0; i < point_ids.size(); ++i) {
    points(survivors[assignment[i]]).push_back(point_ids[i]);
    sq_distance_[point_ids[i]] = sq[i];
  }
  for (std::size_t k = 0; k < survivors.size(); ++k) label_[survivors[k].idx()] = labels[k];
}

}  // namespace semcollapse
