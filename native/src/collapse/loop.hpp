// The greedy edge-collapse loop (paper sections 3-5): a priority queue of
// candidate collapses, costed lazily again when their star changed. What a
// candidate is made of lives beside it: star.hpp (the edge's neighbourhood),
// placement.hpp (where the new vertex goes), collapse_cost.hpp (eq. 13),
// legality.hpp (which collapses are allowed), stop_rule.hpp (when to stop).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "labels/face_state.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/progress.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

struct CollapseStats {
  std::size_t collapses = 0;
  std::size_t svm_fits = 0;
  std::size_t direct_searches = 0;
  std::size_t largest_star_points = 0;  ///< the most points a costed star held
  std::size_t thinned_stars = 0;        ///< star costings on a sample of its points (CostedPoints)
  std::string stop_reason;
};

/// Collapses edges of `mesh` until a stopping criterion of `params` holds.
/// With params.use_point_cloud and points in `labeled`, labels its faces first
/// and keeps its state up to date; `svm_points` flags the points the SVM uses.
/// `input_faces` is the face count target_ratio refers to. `locked` flags
/// vertices by index (past its end: free): no collapse moves or removes a
/// locked vertex, nor makes an edge the weld at them would crowd (Legality;
/// `weld_group`: which locked vertices the weld joins). Deleted elements are left
/// for garbage collection.
CollapseStats collapse_edges(TriMesh& mesh, LabeledFaces& labeled, const std::vector<char>& svm_points,
                             const Params& params, std::size_t input_faces, Progress* progress,
                             const std::vector<char>& locked = {}, const std::vector<int>& weld_group = {});

}  // namespace semcollapse
