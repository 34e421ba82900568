#include "point_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry.hpp"

namespace semcollapse {

StarState StarCosts::evaluate(const Vec3& v, const std::vector<NewFace>& faces, const StarPoints& points,
                              const LabelRule& rule) {
  StarState state;
  state.sq_distance = assign_points(v, faces, points.positions);
  state.mislabeled = label_faces(v, faces, points.values, rule);
  fill_empty_faces(v, faces);
  state.contour = contour(v, faces);
  return state;
}

void StarCosts::bound_faces(const Vec3& v, const std::vector<NewFace>& faces) {
  const std::size_t m = faces.size();
  planes_.assign(kBoundRows * m, 0.0f);  // a degenerate face keeps zeros: no bound, always measured
  lower_.resize(m);
  reach_ = 0;
  for (std::size_t f = 0; f < m; ++f) {
    const Vec3 b = faces[f].b - v, c = faces[f].c - v;  // relative to v, as the points will be
    reach_ = std::max({reach_, b.norm(), c.norm()});
    const Vec3 normal = b.cross(c);
    const double length = normal.norm();
    if (!(length > 0) || !std::isfinite(length)) continue;
    const Vec3 n = normal / length;
    // Outward in-plane normals of the sides v->b, b->c, c->v; the side b->c measured from b.
    const Vec3 sides[3] = {b.cross(n) / b.norm(), (c - b).cross(n) / (c - b).norm(), (-c).cross(n) / c.norm()};
    for (int k = 0; k < 3; ++k) {
      planes_[k * m + f] = static_cast<float>(n[k]);
      for (int s = 0; s < 3; ++s) planes_[(3 + 3 * s + k) * m + f] = static_cast<float>(sides[s][k]);
    }
    planes_[12 * m + f] = static_cast<float>(sides[1].dot(b));
  }
}

void StarCosts::lower_bounds(const Vec3& pv) {
  // Rows of planes_, one entry per face so that Eigen runs across the faces in vector
  // registers (single precision: four faces at a time): the normal, the sides v->b, b->c,
  // c->v, the offset of b->c.
  const Eigen::Index m = static_cast<Eigen::Index>(lower_.size());
  const float x = static_cast<float>(pv.x()), y = static_cast<float>(pv.y()), z = static_cast<float>(pv.z());
  const auto row = [&](int k) { return Eigen::Map<const Eigen::ArrayXf>(planes_.data() + k * m, m); };
  const auto dot = [&](int k) { return row(k) * x + row(k + 1) * y + row(k + 2) * z; };
  const auto out = dot(3).max(dot(6) - row(12)).max(dot(9)).max(0.0f);
  Eigen::Map<Eigen::ArrayXf>(lower_.data(), m) = dot(0).square() + out.square();
}

double StarCosts::assign_points(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<Vec3>& points) {
  const std::size_t n = points.size(), m = faces.size();
  assignment_.resize(n);
  sq_.resize(n);
  bound_faces(v, faces);
  // Single precision holds the bounds' squares only this far.
  const double boundable = 1e18;
  double sum = 0, nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[i];
    const Vec3 pv = p - v;
    nearest = std::min(nearest, pv.squaredNorm());
    // A lower bound of each face's squared distance: the height over its plane and, in
    // the plane, the distance outside its farthest side. Exact where p projects inside.
    const double extent = reach_ + pv.cwiseAbs().sum();  // >= |pv| + reach
    if (extent < boundable)
      lower_bounds(pv);
    else
      std::fill(lower_.begin(), lower_.end(), 0.0f);
    const std::size_t first = std::min_element(lower_.begin(), lower_.end()) - lower_.begin();
    // The face of the least bound is measured first; a face whose bound exceeds the best
    // distance so far by more than the bound's rounding cannot be nearer, and any face as
    // near is measured: the result is the nearest face, ties to the smallest index,
    // whatever the order of the tries. In single precision the bound's height and side
    // distances are off by s < 1e-6 extent and its sum of squares by a factor 1 + 3e-7;
    // as (a + s)^2 <= 1.01 a^2 + 101 s^2, the bound exceeds 1.02 best + 102 s^2 only when
    // the exact one exceeds best. No square root per point.
    const double rounding = 1e-6 * extent, beyond = 102 * rounding * rounding;
    double best = point_triangle_sq_distance(p, v, faces[first].b, faces[first].c);
    std::size_t best_face = first;
    for (std::size_t f = 0; f < m; ++f) {
      if (f == first || lower_[f] > 1.02 * best + beyond) continue;
      const double d = point_triangle_sq_distance(p, v, faces[f].b, faces[f].c);
      if (d < best || (d == best && f < best_face)) best = d, best_face = f;
    }
    assignment_[i] = static_cast<int>(best_face);
    sq_[i] = best;
    sum += best;
  }
  nearest_point_sq_ = nearest;
  return sum;
}

int StarCosts::label_faces(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& values,
                           const LabelRule& rule) {
  // The labels grouped by face (a counting sort) so that each face reads its own slice.
  const std::size_t n = values.size();
  offsets_.assign(faces.size() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++offsets_[assignment_[i] + 1];
  for (std::size_t f = 0; f < faces.size(); ++f) offsets_[f + 1] += offsets_[f];
  scratch_labels_.resize(n);
  cursor_.assign(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) scratch_labels_[cursor_[assignment_[i]]++] = values[i];
  face_labels_.assign(faces.size(), kNoLabel);
  int mislabeled = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int* face_labels = scratch_labels_.data() + offsets_[f];
    const std::size_t count = offsets_[f + 1] - offsets_[f];
    face_labels_[f] = rule.label(face_labels, count, v, faces[f].b, faces[f].c);
    mislabeled += LabelRule::mislabeled(face_labels, count, face_labels_[f]);
  }
  return mislabeled;
}

double StarCosts::contour(const Vec3& v, const std::vector<NewFace>& faces) const {
  // Link edges against the outside faces, spokes between new faces.
  auto differ = [](int a, int b) { return a != kNoLabel && b != kNoLabel && a != b; };
  double length = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const NewFace& face = faces[f];
    if (differ(face_labels_[f], face.outside_label)) length += (face.c - face.b).norm();
    // Spoke (v, c) of face f is spoke (v, b) of the face that follows it.
    for (std::size_t g = 0; g < faces.size(); ++g)
      if (g != f && faces[g].b_id == face.c_id && differ(face_labels_[f], face_labels_[g]))
        length += (face.c - v).norm();
  }
  return length;
}

void StarCosts::fill_empty_faces(const Vec3& v, const std::vector<NewFace>& faces) {
  // A new face's neighbours: the outside face across its link edge, the new faces across its spokes.
  fill_.run(face_labels_, [&](int f, LengthVote& vote) {
    const NewFace& face = faces[f];
    vote.add(face.outside_label, (face.c - face.b).norm());
    for (std::size_t g = 0; g < faces.size(); ++g) {
      if (static_cast<int>(g) == f) continue;
      if (faces[g].c_id == face.b_id) vote.add(face_labels_[g], (face.b - v).norm());
      if (faces[g].b_id == face.c_id) vote.add(face_labels_[g], (face.c - v).norm());
    }
  });
}

}  // namespace semcollapse
