// libsvm's C-SVC solver for a linear kernel on 3-D points, without its kernel machinery.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// The decision w.x - rho > 0 for the positive side; w = 0 on failure.
struct UnitPlane {
  Vec3 w = Vec3::Zero();
  double rho = 0;
};

/// What `svm_train` of libsvm 3.24 returns for a C-SVC with a linear kernel, shrinking on,
/// cost `c` and tolerance `eps`, given the points `x` in this order with the sides `positive`,
/// bit for bit: the same working-set selection, Q entries rounded to float as libsvm's kernel
/// cache stores them, the same shrinking and gradient reconstruction, stopping rule and bias,
/// and w summed over the support vectors in libsvm's order (positives first). libsvm's generic
/// machinery (sparse nodes, a kernel called through a member pointer, the LRU column cache,
/// about thirty allocations a fit) costs more than the arithmetic on the small problems the
/// label planes make (a median of 11-28 points); here Q is a dense matrix filled one column at a
/// time, as libsvm fills its cache. Both sides must be present (libsvm's two-class case).
/// Thread-safe: each thread keeps its own scratch.
UnitPlane solve_linear_svc(const std::vector<Vec3>& x, const std::vector<char>& positive, double c, double eps);

}  // namespace semcollapse
