// The OpenMesh half-edge form the algorithm edits, and its conversions from and
// to the indexed Mesh.
#pragma once

#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

inline Vec3 to_eigen(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
inline OpenMesh::Vec3d to_openmesh(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// Builds the half-edge mesh. Unreferenced vertices are dropped; a face that
/// would make the mesh non-manifold or that repeats a vertex throws InputError.
/// `input_vertex`, when given, receives for each TriMesh vertex its index in `mesh`.
TriMesh to_trimesh(const Mesh& mesh, std::vector<int>* input_vertex = nullptr);

/// Compact indexed copy of the live (not deleted) elements.
/// `face_map`, when given, receives for each output face its TriMesh face index.
Mesh to_mesh(const TriMesh& mesh, std::vector<int>* face_map = nullptr);

}  // namespace semcollapse
