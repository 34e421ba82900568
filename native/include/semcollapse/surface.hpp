// Real inputs that come with only half of what the method takes: a classified
// cloud without a mesh (LiDAR), or a labeled mesh without a cloud (the SUM case).
#pragma once

#include <cmath>
#include <vector>

#include "classes.hpp"
#include "mesh.hpp"

namespace semcollapse {

/// A 2.5D first-surface TIN of a classified cloud (mesh_from_points).
struct TinOptions {
  /// Grid cell size in x/y, in the cloud's units: the highest point of each cell is a vertex.
  /// Cells lie at multiples of `cell` in the cloud's coordinates (x in [k cell, (k + 1) cell)).
  double cell = 0.5;
  /// A triangle with a horizontal (x/y) edge longer than max_edge_cells * cell is dropped:
  /// the convex hull's slivers and bridges over gaps (water, occlusion) go, while triangles
  /// of neighbouring cells (at most 2 sqrt(2) = 2.83 cells long) and over a missing cell
  /// (about 3 cells) stay. Infinity keeps every triangle.
  double max_edge_cells = 4;
  /// Labels of points that never build the surface: the ASPRS noise, 7 (low noise) and 18 (high
  /// noise). A LAS or LAZ cloud has none left when read (PointReadOptions::noise_labels).
  std::vector<int> excluded_labels = ClassTable::asprs().noise_labels();
};

/// The first surface of `cloud`: the highest point of each `cell` x `cell` grid cell
/// (ties: the first such point), Delaunay-triangulated in x/y (Qhull), slivers dropped
/// (TinOptions::max_edge_cells). The vertices are input points, bit for bit (computation
/// runs around a local origin), the faces turn counter-clockwise seen from above (normals
/// +z), every edge has one or two faces; a vertex where kept triangles meet in separate
/// fans gets one copy per fan, so the mesh is manifold. double_precision is set; no
/// face labels. InputError for a bad cloud or option, or when fewer than three points
/// are left, or they are collinear in x/y.
Mesh mesh_from_points(const PointCloud& cloud, const TinOptions& options = {});

/// Poisson-disk samples of a labeled mesh's surface (sample_faces).
struct SampleOptions {
  /// Points per square unit of area; 0: 40 points per face on average (40 / mean face area).
  double density = 0;
  unsigned seed = 1;  ///< the same seed, the same points
};

/// The Poisson radius of a density: no two samples of sample_faces are closer than it.
/// r = sqrt(kPoissonPacking / density): a greedy Poisson-disk set drawn from ten candidates per
/// point packs about 0.57 points per r^2 (measured on planes and on the SUM crop, within 2 %),
/// so the cloud holds about density x area points on a surface large against r.
constexpr double kPoissonPacking = 0.57;
inline double poisson_radius(double density) { return std::sqrt(kPoissonPacking / density); }

/// A labeled cloud on `mesh`: uniform candidates (ten per point expected, in proportion to the
/// faces' areas, from `seed`) thinned greedily to a Poisson-disk set of radius
/// poisson_radius(density): a candidate is kept when no kept one is closer (Euclidean, as
/// MeshLab's Poisson-disk sampling), candidates taken in a random order within blocks of 32
/// radii, block after block. Each point carries its face's label, and instance when the mesh
/// has face_instances; points come face by face. A face repeating an earlier face's three
/// vertices is the same surface (the repair merges it into the earlier one): not sampled again. InputError when the mesh has no face_labels,
/// no area, or the density is negative, NaN, infinite or would make more than 2 x 10^7 points.
PointCloud sample_faces(const Mesh& mesh, const SampleOptions& options = {});

}  // namespace semcollapse
