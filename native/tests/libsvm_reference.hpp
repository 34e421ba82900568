// libsvm's own C-SVC, the reference the project's linear solver is tested against.
#pragma once

#include <vector>

#include "planes/linear_svc.hpp"

namespace semcollapse {

/// libsvm's `svm_train` on the problem `solve_linear_svc` solves (C-SVC, linear kernel,
/// shrinking, a 1 MB kernel cache); w = 0 where libsvm refuses it or finds one class.
UnitPlane libsvm_linear_svc(const std::vector<Vec3>& x, const std::vector<char>& positive, double c, double eps);

}  // namespace semcollapse
