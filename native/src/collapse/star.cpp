#include "collapse/star.hpp"

#include <algorithm>

#include "mesh/geometry.hpp"

namespace semcollapse {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

template <class T>
bool contains(const std::vector<T>& v, const T& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

Vec3 position(const TriMesh& m, VertexHandle v) { return to_eigen(m.point(v)); }

/// Face f of the star, rotated so that its first corner moves, from `first`, a halfedge
/// of f from a moving vertex; it survives as a new face unless incident to both.
void add_face(const TriMesh& m, const LabeledFaces* labeled, VertexHandle v0, VertexHandle v1, FaceHandle f,
              HalfedgeHandle first, Star& s) {
  auto moves = [&](VertexHandle v) { return v == v0 || v == v1; };
  HalfedgeHandle second = m.next_halfedge_handle(first);
  VertexHandle b = m.to_vertex_handle(first), c = m.to_vertex_handle(second);
  if (moves(b) || moves(c)) {  // incident to both: rotated from its own halfedge, as it always was
    first = m.halfedge_handle(f);
    while (!moves(m.from_vertex_handle(first))) first = m.next_halfedge_handle(first);
    second = m.next_halfedge_handle(first);
    b = m.to_vertex_handle(first);
    c = m.to_vertex_handle(second);
  }
  const VertexHandle a = m.from_vertex_handle(first);
  const std::array<Vec3, 3> tri = {position(m, a), position(m, b), position(m, c)};
  s.geometry.faces.push_back(tri);
  if (moves(b) || moves(c)) return;  // vanishes
  NewFace nf;
  nf.b = tri[1];
  nf.c = tri[2];
  nf.b_id = b.idx();
  nf.c_id = c.idx();
  const FaceHandle outside = m.opposite_face_handle(second);
  nf.outside_label = labeled && outside.is_valid() ? labeled->label(outside) : kNoLabel;
  s.outside.push_back(outside);
  s.new_faces.push_back(nf);
  s.survivors.push_back(f);
  s.old_normals.push_back(area_normal(tri[0], tri[1], tri[2]));
}

/// One circulation of each moving vertex's outgoing halfedges gives the star's faces (in
/// the order of vf_range, which visits the faces of these halfedges), the border edges
/// around the star, oriented along their loops, and the link vertices.
void gather_around(const TriMesh& m, const LabeledFaces* labeled, HalfedgeHandle h, Star& s) {
  const VertexHandle v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
  auto moves = [&](VertexHandle v) { return v == v0 || v == v1; };
  // The faces around v1 already seen around v0: those incident to both, the edge's own.
  const FaceHandle both[2] = {m.face_handle(h), m.opposite_face_handle(h)};
  EdgeStar& star = s.geometry;
  for (VertexHandle v : {v0, v1})
    for (auto he : m.voh_range(v)) {
      const FaceHandle f = m.face_handle(he);
      if (f.is_valid() && (v == v0 || (f != both[0] && f != both[1]))) {
        s.faces.push_back(f);
        add_face(m, labeled, v0, v1, f, he, s);
      }
      const VertexHandle w = m.to_vertex_handle(he);
      if (v == v1 && w == v0) continue;  // the edge itself, seen from v0 already
      if (m.is_boundary(he))
        star.border.push_back({position(m, v), position(m, w), true, moves(w)});
      else if (m.is_boundary(m.opposite_halfedge_handle(he)))
        star.border.push_back({position(m, w), position(m, v), moves(w), true});
      if (!moves(w) && !contains(s.link_ids, w.idx())) {
        s.link_ids.push_back(w.idx());
        star.link.push_back(position(m, w));
      }
    }
}

}  // namespace

void gather_star(const TriMesh& m, const LabeledFaces* labeled, HalfedgeHandle h, Star& s) {
  const VertexHandle v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
  s.halfedge = h;
  s.geometry.clear();
  s.faces.clear();
  s.survivors.clear();
  s.outside.clear();
  s.new_faces.clear();
  s.old_normals.clear();
  s.link_ids.clear();
  s.points.clear();
  s.geometry.v0 = position(m, v0);
  s.geometry.v1 = position(m, v1);
  gather_around(m, labeled, h, s);
  link_spokes(s.new_faces);
  if (labeled)
    for (FaceHandle f : s.faces)
      for (int p : labeled->points(f)) s.points.push_back(p);
}

void gather_points(const LabeledFaces& labeled, const Star& star, const CostedPoints& sample, StarPoints& points) {
  const std::vector<Vec3>& cloud = labeled.cloud();
  const std::vector<int>& values = labeled.values();
  const std::size_t n = sample.size();
  points.positions.resize(n);
  points.values.resize(n);
  points.ids.resize(n);
  points.faces.resize(n);
  double sq = 0;
  std::size_t next_face = 0, face_end = 0;  // star.points holds the faces' points face after face
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = sample[k];
    while (i >= face_end) face_end += labeled.points(star.faces[next_face++]).size();
    const int id = star.points[i];
    points.positions[k] = cloud[id];
    points.values[k] = values[id];
    points.ids[k] = id;
    points.faces[k] = static_cast<int>(next_face - 1);
    sq += labeled.sq_distance(id);
  }
  points.sq_distance = sq;
  points.weight = sample.weight();
}

}  // namespace semcollapse
