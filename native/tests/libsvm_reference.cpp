// The reference for the project's linear solver (`solve_linear_svc`): libsvm's own
// `svm_train` on the same problem, which the solver must match bit for bit. Tests only.
#include "libsvm_reference.hpp"

#include <memory>
#include <mutex>

#include <libsvm/svm.h>

namespace semcollapse {
namespace {

// libsvm prints its progress through one process-wide hook.
void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function([](const char*) {}); });
}

struct ModelDeleter {
  void operator()(svm_model* model) const { svm_free_and_destroy_model(&model); }
};
using ModelPtr = std::unique_ptr<svm_model, ModelDeleter>;

}  // namespace

UnitPlane libsvm_linear_svc(const std::vector<Vec3>& x, const std::vector<char>& positive, double c, double eps) {
  silence_libsvm();
  const std::size_t l = x.size();
  std::vector<svm_node> nodes(4 * l);
  std::vector<svm_node*> rows(l);
  std::vector<double> targets(l);
  for (std::size_t i = 0; i < l; ++i) {
    svm_node* row = &nodes[4 * i];
    row[0] = {1, x[i].x()};
    row[1] = {2, x[i].y()};
    row[2] = {3, x[i].z()};
    row[3] = {-1, 0};
    rows[i] = row;
    targets[i] = positive[i] ? 1 : -1;
  }
  svm_problem problem{static_cast<int>(l), targets.data(), rows.data()};

  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = LINEAR;
  param.cache_size = 1;  // MB: the kernel is a 3-D dot product, cheaper to recompute than to cache
  param.eps = eps;
  param.C = c;
  param.shrinking = 1;
  if (svm_check_parameter(&problem, &param)) return {};

  ModelPtr model(svm_train(&problem, &param));  // references `nodes`: freed before them
  if (!model || model->nr_class != 2) return {};
  UnitPlane plane;
  for (int i = 0; i < model->l; ++i) {
    const svm_node* sv = model->SV[i];
    plane.w += model->sv_coef[0][i] * Vec3(sv[0].value, sv[1].value, sv[2].value);
  }
  plane.rho = model->rho[0];
  if (model->label[0] != 1) {  // libsvm's decision is positive for its first label
    plane.w = -plane.w;
    plane.rho = -plane.rho;
  }
  return plane;
}

}  // namespace semcollapse
