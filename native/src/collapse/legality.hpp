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
  /// `locked` flags vertices by index (past its end: free); `weld_group` (empty, or one per
  /// vertex) gives the locked vertices the result welds into one the same id >= 0.
  Legality(const TriMesh& mesh, const Params& params, const std::vector<char>& locked,
           const std::vector<int>& weld_group);
  Legality(const TriMesh&, const Params&, std::vector<char>&&, const std::vector<int>&) = delete;  // keeps references

  bool locked(OpenMesh::VertexHandle v) const {
    return static_cast<std::size_t>(v.idx()) < locked_.size() && locked_[v.idx()];
  }
  /// Collapsing h keeps the mesh a manifold, removes no locked vertex (its from-vertex) and
  /// keeps the weld apart (welds_apart).
  bool removable(OpenMesh::HalfedgeHandle h) const;
  /// No new face of the star, its new vertex at v, is inverted, degenerate or
  /// folded beyond max_fold_angle against a neighbour.
  bool placement_ok(const Vec3& v, const Star& star) const;

 private:
  int weld_group(OpenMesh::VertexHandle v) const {
    return static_cast<std::size_t>(v.idx()) < weld_group_.size() ? weld_group_[v.idx()] : -1;
  }
  /// The result is welded at locked vertices to what lies beyond this mesh (a repair's other
  /// sheets, a tile's neighbours), so an edge made here may be there too, and the weld would give
  /// it more than two faces. Collapsing v0 into v1 makes v0's neighbours v1's: none of them may be
  /// locked if v1 is (a new edge between locked vertices), nor of the weld group of one of v1's
  /// neighbours, nor a neighbour of another vertex of v1's group (two edges the weld makes one).
  bool welds_apart(OpenMesh::VertexHandle v0, OpenMesh::VertexHandle v1) const;

  const TriMesh& mesh_;
  const std::vector<char>& locked_;
  const std::vector<int>& weld_group_;
  double cos_max_fold_;
  double min_normal2_;  ///< twice the smallest face area a collapse may create, squared
};

/// OpenMesh's is_collapse_ok() tags vertices as scratch, which races when edges
/// are evaluated in parallel: the same topological checks, read-only.
bool collapse_ok(const TriMesh& mesh, OpenMesh::HalfedgeHandle h);

}  // namespace semcollapse
