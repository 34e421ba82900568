// Edge adjacency of an indexed triangle mesh, shared by labeling and metrics.
#pragma once

#include <array>
#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

struct MeshEdge {
  std::array<int, 2> vertices;  ///< smaller index first
  std::vector<int> faces;       ///< each face once, increasing
};

/// Unique undirected edges (sorted by vertex pair) with the faces around each.
/// A repeated vertex index makes no edge: face (a, a, b) only has edge (a, b).
std::vector<MeshEdge> edge_faces(const std::vector<Face>& faces);

/// Per face, the lowest face on the same three vertices, in any order: itself for the first of
/// them. A duplicate face is the same surface (the repair merges it, the sampling skips it).
std::vector<int> first_copies(const std::vector<Face>& faces);

}  // namespace semcollapse
