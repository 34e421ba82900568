// The steps of mesh_from_points (semcollapse/surface.hpp): a 2.5D first-surface TIN.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"
#include "semcollapse/surface.hpp"

namespace semcollapse {

/// Throws InputError for a cell that is not finite and > 0, or a max_edge_cells that is NaN or <= 0.
void check_tin_options(const TinOptions& options);

/// Indices of `ids` (into `points`) that are the highest of their `cell` x `cell` cell in x/y,
/// cells at multiples of `cell` in the points' own coordinates; ties go to the first. Increasing.
/// InputError when the cell is too small for the extent (more than 2^31 cells a side).
std::vector<int> highest_per_cell(const std::vector<Vec3>& points, const std::vector<int>& ids, double cell);

/// The Delaunay triangles (Qhull) of `points[ids]` in x/y, as indices into `points`, turning
/// counter-clockwise seen from above; zero-area triangles left out. Computed around the
/// centre of the points' box. InputError for fewer than 3 points or collinear ones.
std::vector<Face> delaunay_xy(const std::vector<Vec3>& points, const std::vector<int>& ids);

/// The faces without any horizontal edge longer than `max_edge`.
std::vector<Face> drop_long_edges(const std::vector<Vec3>& points, const std::vector<Face>& faces, double max_edge);

/// The mesh of `faces` over `points`: only the vertices the faces use, each given one copy
/// per fan of faces around it (faces sharing an edge through it), so that no vertex is a
/// bow-tie. Vertices in order of their point, copies after the first.
Mesh manifold_mesh(const std::vector<Vec3>& points, const std::vector<Face>& faces);

}  // namespace semcollapse
