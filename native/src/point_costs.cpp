#include "point_costs.hpp"

#include <algorithm>
#include <limits>

#include "geometry.hpp"

namespace semcollapse {

StarState StarCosts::evaluate(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& point_ids,
                              const std::vector<Vec3>& points, const std::vector<int>& labels,
                              const LabelRule& rule) {
  StarState state;
  state.sq_distance = assign_points(v, faces, point_ids, points);
  state.mislabeled = label_faces(v, faces, point_ids, labels, rule);
  fill_empty_faces(v, faces);
  state.contour = contour(v, faces);
  return state;
}

double StarCosts::assign_points(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& point_ids,
                                const std::vector<Vec3>& points) {
  const std::size_t n = point_ids.size();
  assignment_.resize(n);
  sq_.resize(n);
  // Bounding spheres of the faces skip most exact point-triangle distances.
  bounds_.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Vec3 centre = (v + faces[f].b + faces[f].c) / 3;
    const double r2 = std::max({(v - centre).squaredNorm(), (faces[f].b - centre).squaredNorm(),
                                (faces[f].c - centre).squaredNorm()});
    bounds_[f] = {centre, std::sqrt(r2)};
  }
  gaps_.resize(faces.size());
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[point_ids[i]];
    std::size_t first = 0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      gaps_[f] = (p - bounds_[f].centre).norm() - bounds_[f].radius;  // distance lower bound (if > 0)
      if (gaps_[f] < gaps_[first]) first = f;
    }
    double best = point_triangle_sq_distance(p, v, faces[first].b, faces[first].c);
    std::size_t best_face = first;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (f == first || (gaps_[f] > 0 && gaps_[f] * gaps_[f] >= best)) continue;
      const double d = point_triangle_sq_distance(p, v, faces[f].b, faces[f].c);
      if (d < best || (d == best && f < best_face)) best = d, best_face = f;
    }
    assignment_[i] = static_cast<int>(best_face);
    sq_[i] = best;
    sum += best;
  }
  return sum;
}

int StarCosts::label_faces(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& point_ids,
                           const std::vector<int>& labels, const LabelRule& rule) {
  // The labels grouped by face (a counting sort) so that each face reads its own slice.
  const std::size_t n = point_ids.size();
  offsets_.assign(faces.size() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++offsets_[assignment_[i] + 1];
  for (std::size_t f = 0; f < faces.size(); ++f) offsets_[f + 1] += offsets_[f];
  scratch_labels_.resize(n);
  cursor_.assign(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) scratch_labels_[cursor_[assignment_[i]]++] = labels[point_ids[i]];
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
