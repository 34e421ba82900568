// The star of a collapsing edge (CGAL's Edge_profile): the faces around it,
// the faces the collapse would create, its border and link, and its points.
#pragma once

#include <vector>

#include "labels/face_state.hpp"
#include "collapse/objectives.hpp"
#include "collapse/point_costs.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

struct Star {
  OpenMesh::HalfedgeHandle halfedge;  ///< collapses its from-vertex v0 into its to-vertex v1
  EdgeStar geometry;                     ///< what the placement objectives read
  std::vector<OpenMesh::FaceHandle> faces;      ///< faces incident to v0 or v1
  std::vector<OpenMesh::FaceHandle> survivors;  ///< faces that remain, in new_faces order
  std::vector<OpenMesh::FaceHandle> outside;    ///< the face across each new face's link edge (may be invalid)
  std::vector<NewFace> new_faces;
  std::vector<Vec3> old_normals;  ///< of each survivor
  std::vector<int> link_ids;      ///< vertex ids of geometry.link
  std::vector<int> points;        ///< ids of the points of `faces`
};

/// Fills `star` for the collapse of `h`. `labeled` (null: geometry only) gives
/// the labels of the outside faces and the points.
void gather_star(const TriMesh& mesh, const LabeledFaces* labeled, OpenMesh::HalfedgeHandle h, Star& star);

/// The star's points that `sample` picks (of star.points): positions, values, ids, faces
/// and the sum of their current squared distances.
void gather_points(const LabeledFaces& labeled, const Star& star, const CostedPoints& sample, StarPoints& points);

/// The edge of `he` lies between two faces of different labels. Inline: the costs
/// ask it of every edge of every star.
inline bool on_contour(const TriMesh& m, const LabeledFaces& labeled, OpenMesh::HalfedgeHandle he) {
  const OpenMesh::FaceHandle f = m.face_handle(he), g = m.opposite_face_handle(he);
  if (!f.is_valid() || !g.is_valid()) return false;
  const int a = labeled.label(f), b = labeled.label(g);
  return a != kNoLabel && b != kNoLabel && a != b;
}

}  // namespace semcollapse
