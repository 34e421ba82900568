// The star of an edge (gather_star): its faces, their rotation, the new faces, border and link,
// checked on every edge of a mesh with interior vertices, a border and a hole.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "collapse/star.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

Vec3 position(const TriMesh& m, VertexHandle v) { return to_eigen(m.point(v)); }

/// A bumpy 6 x 6 grid with the two faces of one interior quad deleted: a hole.
TriMesh holed_grid() {
  TriMesh mesh = to_trimesh(test::height_field(6, 6, test::bumps));
  mesh.request_face_status();
  mesh.request_edge_status();
  mesh.request_vertex_status();
  int deleted = 0;
  for (auto f : mesh.faces()) {
    Vec3 centre = Vec3::Zero();
    for (auto v : mesh.fv_range(f)) centre += position(mesh, v) / 3;
    if (centre.x() > 2 && centre.x() < 3 && centre.y() > 2 && centre.y() < 3) mesh.delete_face(f, false), ++deleted;
  }
  EXPECT_EQ(deleted, 2);
  mesh.garbage_collection();
  return mesh;
}

}  // namespace

TEST(Star, GathersTheFacesAroundTheEdgeRotatedToAMovingCornerAndTheFacesTheCollapseMakes) {
  const TriMesh mesh = holed_grid();
  int stars = 0, with_border = 0;
  for (auto h : mesh.halfedges()) {
    const VertexHandle v0 = mesh.from_vertex_handle(h), v1 = mesh.to_vertex_handle(h);
    const auto moves = [&](VertexHandle v) { return v == v0 || v == v1; };
    Star s;
    gather_star(mesh, nullptr, h, s);
    ++stars;
    // The faces around v0, then those around v1 not seen yet, in vf_range's order.
    std::vector<FaceHandle> expected;
    for (VertexHandle v : {v0, v1})
      for (auto f : mesh.vf_range(v))
        if (std::find(expected.begin(), expected.end(), f) == expected.end()) expected.push_back(f);
    ASSERT_EQ(s.faces, expected);
    ASSERT_EQ(s.geometry.faces.size(), s.faces.size());
    std::size_t next_new = 0;
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      // Rotated from the face's own halfedge to its first moving corner, orientation kept.
      auto he = mesh.halfedge_handle(s.faces[i]);
      while (!moves(mesh.from_vertex_handle(he))) he = mesh.next_halfedge_handle(he);
      const VertexHandle a = mesh.from_vertex_handle(he), b = mesh.to_vertex_handle(he),
                         c = mesh.to_vertex_handle(mesh.next_halfedge_handle(he));
      EXPECT_EQ(s.geometry.faces[i][0], position(mesh, a));
      EXPECT_EQ(s.geometry.faces[i][1], position(mesh, b));
      EXPECT_EQ(s.geometry.faces[i][2], position(mesh, c));
      if (moves(b) || moves(c)) continue;  // incident to both: no new face
      ASSERT_LT(next_new, s.new_faces.size());
      EXPECT_EQ(s.survivors[next_new], s.faces[i]);
      EXPECT_EQ(s.new_faces[next_new].b_id, b.idx());
      EXPECT_EQ(s.new_faces[next_new].c_id, c.idx());
      EXPECT_EQ(s.outside[next_new], mesh.opposite_face_handle(mesh.next_halfedge_handle(he)));
      ++next_new;
    }
    EXPECT_EQ(next_new, s.new_faces.size());
    // The spokes: each new face's neighbours across (v, b) and (v, c), none on the star's border.
    int open_spokes = 0;
    for (std::size_t i = 0; i < s.new_faces.size(); ++i) {
      const NewFace& f = s.new_faces[i];
      for (std::size_t j = 0; j < s.new_faces.size(); ++j) {
        if (j == i) continue;
        EXPECT_EQ(s.new_faces[j].b_id == f.c_id, f.after == static_cast<int>(j));
        EXPECT_EQ(s.new_faces[j].c_id == f.b_id, f.before == static_cast<int>(j));
      }
      open_spokes += (f.before < 0) + (f.after < 0);
    }
    if (s.geometry.border.empty()) EXPECT_EQ(open_spokes, 0);  // an inner star's new faces close a fan
    // The link: every neighbour of v0 or v1 but themselves, once.
    std::set<int> link;
    for (VertexHandle v : {v0, v1})
      for (auto w : mesh.vv_range(v))
        if (!moves(w)) link.insert(w.idx());
    EXPECT_EQ(std::set<int>(s.link_ids.begin(), s.link_ids.end()), link);
    EXPECT_EQ(s.link_ids.size(), link.size());
    // The border edges at v0 or v1, each once.
    std::size_t border = mesh.is_boundary(mesh.edge_handle(h)) ? std::size_t(-1) : 0;
    for (VertexHandle v : {v0, v1})
      for (auto e : mesh.ve_range(v)) border += mesh.is_boundary(e);
    EXPECT_EQ(s.geometry.border.size(), border);
    with_border += border > 0;
  }
  EXPECT_GT(stars, 100);
  EXPECT_GT(with_border, 20);  // the grid's rim and the hole's
}
