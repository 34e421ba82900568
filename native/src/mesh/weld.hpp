// Welding vertices: the close vertices of an input before its repair (repair.hpp), and the weld
// back of split copies, or of a tiled run's pieces, after the collapse. The project's one weld.
#pragma once

#include <cstdint>
#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// Where weld_by_id puts each vertex of its result.
enum class WeldOrder {
  /// A group of welded vertices at the place of its first (lowest) vertex, every vertex in its
  /// order: a mesh with nothing to weld comes back identical.
  Stable,
  /// First one vertex per id >= 0, by increasing id, then the vertices of id < 0 in their
  /// order: python/semcollapse/_tiles_weld.py's `_weld` (np.unique of the source ids).
  SharedFirst,
};

/// Vertices with the same id >= 0 become one vertex, at the coordinates of the first (lowest)
/// of them; a vertex of id < 0 stays its own. No vertex is dropped (one no face uses stays);
/// faces keep their order, orientation and face data, each corner remapped, and none is
/// dropped (not even one that now repeats a vertex). `new_index`, when given, receives each
/// input vertex's index in the result. Throws InputError when `id` is not one per vertex.
Mesh weld_by_id(const Mesh& mesh, const std::vector<std::int64_t>& id, WeldOrder order = WeldOrder::Stable,
                std::vector<int>* new_index = nullptr);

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
