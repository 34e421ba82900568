// The cost of a collapse, eq. 13: C = alpha C_g + beta C_s + gamma C_c + delta C_p,
// the point-cloud terms (eq. 10-12) as the change from the star's current state.
#pragma once

#include <utility>

#include "labels/face_state.hpp"
#include "collapse/objectives.hpp"
#include "collapse/point_costs.hpp"
#include "semcollapse/params.hpp"
#include "collapse/star.hpp"
#include "collapse/unsampled_surface.hpp"

namespace semcollapse {

/// Per-thread working memory of the cost of one star.
struct CostScratch {
  StarPoints points;           ///< the star's costed points (CostedPoints), read once per star by start()
  StarCosts after;             ///< evaluates the star after the collapse
  StarCosts chosen;            ///< the evaluation kept by keep(): of the placement chosen
  StarState before;            ///< of the star as it is
  double mislabel_change = 0;  ///< mislabeled points gained by the last placement costed
  std::size_t largest_star = 0;   ///< the most points of a star start() took
  std::size_t thinned_stars = 0;  ///< stars start() took on a sample of their points

  /// The last placement costed becomes `chosen` (the vectors swap: nothing is copied).
  void keep() { std::swap(after, chosen); }
};

class CollapseCost {
 public:
  /// `labeled` null: geometry only, C = delta C_p. `unsampled`, when given, adds
  /// the surface the cloud does not sample to C_g.
  CollapseCost(const TriMesh& mesh, const LabeledFaces* labeled, const Params& params,
               const UnsampledSurface* unsampled = nullptr)
      : mesh_(mesh), labeled_(labeled), params_(params), unsampled_(unsampled) {}

  /// Gathers the star's costed points and takes its current C_g, C_s and C_c on them:
  /// call once per star, before cost().
  void start(const Star& star, CostScratch& scratch) const;
  /// Eq. 13 for the new vertex at x; `ls` is the placement's system (C_p its residual).
  double cost(const Vec3& x, const LeastSquares& ls, const Star& star, CostScratch& scratch) const;

 private:
  /// The star as it is, on its gathered points.
  StarState current(const Star& star, const StarPoints& points) const;
  /// C_g of the points as they are and after the collapse to x (`after` has assigned
  /// them), measured from the points' feet on the input surface; not yet weighted.
  double feet_sq_distance(const Star& star, const StarPoints& points) const;
  double feet_sq_distance(const Vec3& x, const Star& star, const StarPoints& points, const StarCosts& after) const;
  /// How far a new vertex at x leaves the data: its squared distance to the
  /// star's current faces plus, squared, its distance to the nearest costed point
  /// (at squared distance nearest_point_sq) beyond their mean spacing.
  double vertex_off_surface(const Vec3& x, const Star& star, const StarPoints& points, double nearest_point_sq) const;

  const TriMesh& mesh_;
  const LabeledFaces* labeled_;
  const Params& params_;
  const UnsampledSurface* unsampled_;
};

}  // namespace semcollapse
