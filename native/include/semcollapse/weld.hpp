// The weld of vertices that one id names: a repaired mesh's split copies joined again, or the
// pieces of a tiled run joined into one mesh by their shared vertices' source ids.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh.hpp"

namespace semcollapse {

/// Where weld_by_id puts each vertex of its result.
enum class WeldOrder {
  /// A group of welded vertices at the place of its first (lowest) vertex, every vertex in its
  /// order: a mesh with nothing to weld comes back identical.
  Stable,
  /// First one vertex per id >= 0, by increasing id, then the vertices of id < 0 in their
  /// order: the tiled runs' order (python/semcollapse/_tiles_weld.py).
  SharedFirst,
};

/// Vertices with the same id >= 0 become one vertex, at the coordinates of the first (lowest)
/// of them; a vertex of id < 0 stays its own. No vertex is dropped (one no face uses stays);
/// faces keep their order, orientation and face data, each corner remapped, and none is
/// dropped (not even one that now repeats a vertex). `new_index`, when given, receives each
/// input vertex's index in the result. Throws InputError when `id` is not one per vertex.
Mesh weld_by_id(const Mesh& mesh, const std::vector<std::int64_t>& id, WeldOrder order = WeldOrder::Stable,
                std::vector<int>* new_index = nullptr);

}  // namespace semcollapse
