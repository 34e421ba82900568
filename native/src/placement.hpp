// Where the vertex replacing a collapsed edge goes (paper section 4): the
// least-squares system of the objectives (eq. 1-8) with the label planes from
// SVMs or the direct search, and a fallback to the endpoints and the midpoint.
#pragma once

#include <atomic>
#include <vector>

#include "collapse_cost.hpp"
#include "direct_search.hpp"
#include "labeled_faces.hpp"
#include "legality.hpp"
#include "objectives.hpp"
#include "semcollapse/params.hpp"
#include "star.hpp"

namespace semcollapse {

/// Per-thread working memory of the placement.
struct PlacementScratch {
  std::vector<int> labels;  ///< distinct labels of the star's faces that hold points
  std::vector<Plane> planes;
  std::vector<Vec3> contour;
  PlaneFitCache::Key svm_key;  ///< the training set of a plane: point ids with their side
  std::vector<Vec3> svm_points;
  std::vector<char> svm_side;
  DirectSearchProblem search;
  bool segmented = false;  ///< the last place() added label planes or contour points
};

/// The chosen placement and its cost (eq. 13); legal false when none is legal.
struct Placed {
  bool legal = false;
  Vec3 position = Vec3::Zero();
  double cost = 0;
};

class Placement {
 public:
  /// `labeled` null: geometry only (objectives 1-5). `svm_points` flags the points the SVM uses.
  Placement(const TriMesh& mesh, const LabeledFaces* labeled, const std::vector<char>& svm_points,
            const Params& params);

  /// The legal placement of least cost: the objectives' solution, or where it
  /// mislabels points (not in the paper) the cheaper of the endpoints and the
  /// midpoint, and (Params::geometric_candidate) the solution of objectives 1-5
  /// alone; a locked v1 stays where it is. `cost_scratch.chosen` then holds the
  /// star after the collapse at that placement.
  Placed place(const Star& star, const Legality& legality, const CollapseCost& cost, PlacementScratch& scratch,
               CostScratch& cost_scratch) const;

  std::size_t svm_fits() const { return svm_fits_.load(); }
  std::size_t direct_searches() const { return direct_searches_.load(); }

 private:
  /// Objectives 1-5, those of geometry alone.
  LeastSquares geometric_objectives(const Star& star) const;
  /// Objectives 6-7; false when they add no row.
  bool add_segmentation_objectives(const Star& star, LeastSquares& ls, PlacementScratch& s) const;
  bool fit_label_planes(const Star& star, PlacementScratch& s) const;
  void search_placement(const Star& star, PlacementScratch& s) const;

  const TriMesh& mesh_;
  const LabeledFaces* labeled_;
  const std::vector<char>& svm_points_;
  const Params& params_;
  const bool segmentation_;
  mutable PlaneFitCache fits_;
  /// svm_fits_ counts the fits made, not those the cache gave; with several threads two
  /// may fit the same set at once, so the count may differ by a few from run to run.
  mutable std::atomic<std::size_t> svm_fits_{0}, direct_searches_{0};
};

}  // namespace semcollapse
