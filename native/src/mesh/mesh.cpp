#include "semcollapse/mesh.hpp"
#include "mesh/trimesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <OpenMesh/Core/System/omstream.hh>

#include "semcollapse/errors.hpp"

namespace semcollapse {

namespace {

void check_coordinates(const std::vector<Vec3>& points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw InputError(std::string(what) + " " + std::to_string(i) + " has a NaN or infinite coordinate");
    if (points[i].lpNorm<Eigen::Infinity>() > kMaxCoordinate) {
      char text[160];
      std::snprintf(text, sizeof text, "%s %zu has a coordinate beyond %g in magnitude (%g, %g, %g)", what, i,
                    kMaxCoordinate, points[i].x(), points[i].y(), points[i].z());
      throw InputError(text);
    }
  }
}

}  // namespace

TriMesh to_trimesh(const Mesh& mesh, std::vector<int>* input_vertex) {
  validate(mesh);
  // OpenMesh reports a refused face on its own error stream, before the one-line
  // InputError below says it: keep its streams quiet (once, before the first face).
  static const bool quiet = [] {
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
    return true;
  }();
  (void)quiet;
  TriMesh tri;
  std::vector<TriMesh::VertexHandle> handle(mesh.vertices.size());
  if (input_vertex) input_vertex->clear();
  for (const Face& f : mesh.faces)
    for (int v : f)
      if (!handle[v].is_valid()) {
        handle[v] = tri.add_vertex(to_openmesh(mesh.vertices[v]));
        if (input_vertex) input_vertex->push_back(v);
      }
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Face& f = mesh.faces[i];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
      throw InputError("face " + std::to_string(i) + " repeats a vertex");
    if (!tri.add_face(handle[f[0]], handle[f[1]], handle[f[2]]).is_valid())
      throw InputError("the mesh is not manifold at face " + std::to_string(i) +
                       " (an edge with more than two faces, or faces with opposite orientations)");
  }
  return tri;
}

Mesh to_mesh(const TriMesh& tri, std::vector<int>* face_map) {
  Mesh mesh;
  std::vector<int> index(tri.n_vertices(), -1);
  for (auto v : tri.vertices()) {
    if (tri.status(v).deleted()) continue;
    index[v.idx()] = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(to_eigen(tri.point(v)));
  }
  if (face_map) face_map->clear();
  for (auto f : tri.faces()) {
    if (tri.status(f).deleted()) continue;
    Face face;
    int k = 0;
    for (auto v : tri.fv_range(f)) face[k++] = index[v.idx()];
    mesh.faces.push_back(face);
    if (face_map) face_map->push_back(f.idx());
  }
  return mesh;
}

void validate(const Mesh& mesh) {
  if (mesh.vertices.empty() || mesh.faces.empty()) throw InputError("the mesh is empty (no faces)");
  check_coordinates(mesh.vertices, "mesh vertex");
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
    for (int v : mesh.faces[i])
      if (v < 0 || v >= n)
        throw InputError("face " + std::to_string(i) + " refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(n));
  for (const std::size_t size : {mesh.face_labels.size(), mesh.face_instances.size(),
                                 mesh.face_label_share.size(), mesh.face_point_counts.size()})
    if (size != 0 && size != mesh.faces.size())
      throw InputError("the mesh has " + std::to_string(size) + " face values for " +
                       std::to_string(mesh.faces.size()) + " faces");
}

void validate(const PointCloud& cloud) {
  if (cloud.points.empty()) throw InputError("the point cloud is empty");
  check_coordinates(cloud.points, "point");
  if (cloud.labels.size() != cloud.points.size())
    throw InputError("the point cloud has " + std::to_string(cloud.labels.size()) + " labels for " +
                     std::to_string(cloud.points.size()) + " points");
  if (!cloud.instances.empty() && cloud.instances.size() != cloud.points.size())
    throw InputError("the point cloud has " + std::to_string(cloud.instances.size()) + " instance ids for " +
                     std::to_string(cloud.points.size()) + " points");
}

void check_some_labeled(const PointCloud& cloud, int unknown_label) {
  if (std::all_of(cloud.labels.begin(), cloud.labels.end(), [&](int l) { return l == unknown_label; }))
    throw InputError("every point has label " + std::to_string(unknown_label) +
                     ", the unknown label: no point is labeled (--unknown-label, unknown_label, names the "
                     "label of unlabeled points)");
}

BoundingBox bounding_box(const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  for (const Face& f : mesh.faces)
    for (const int v : f) {
      box.lo = box.lo.cwiseMin(mesh.vertices[v]);
      box.hi = box.hi.cwiseMax(mesh.vertices[v]);
    }
  return box;
}

void translate(std::vector<Vec3>& points, const Vec3& offset) {
  for (Vec3& p : points) p += offset;
}

}  // namespace semcollapse
