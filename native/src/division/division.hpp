// Face division before collapse (paper section 6).
#pragma once

#include <cstddef>
#include <vector>

#include "labels/face_state.hpp"
#include "mesh/trimesh.hpp"
#include "semcollapse/progress.hpp"

namespace semcollapse {

struct DivisionOptions {
  double svm_c = 1e5;
  double min_angle = 10;  ///< degrees: a plane closer than this to the face splits it at midpoints
  int max_rounds = 8;     ///< guard against endless splitting of noisy labels
  std::vector<char> locked;  ///< per vertex (missing: free); an edge between two locked ones is never split
};

struct DivisionStats {
  std::size_t faces_divided = 0;
  int rounds = 0;
  std::size_t mixed_faces_left = 0;
};

/// Splits every face whose points carry several labels along the SVM plane that
/// separates its majority label, carrying the cuts to the neighbours so the mesh
/// stays conforming, until no face mixes labels or max_rounds is reached.
/// `faces` lists the points of each face and is kept up to date (points of a
/// split face go to their nearest child); its labels are not used yet.
DivisionStats divide_mixed_faces(TriMesh& mesh, LabeledFaces& faces, const DivisionOptions& options,
                                 Progress* progress = nullptr);

}  // namespace semcollapse
