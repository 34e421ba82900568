#include "collapse/legality.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/geometry.hpp"

namespace semcollapse {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

bool collapse_ok(const TriMesh& m, HalfedgeHandle h) {
  const HalfedgeHandle o = m.opposite_halfedge_handle(h);
  const VertexHandle v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
  if (m.status(m.edge_handle(h)).deleted() || m.status(v0).deleted() || m.status(v1).deleted()) return false;
  // The apex of each face of the edge; its two other edges must not both be border edges.
  auto apex = [&](HalfedgeHandle he, VertexHandle& v) {
    if (m.is_boundary(he)) return true;
    const HalfedgeHandle h1 = m.next_halfedge_handle(he), h2 = m.next_halfedge_handle(h1);
    v = m.to_vertex_handle(h1);
    return !(m.is_boundary(m.opposite_halfedge_handle(h1)) && m.is_boundary(m.opposite_halfedge_handle(h2)));
  };
  VertexHandle vl, vr;
  if (!apex(h, vl) || !apex(o, vr) || vl == vr) return false;
  // An interior edge between two border vertices would pinch the surface.
  if (m.is_boundary(v0) && m.is_boundary(v1) && !m.is_boundary(h) && !m.is_boundary(o)) return false;
  // Link condition: v0 and v1 share no neighbour but the apexes. v1's neighbours are
  // read once (into a small buffer while they fit), not once for each of v0's.
  VertexHandle around_v1[32];
  int count = 0;
  for (auto b : m.vv_range(v1)) {
    if (count == 32) break;
    around_v1[count++] = b;
  }
  for (auto a : m.vv_range(v0)) {
    if (a == vl || a == vr || a == v1) continue;
    if (std::find(around_v1, around_v1 + count, a) != around_v1 + count) return false;
    if (count == 32)  // more neighbours than the buffer holds: the rest directly
      for (auto b : m.vv_range(v1))
        if (a == b) return false;
  }
  return true;
}

Legality::Legality(const TriMesh& mesh, const Params& params, const std::vector<char>& locked,
                   const std::vector<int>& weld_group)
    : mesh_(mesh), locked_(locked), weld_group_(weld_group), cos_max_fold_(std::cos(params.max_fold_angle * M_PI / 180)) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (auto v : mesh.vertices()) {
    lo = lo.cwiseMin(to_eigen(mesh.point(v)));
    hi = hi.cwiseMax(to_eigen(mesh.point(v)));
  }
  min_normal2_ = std::pow(2 * 1e-10 * (hi - lo).squaredNorm(), 2);
}

bool Legality::removable(HalfedgeHandle h) const {
  const VertexHandle v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
  return !locked(v0) && collapse_ok(mesh_, h) && welds_apart(v0, v1);
}

bool Legality::welds_apart(VertexHandle v0, VertexHandle v1) const {
  const int group1 = weld_group(v1);
  for (auto a : mesh_.vv_range(v0)) {
    if (a == v1 || (!locked(a) && group1 < 0)) continue;
    const int group = weld_group(a);
    bool adjacent = false, same_group = false;
    for (auto b : mesh_.vv_range(v1)) {
      adjacent = adjacent || a == b;
      same_group = same_group || (group >= 0 && b != a && weld_group(b) == group);
    }
    if (adjacent) continue;
    if (same_group || (locked(a) && locked(v1))) return false;
    // The new edge (v1, a) is (v1's copy, a) in the weld: a must not neighbour a copy already.
    if (group1 >= 0)
      for (auto b : mesh_.vv_range(a))
        if (b != v0 && b != v1 && weld_group(b) == group1) return false;
  }
  return true;
}

bool Legality::placement_ok(const Vec3& v, const Star& s) const {
  const std::size_t n = s.new_faces.size();
  if (n == 0) return false;
  thread_local std::vector<Vec3> normals;
  normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const NewFace& f = s.new_faces[i];
    normals[i] = area_normal(v, f.b, f.c);
    const double len2 = normals[i].squaredNorm();
    if (len2 <= min_normal2_ || normals[i].dot(s.old_normals[i]) <= 0) return false;
    normals[i] /= std::sqrt(len2);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int j = s.new_faces[i].after;  // the face sharing the spoke (v, c_i)
    if (j >= 0 && normals[i].dot(normals[j]) < cos_max_fold_) return false;
    const FaceHandle outside = s.outside[i];
    if (outside.is_valid()) {
      Vec3 c[3];
      int k = 0;
      for (auto w : mesh_.fv_range(outside)) c[k++] = to_eigen(mesh_.point(w));
      const Vec3 no = area_normal(c[0], c[1], c[2]);
      if (no.squaredNorm() > 0 && normals[i].dot(no.normalized()) < cos_max_fold_) return false;
    }
  }
  return true;
}

}  // namespace semcollapse
