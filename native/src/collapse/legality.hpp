// Which collapses are legal: the link condition (topology), locked vertices,
// and for a placement no inverted, degenerate or sharply folded face.
#pragma once

#include <vector>

#include "semcollapse/params.hpp"
#include "collapse/star.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

class Legality {
 public:
  /// `locked` flags vertices by index (past its end: free).
  Legality(const TriMesh& mesh, const Params& params, const std::vector<char>& locked);
  Legality(const TriMesh&, const Params&, std::vector<char>&&) = delete;  // it keeps a reference to `locked`

  bool locked(OpenMesh::VertexHandle v) const {
    return static_cast<std::size_t>(v.idx()) < locked_.size() && locked_[v.idx()];
  }
  /// Collapsing h keeps the mesh a manifold and removes no locked vertex (its from-vertex).
  bool removable(OpenMesh::HalfedgeHandle h) const;
  /// No new face of the star, its new vertex at v, is inverted, degenerate or
  /// folded beyond max_fold_angle against a neighbour.
  bool placement_ok(const Vec3& v, const Star& star) const;

 private:
  const TriMesh& mesh_;
  const std::vector<char>& locked_;
  double cos_max_fold_;
  double min_normal2_;  ///< twice the smallest face area a collapse may create, squared
};

/// OpenMesh's is_collapse_ok() tags vertices as scratch, which races when edges
/// are evaluated in parallel: the same topological checks, read-only.
bool collapse_ok(const TriMesh& mesh, OpenMesh::HalfedgeHandle h);

}  // namespace semcollapse
