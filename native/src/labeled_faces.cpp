#include "labeled_faces.hpp"

#include <cmath>

#include "geometry.hpp"

namespace semcollapse {

int majority_label(const int* labels, std::size_t count) {
  int best = kNoLabel;
  std::size_t best_count = 0;
  // Few distinct labels per face: a quadratic count beats any map here.
  for (std::size_t i = 0; i < count; ++i) {
    const int l = labels[i];
    if (best_count > 0 && l == best) continue;
    std::size_t n = 0;
    for (std::size_t j = 0; j < count; ++j) n += labels[j] == l;
    if (n > best_count || (n == best_count && l < best)) best = l, best_count = n;
  }
  return best;
}

int LabelRule::label(const int* labels, std::size_t count, const Vec3& a, const Vec3& b, const Vec3& c,
                     double weight) const {
  const double expected = density_.expected(a, b, c);
  const double represented = static_cast<double>(count) * weight;
  if (count > 0 && represented >= min_occupancy_ * expected) return majority_label(labels, count);
  if (significant_shortfall(static_cast<std::size_t>(std::llround(represented)), expected)) return kUnknown;
  return count > 0 ? majority_label(labels, count) : kNoLabel;
}

bool LabelRule::significant_shortfall(std::size_t count, double expected) const {
  if (!density_.tests_chance()) return expected >= 1;
  // P(X <= count) for X ~ Poisson(expected), its terms in logarithms (a large face
  // expects thousands of points). count < expected here, so the terms grow with i
  // and (count + 1) x the last bounds the sum: most calls stop at that bound.
  const auto log_term = [&](std::size_t i) {
    return -expected + static_cast<double>(i) * std::log(expected) - std::lgamma(static_cast<double>(i) + 1);
  };
  if (std::log(static_cast<double>(count) + 1) + log_term(count) < std::log(kChance)) return true;
  double p = 0;
  for (std::size_t i = 0; i <= count; ++i) p += std::exp(log_term(i));
  return p < kChance;
}

double LabelRule::fill_length(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
                              bool relaxed) const {
  const double length = (p - q).norm();
  if (relaxed || !density_.unseen(a, b, c)) return length;
  return p.z() + q.z() >= 2 * (a.z() + b.z() + c.z()) / 3 ? length : -1;
}

int LabelRule::mislabeled(const int* labels, std::size_t count, int label) {
  int wrong = 0;
  for (std::size_t i = 0; i < count; ++i) wrong += labels[i] != label;
  return wrong;
}

void LengthVote::add(int label, double length) {
  if (label == kNoLabel || label == kUnknown) return;
  for (auto& [l, total] : votes_)
    if (l == label) {
      total += length;
      return;
    }
  votes_.emplace_back(label, length);
}

int LengthVote::winner() const {
  auto best = votes_.begin();
  for (auto it = votes_.begin(); it != votes_.end(); ++it)
    if (it->second > best->second || (it->second == best->second && it->first < best->first)) best = it;
  return best->first;
}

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
  mislabeled_.assign(mesh.n_faces(), 0);
  std::vector<int> labels;
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    corners(f, c);
    labels.clear();
    for (int p : points(f)) {
      sq_distance_[p] = point_triangle_sq_distance(points_[p], c[0], c[1], c[2]);
      labels.push_back(values_[p]);
    }
    set_label(f, rule_.label(labels.data(), labels.size(), c[0], c[1], c[2]));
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

void LabeledFaces::set_label(OpenMesh::FaceHandle f, int label) {
  int wrong = 0;
  for (int p : points(f)) wrong += values_[p] != label;
  label_[f.idx()] = label;
  mislabeled_[f.idx()] = wrong;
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
  for (std::size_t k = 0; k < survivors.size(); ++k) set_label(survivors[k], labels[k]);
}

}  // namespace semcollapse
