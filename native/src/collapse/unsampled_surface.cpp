#include "collapse/unsampled_surface.hpp"

#include <algorithm>

#include "mesh/geometry.hpp"

namespace semcollapse {

void UnsampledSurface::build(const TriMesh& mesh, const DensityModel& model) {
  quadrics_.clear();
  if (!model.fitted()) return;
  quadrics_.resize(mesh.n_vertices());
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    auto corner = mesh.cfv_begin(f);
    const OpenMesh::VertexHandle u = *corner++, v = *corner++, w = *corner;
    const Vec3 a = to_eigen(mesh.point(u)), b = to_eigen(mesh.point(v)), c = to_eigen(mesh.point(w));
    const Vec3 normal = area_normal(a, b, c);
    const double length = normal.norm();
    const double lacking = model.mean() * 0.5 * length - model.expected(a, b, c);
    if (!(lacking > 0) || !(length > 0)) continue;
    const Vec3 n = normal / length;
    const double d = -n.dot(a), weight = lacking / 3;
    for (OpenMesh::VertexHandle x : {u, v, w}) {
      Quadric& q = quadrics_[x.idx()];
      q.a += weight * n * n.transpose();
      q.b += weight * d * n;
      q.c += weight * d * d;
    }
  }
}

double UnsampledSurface::change(int v0, const Vec3& p0, int v1, const Vec3& p1, const Vec3& x) const {
  if (quadrics_.empty()) return 0;
  const Quadric& q0 = quadrics_[v0];
  const Quadric& q1 = quadrics_[v1];
  return q0(x) + q1(x) - q0(p0) - q1(p1);
}

void UnsampledSurface::merge(int kept, int removed) {
  if (quadrics_.empty()) return;
  Quadric& q = quadrics_[kept];
  const Quadric& r = quadrics_[removed];
  q.a += r.a;
  q.b += r.b;
  q.c += r.c;
}

}  // namespace semcollapse
