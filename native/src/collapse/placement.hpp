// Where the vertex replacing a collapsed edge may go (paper section 4): the
// least-squares system of the objectives (eq. 1-8) with the label planes from
// SVMs or the direct search. collapse/choice.hpp picks among the positions by cost.
#pragma once

#include <atomic>
#include <utility>
#include <vector>

#include "planes/direct_search.hpp"
#include "labels/face_state.hpp"
#include "collapse/legality.hpp"
#include "collapse/objectives.hpp"
#include "semcollapse/params.hpp"
#include "collapse/star.hpp"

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

/// The positions a collapse may give its new vertex, and the system they solve.
struct Proposal {
  explicit Proposal(LeastSquares objectives) : system(std::move(objectives)), geometric_system(system) {}
  LeastSquares system;               ///< the objectives (eq. 1-8): C_p is its residual
  Vec3 position = Vec3::Zero();      ///< the system's solution, or v1 where v1 is locked
  bool fixed = false;                ///< v1 is locked: no other position is allowed
  /// Not in the paper (Params::geometric_candidate): also the solution of objectives 1-5 alone,
  /// where the label planes or the contour added rows and C_g measures the points' feet.
  bool geometric = false;
  LeastSquares geometric_system;     ///< objectives 1-5
};

class Placement {
 public:
  /// `labeled` null: geometry only (objectives 1-5). `svm_points` flags the points the SVM uses.
  Placement(const TriMesh& mesh, const LabeledFaces* labeled, const std::vector<char>& svm_points,
            const Params& params);

  /// The objectives' system of the star, with the label planes and contour points
  /// (objectives 6-7) where the star's faces hold several labels; a locked v1 stays.
  Proposal propose(const Star& star, const Legality& legality, PlacementScratch& scratch) const;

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
