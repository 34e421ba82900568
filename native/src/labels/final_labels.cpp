#include "labels/final_labels.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Geometry>  // cross(), used by geometry.hpp

#include "mesh/adjacency.hpp"
#include "semcollapse/errors.hpp"
#include "mesh/geometry.hpp"
#include "labels/face_state.hpp"

namespace semcollapse {

std::vector<int> label_faces(const Mesh& mesh, const std::vector<int>& point_face,
                             const std::vector<int>& point_values, const LabelingOptions& options) {
  const int n = static_cast<int>(mesh.faces.size());
  if (point_face.size() != point_values.size())
    throw InputError("label_faces: " + std::to_string(point_face.size()) + " point faces for " +
                     std::to_string(point_values.size()) + " values");

  // Each face's point values as ranks among the distinct values: the rule's
  // markers (kNoLabel, kUnknown) then equal no value, and ties break alike.
  std::vector<int> distinct = point_values;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<std::vector<int>> values(n);
  for (std::size_t i = 0; i < point_face.size(); ++i) {
    if (point_face[i] < 0) continue;
    if (point_face[i] >= n) throw InputError("label_faces: point associated with a face out of range");
    const bool unlabeled = options.unlabeled_points && point_values[i] == options.unknown;
    values[point_face[i]].push_back(unlabeled ? kUnlabeled : static_cast<int>(std::lower_bound(
        distinct.begin(), distinct.end(), point_values[i]) - distinct.begin()));
  }

  const auto corner = [&](int f, int k) -> const Vec3& { return mesh.vertices[mesh.faces[f][k]]; };
  DensityFit fit;
  for (int f = 0; f < n; ++f) fit.add(corner(f, 0), corner(f, 1), corner(f, 2), values[f].size());
  const LabelRule rule(fit.model(options.occupancy), options.min_occupancy);
  std::vector<int> label(n);
  for (int f = 0; f < n; ++f)
    label[f] = rule.label(values[f].data(), values[f].size(), corner(f, 0), corner(f, 1), corner(f, 2));

  // The votes of each kNoLabel face's neighbours, as the fill takes them and relaxed.
  struct Neighbour {
    int face;
    double length, relaxed_length;
  };
  std::vector<std::vector<Neighbour>> neighbours(n);
  for (const MeshEdge& edge : edge_faces(mesh.faces)) {
    const Vec3 &p = mesh.vertices[edge.vertices[0]], &q = mesh.vertices[edge.vertices[1]];
    for (int f : edge.faces) {
      if (label[f] != kNoLabel) continue;
      const double length = rule.fill_length(corner(f, 0), corner(f, 1), corner(f, 2), p, q, false);
      const double relaxed = rule.fill_length(corner(f, 0), corner(f, 1), corner(f, 2), p, q, true);
      for (int g : edge.faces)
        if (g != f) neighbours[f].push_back({g, length, relaxed});
    }
  }
  EmptyFaceFill().run(label, [&](int f, LengthVote& vote, bool relaxed) {
    for (const Neighbour& g : neighbours[f]) {
      const double length = relaxed ? g.relaxed_length : g.length;
      if (length >= 0) vote.add(label[g.face], length);
    }
  });
  for (int& l : label) l = l == kNoLabel || l == kUnknown ? options.unknown : distinct[l];
  return label;
}

FaceConfidence face_confidence(const std::vector<int>& face_values, const std::vector<int>& point_face,
                         const std::vector<int>& point_values) {
  if (point_face.size() != point_values.size())
    throw InputError("face_confidence: " + std::to_string(point_face.size()) + " point faces for " +
                     std::to_string(point_values.size()) + " values");
  const std::size_t n = face_values.size();
  std::vector<int> agree(n, 0);
  FaceConfidence support{std::vector<float>(n), std::vector<int>(n, 0)};
  for (std::size_t i = 0; i < point_face.size(); ++i) {
    const int f = point_face[i];
    if (f < 0) continue;
    if (static_cast<std::size_t>(f) >= n) throw InputError("face_confidence: point associated with a face out of range");
    ++support.count[f];
    agree[f] += point_values[i] == face_values[f];
  }
  for (std::size_t f = 0; f < n; ++f)
    support.share[f] = support.count[f] > 0 ? static_cast<float>(static_cast<double>(agree[f]) / support.count[f])
                                            : std::numeric_limits<float>::quiet_NaN();
  return support;
}

}  // namespace semcollapse
