// Welding vertices: the close vertices of an input before its repair (repair.hpp), and the weld
// back of split copies after the collapse; weld_by_id (public: semcollapse/weld.hpp) is the
// project's one weld, which the tiled runs call too.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"
#include "semcollapse/weld.hpp"

namespace semcollapse {

/// The weld back: the vertices flagged in `candidates` (one flag per vertex) whose coordinates
/// are bit-identical become one (weld_by_id, WeldOrder::Stable); no other vertex moves.
/// For a repaired mesh, candidates = RepairedMesh::locked: the copies of a split vertex are
/// welded to it again, and the input's topology there is back.
Mesh weld_vertices(const Mesh& mesh, const std::vector<char>& candidates);

/// Per vertex, the vertex it is welded to (itself when it is kept): taken in index order, each
/// vertex joins the lowest kept vertex within `distance` of it (Euclidean, <= distance), or is
/// kept. Equal positions (0 == -0) always join; distance 0 welds those only. Sequential and
/// free of hash order: the same answer every run. Throws InputError on a negative or
/// non-finite distance.
std::vector<int> close_vertices(const std::vector<Vec3>& points, double distance);

}  // namespace semcollapse
