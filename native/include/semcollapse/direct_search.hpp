// Direct search of the placement (paper 4.3.3), used where no plane separates the labels.
#pragma once

#include <array>
#include <vector>

#include "svm.hpp"

namespace semcollapse {

struct DirectSearchProblem {
  Vec3 v0, v1;  ///< endpoints of the collapsing edge
  /// Each face after the collapse is (v, link[i][0], link[i][1]), v the new vertex.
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
};

DirectSearchResult direct_search(const DirectSearchProblem& problem);

}  // namespace semcollapse
