// The input surface where the point cloud does not sample it (not in the paper;
// Params::unsampled_surface).
//
// C_g sums squared distances over the points, an estimate of the density times
// the integral of the squared distance over the surface. Airborne clouds hardly
// sample walls (on the generated cities about 0.4 % of the ground's points per
// m2): there C_g sees nothing, a collapse that tilts a wall or slides its foot
// along the ground costs only its placement residual (delta C_p), and the
// semantic costs buy such collapses cheaply. So the points a face lacks, the
// mesh's density times its area less what the fitted density model expects of
// it, stand on its plane instead: a third of them at each corner, as plane
// quadrics (Garland and Heckbert), summed when two vertices become one. A
// collapse adds to C_g the change of the quadric error of its two vertices.
// Where the density model is not fitted (a uniform cloud, `--occupancy paper`)
// no face lacks points and C_g is the paper's.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "labels/density.hpp"
#include "semcollapse/mesh.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

class UnsampledSurface {
 public:
  /// The quadrics of the live faces of `mesh` (the input surface, divided or
  /// not) for `model`; none unless the model is fitted.
  void build(const TriMesh& mesh, const DensityModel& model);
  /// No face lacks points: every change is 0.
  bool empty() const { return quadrics_.empty(); }
  /// The change of the quadric error (points times squared distance) when the
  /// vertices v0 at p0 and v1 at p1 become one vertex at x.
  double change(int v0, const Vec3& p0, int v1, const Vec3& p1, const Vec3& x) const;
  /// After the collapse of `removed` into `kept`.
  void merge(int kept, int removed);

 private:
  /// Sum of weight x (n . x + d)^2: x^T a x + 2 b . x + c.
  struct Quadric {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Vec3 b = Vec3::Zero();
    double c = 0;
    double operator()(const Vec3& x) const { return x.dot(a * x) + 2 * b.dot(x) + c; }
  };
  std::vector<Quadric> quadrics_;  ///< per vertex id
};

}  // namespace semcollapse
