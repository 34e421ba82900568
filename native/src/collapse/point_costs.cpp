#include "collapse/point_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/geometry.hpp"

namespace semcollapse {

StarState StarCosts::evaluate(const Vec3& v, const std::vector<NewFace>& faces, const StarPoints& points,
                              const LabelRule& rule) {
  StarState state;
  state.sq_distance = points.weight * assign_points(v, faces, points.positions);
  state.mislabeled = points.weight * label_faces(v, faces, points.values, points.weight, rule);
  fill_empty_faces(v, faces, rule);
  state.contour = contour(v, faces);
  return state;
}

namespace {

constexpr std::size_t kLanes = StarCosts::kLanes;
using Lanes = Eigen::Array<float, kLanes, 1>;

/// lower[f] for the faces of `blocks` blocks of planes (StarCosts::planes_), a lower bound
/// of the squared distance from v + pv to face f, and least[b] the least of block b's;
/// returns the face of the least bound, the first of equal ones.
std::size_t lower_bounds(const float* planes, std::size_t blocks, const Vec3& pv, float* lower, float* least) {
  const float x = static_cast<float>(pv.x()), y = static_cast<float>(pv.y()), z = static_cast<float>(pv.z());
  std::size_t least_block = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const float* r = planes + b * StarCosts::kBoundRows * kLanes;
    const auto row = [r](int k) { return Eigen::Map<const Lanes>(r + k * kLanes); };
    const auto dot = [&](int k) { return Lanes(row(k) * x + row(k + 1) * y + row(k + 2) * z); };
    const Lanes out = dot(3).max(dot(6) - row(12)).max(dot(9)).max(0.0f);
    const Lanes bound = dot(0).square() + out.square();
    Eigen::Map<Lanes>(lower + b * kLanes) = bound;
    least[b] = bound.minCoeff();
    if (least[b] < least[least_block]) least_block = b;
  }
  std::size_t f = least_block * kLanes;
  while (lower[f] != least[least_block]) ++f;
  return f;
}

}  // namespace

void StarCosts::bound_faces(const Vec3& v, const std::vector<NewFace>& faces) {
  const std::size_t m = faces.size();
  blocks_ = (m + kLanes - 1) / kLanes;
  // A degenerate face keeps zeros: no bound, always measured. The padding of the last
  // block is never measured: its offset of b->c puts its bound at infinity.
  planes_.assign(blocks_ * kBoundRows * kLanes, 0.0f);
  for (std::size_t f = m; f < blocks_ * kLanes; ++f)
    planes_[(blocks_ - 1) * kBoundRows * kLanes + 12 * kLanes + f % kLanes] = -std::numeric_limits<float>::max();
  lower_.resize(blocks_ * kLanes);
  least_.resize(blocks_);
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
    float* block = planes_.data() + f / kLanes * kBoundRows * kLanes + f % kLanes;
    const auto put = [&](int row, double value) { block[row * kLanes] = static_cast<float>(value); };
    for (int k = 0; k < 3; ++k) {
      put(k, n[k]);
      for (int s = 0; s < 3; ++s) put(3 + 3 * s + k, sides[s][k]);
    }
    put(12, sides[1].dot(b));
  }
}

double StarCosts::assign_points(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<Vec3>& points) {
  const std::size_t n = points.size(), m = faces.size();
  assignment_.resize(n);
  sq_.resize(n);
  bound_faces(v, faces);
  float *lower = lower_.data(), *least = least_.data();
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
    std::size_t first = 0;
    if (extent < boundable) {
      first = lower_bounds(planes_.data(), blocks_, pv, lower, least);
    } else {
      std::fill(lower_.begin(), lower_.end(), 0.0f);
      std::fill(least_.begin(), least_.end(), 0.0f);
    }
    // The face of the least bound is measured first; a face whose bound exceeds the best
    // distance so far by more than the bound's rounding cannot be nearer, and any face as
    // near is measured: the result is the nearest face, ties to the smallest index,
    // whatever the order of the tries. In single precision the bound's height and side
    // distances are off by s < 1e-6 extent and its sum of squares by a factor 1 + 3e-7;
    // as (a + s)^2 <= 1.01 a^2 + 101 s^2, the bound exceeds 1.02 best + 102 s^2 only when
    // the exact one exceeds best. No square root per point.
    const double rounding = 1e-6 * extent, beyond = 102 * rounding * rounding;
    double best = point_triangle_sq_distance(p, v, faces[first].b, faces[first].c);
    double limit = 1.02 * best + beyond;  // the bound beyond which a face cannot be as near
    std::size_t best_face = first;
    for (std::size_t b = 0; b < blocks_; ++b) {
      if (least[b] > limit) continue;  // no face of the block is tried
      for (std::size_t f = b * kLanes; f < std::min(m, (b + 1) * kLanes); ++f) {
        if (f == first || lower[f] > limit) continue;
        const double d = point_triangle_sq_distance(p, v, faces[f].b, faces[f].c);
        if (d < best || (d == best && f < best_face)) best = d, best_face = f, limit = 1.02 * best + beyond;
      }
    }
    assignment_[i] = static_cast<int>(best_face);
    sq_[i] = best;
    sum += best;
  }
  nearest_point_sq_ = nearest;
  return sum;
}

int StarCosts::label_faces(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& values,
                           double weight, const LabelRule& rule) {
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
    face_labels_[f] = rule.label(face_labels, count, v, faces[f].b, faces[f].c, weight);
    mislabeled += LabelRule::mislabeled(face_labels, count, face_labels_[f]);
  }
  return mislabeled;
}

void link_spokes(std::vector<NewFace>& faces) {
  for (NewFace& f : faces) f.before = f.after = -1;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t g = 0; g < faces.size(); ++g)
      if (g != f && faces[g].b_id == faces[f].c_id) {
        faces[f].after = static_cast<int>(g);
        faces[g].before = static_cast<int>(f);
      }
}

double StarCosts::contour(const Vec3& v, const std::vector<NewFace>& faces) const {
  // Link edges against the outside faces, spokes between new faces.
  auto differ = [](int a, int b) { return a != kNoLabel && b != kNoLabel && a != b; };
  double length = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const NewFace& face = faces[f];
    if (differ(face_labels_[f], face.outside_label)) length += (face.c - face.b).norm();
    // Spoke (v, c) of face f is spoke (v, b) of the face that follows it.
    if (face.after >= 0 && differ(face_labels_[f], face_labels_[face.after])) length += (face.c - v).norm();
  }
  return length;
}

void StarCosts::fill_empty_faces(const Vec3& v, const std::vector<NewFace>& faces, const LabelRule& rule) {
  // A new face's neighbours: the outside face across its link edge, the new faces across its spokes.
  fill_.run(face_labels_, [&](int f, LengthVote& vote, bool relaxed) {
    const NewFace& face = faces[f];
    auto add = [&](int label, const Vec3& p, const Vec3& q) {
      const double length = rule.fill_length(v, face.b, face.c, p, q, relaxed);
      if (length >= 0) vote.add(label, length);
    };
    add(face.outside_label, face.b, face.c);
    if (face.before >= 0) add(face_labels_[face.before], v, face.b);
    if (face.after >= 0) add(face_labels_[face.after], v, face.c);
  });
}

}  // namespace semcollapse
