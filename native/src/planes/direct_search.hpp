// Direct search of the placement (paper 4.3.3), used where no plane separates the labels.
#pragma once

#include <array>
#include <vector>

#include "planes/svm.hpp"

namespace semcollapse {

struct DirectSearchProblem {
  Vec3 v0, v1;  ///< endpoints of the collapsing edge
  /// Each face after the collapse is (v, link[i][0], link[i][1]), v the new vertex,
  /// counter-clockwise seen from `normal` when it is not inverted.
  std::vector<std::array<Vec3, 2>> link;
  Vec3 normal;  ///< of the local tangent plane P
  std::vector<Vec3> points;  ///< the points of the faces around the edge
  std::vector<int> labels;
};

struct DirectSearchResult {
  bool found = false;           ///< false when no placement keeps every face un-inverted
  Vec3 best = Vec3::Zero();     ///< p*, in the tangent plane through the edge midpoint
  std::array<Plane, 2> planes;  ///< orthogonal planes meeting at d* (through p*, along the normal)
  double impurity = 0;          ///< continuous label mixing at p*
  int evaluations = 0;          ///< impurities computed (the search's cost, each points x faces)
};

/// In the plane P through the edge midpoint normal to `normal`, the placement of the new
/// vertex that minimises the label impurity of the new faces (a membership-weighted share
/// of points in faces of another majority label), over placements that invert no face:
/// a start along the edge, a coarse grid, then a cross-pattern search down to 1e-2 of the
/// mean link edge length (a tenth of the membership ramp; the paper: 1e-4); a pure
/// placement (impurity 0) ends the search, nothing improves on it. Uses at most 1000
/// points (evenly thinned). Thread-safe.
DirectSearchResult direct_search(const DirectSearchProblem& problem);

}  // namespace semcollapse
