// The repair of a real input (city models, photogrammetry) into manifold sheets the half-edge
// mesh (trimesh.hpp) accepts, with the vertices where it cut the mesh locked, so that the
// result of the collapse can be welded back to the input's topology there (weld.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

struct RepairOptions {
  double weld_distance = 0;  ///< vertices this close become one (close_vertices); 0: equal positions only
};

/// What repair_mesh did, step by step.
struct RepairReport {
  std::size_t welded_vertices = 0;         ///< vertices welded to another (step 1)
  std::size_t zero_area_faces = 0;         ///< faces of exactly zero area or repeating a vertex, dropped (step 2)
  std::size_t duplicate_faces = 0;         ///< faces on the same three vertices as an earlier one, merged (step 3)
  std::size_t conflicting_duplicates = 0;  ///< of those, with another label or instance than the face kept
  std::size_t unreferenced_vertices = 0;   ///< vertices no kept face uses, dropped
  std::size_t flipped_faces = 0;           ///< faces turned to their component's orientation (step 4)
  std::size_t non_manifold_edges = 0;      ///< edges of three faces or more, cut (step 5)
  std::size_t opposed_edges = 0;           ///< edges of two faces of opposite orientations, cut (step 5)
  std::size_t bow_tie_vertices = 0;        ///< vertices whose faces meet only there, in several fans
  std::size_t vertex_copies = 0;           ///< vertices added by the cuts: one per fan beyond a vertex's first

  bool any() const;
  /// One line, e.g. "welded 12 vertices, dropped 3 zero-area faces, merged 1176 duplicate faces,
  /// flipped 57 faces, split 42 non-manifold edges and 55 bow-tie vertices (118 vertex copies)";
  /// "nothing to repair" when nothing was.
  std::string summary() const;
};

struct RepairedMesh {
  Mesh mesh;                       ///< manifold sheets, with the input's face data
  std::vector<char> locked;        ///< per vertex of mesh: a split vertex (the original and each copy)
  std::vector<int> source_vertex;  ///< per vertex of mesh: the input vertex it stands for
  std::vector<int> source_face;    ///< per face of mesh: the input face it is
  /// Per input face: the face of mesh that stands for it (itself, or for a duplicate the face it
  /// was merged into), or -1 when it was dropped as zero-area.
  std::vector<int> input_face;
  RepairReport report;
};

/// Repairs `input` (validate()d: InputError) in this order:
/// 1. welds its vertices (close_vertices, options.weld_distance); a welded vertex takes the
///    position of the vertex it joins;
/// 2. drops faces that repeat a vertex or whose area is exactly zero (collinear corners: their
///    cross product is the zero vector);
/// 3. merges faces on the same three vertices, in any order: the first is kept, with its face data;
///    then drops the vertices no face uses;
/// 4. orients each component (faces joined by edges of exactly two faces) alike: walking it
///    breadth-first from its lowest face, each face is turned to agree with the face it was
///    reached from; then, when more than half its faces were turned, the whole component is
///    turned back, so the majority keeps its input orientation (a tie: the lowest face's);
/// 5. cuts every edge of three faces or more, and every edge whose two faces still disagree:
///    each vertex gets one copy per fan of its faces joined by the other edges (the fan of its
///    lowest face keeps the vertex), so a bow-tie vertex too gets one per fan; the vertex and
///    its copies are locked.
/// Faces keep their order, vertices theirs (copies come after all of them), each face keeps its
/// first corner: a mesh with nothing to repair comes back identical. Sequential: deterministic.
RepairedMesh repair_mesh(const Mesh& input, const RepairOptions& options = {});

/// Edges by their number of faces (a face on the same three vertices as another counts apart).
struct EdgeTally {
  std::size_t edges = 0;
  std::size_t border = 0;        ///< of one face
  std::size_t non_manifold = 0;  ///< of three faces or more
};
EdgeTally tally_edges(const Mesh& mesh);

}  // namespace semcollapse
