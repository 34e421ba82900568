// The solver below follows libsvm 3.24's svm.cpp (Solver and the C-SVC parts of svm_train),
// under libsvm's licence:
//
// Copyright (c) 2000-2019 Chih-Chung Chang and Chih-Jen Lin
// All rights reserved.
//
// Redistribution and use in source and binary forms, with or without
// modification, are permitted provided that the following conditions
// are met:
//
// 1. Redistributions of source code must retain the above copyright
// notice, this list of conditions and the following disclaimer.
//
// 2. Redistributions in binary form must reproduce the above copyright
// notice, this list of conditions and the following disclaimer in the
// documentation and/or other materials provided with the distribution.
//
// 3. Neither name of copyright holders nor the names of its contributors
// may be used to endorse or promote products derived from this software
// without specific prior written permission.
//
// THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
// ``AS IS'' AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
// LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR
// A PARTICULAR PURPOSE ARE DISCLAIMED.  IN NO EVENT SHALL THE REGENTS OR
// CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL,
// EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO,
// PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR
// PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF
// LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING
// NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE OF THIS
// SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE.

#include "planes/linear_svc.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>
#include <utility>

namespace semcollapse {
namespace {

constexpr double kInf = HUGE_VAL;
constexpr double kTau = 1e-12;  // libsvm's TAU: the curvature taken for a pair whose own is not positive

// libsvm's min and max: on equal operands they return the second (std::min the first), which
// decides the sign of a zero.
double libsvm_min(double x, double y) { return (x < y) ? x : y; }
double libsvm_max(double x, double y) { return (x > y) ? x : y; }

// libsvm's Kernel::dot on three dense features: the sum from zero, in feature order.
double dot(const Vec3& a, const Vec3& b) {
  double sum = 0;
  sum += a.x() * b.x();
  sum += a.y() * b.y();
  sum += a.z() * b.z();
  return sum;
}

// libsvm's Solver (Solver::Solve and the members it calls, svm.cpp of libsvm 3.24) for a C-SVC:
// p = -1, Cp = Cn = C, alpha starting at 0. Names and statements follow libsvm's so that the two
// read side by side, and every expression keeps libsvm's operand order and types (float Q
// entries, double gradients), so that each rounding is the same. SVC_Q's column cache becomes
// a dense l x l matrix whose column i is filled, whole, the first time it is asked for; libsvm
// fills a column up to the active size asked for and extends it later, which computes the same
// values. Swapping two indices (shrinking) swaps their rows and columns, as libsvm's cache
// swaps the entries of its cached columns (or drops a column, to be recomputed alike).
class Solver {
 public:
  UnitPlane solve(const std::vector<Vec3>& points, const std::vector<char>& positive, double c, double eps);

 private:
  enum Status : char { LOWER_BOUND, UPPER_BOUND, FREE };

  void update_alpha_status(int i) {
    if (alpha[i] >= C)
      alpha_status[i] = UPPER_BOUND;
    else if (alpha[i] <= 0)
      alpha_status[i] = LOWER_BOUND;
    else
      alpha_status[i] = FREE;
  }
  bool is_upper_bound(int i) const { return alpha_status[i] == UPPER_BOUND; }
  bool is_lower_bound(int i) const { return alpha_status[i] == LOWER_BOUND; }
  bool is_free(int i) const { return alpha_status[i] == FREE; }

  // SVC_Q::get_Q: column i, y_i y_j K(x_i, x_j) rounded to float.
  const float* get_Q(int i) {
    float* column = &Q[static_cast<std::size_t>(i) * l];
    if (!filled[i]) {
      for (int j = 0; j < l; ++j) column[j] = static_cast<float>(y[i] * y[j] * dot(x[i], x[j]));
      filled[i] = 1;
    }
    return column;
  }

  void swap_index(int i, int j);
  void reconstruct_gradient();
  bool select_working_set(int& out_i, int& out_j);  // true when already optimal (libsvm's 1)
  bool be_shrunk(int i, double Gmax1, double Gmax2) const;
  void do_shrinking();
  double calculate_rho() const;
  void take_step(int i, int j);

  int l = 0, active_size = 0;
  double C = 0, eps = 0;
  bool unshrink = false;
  std::vector<Vec3> x;  // in the solver's order (swapped by shrinking)
  std::vector<signed char> y;
  std::vector<double> QD, G, G_bar, alpha;
  std::vector<char> alpha_status;
  std::vector<int> active_set;
  std::vector<float> Q;      // column i at i * l
  std::vector<char> filled;  // column i computed
  // The problem in libsvm's order, positives first, kept for the solution.
  std::vector<Vec3> grouped_x;
  std::vector<signed char> grouped_y;
  std::vector<double> grouped_alpha;
};

void Solver::swap_index(int i, int j) {
  if (i == j) return;
  const std::size_t n = static_cast<std::size_t>(l);
  std::swap_ranges(Q.begin() + i * n, Q.begin() + (i + 1) * n, Q.begin() + j * n);
  for (std::size_t r = 0; r < n; ++r) std::swap(Q[r * n + i], Q[r * n + j]);
  std::swap(filled[i], filled[j]);
  std::swap(x[i], x[j]);
  std::swap(QD[i], QD[j]);
  std::swap(y[i], y[j]);
  std::swap(G[i], G[j]);
  std::swap(alpha_status[i], alpha_status[j]);
  std::swap(alpha[i], alpha[j]);
  std::swap(active_set[i], active_set[j]);
  std::swap(G_bar[i], G_bar[j]);
}

void Solver::reconstruct_gradient() {
  if (active_size == l) return;
  int nr_free = 0;
  for (int j = active_size; j < l; j++) G[j] = G_bar[j] + -1.0;  // + p[j]
  for (int j = 0; j < active_size; j++)
    if (is_free(j)) nr_free++;
  if (nr_free * l > 2 * active_size * (l - active_size)) {
    for (int i = active_size; i < l; i++) {
      const float* Q_i = get_Q(i);
      for (int j = 0; j < active_size; j++)
        if (is_free(j)) G[i] += alpha[j] * Q_i[j];
    }
  } else {
    for (int i = 0; i < active_size; i++)
      if (is_free(i)) {
        const float* Q_i = get_Q(i);
        const double alpha_i = alpha[i];
        for (int j = active_size; j < l; j++) G[j] += alpha_i * Q_i[j];
      }
  }
}

bool Solver::select_working_set(int& out_i, int& out_j) {
  double Gmax = -kInf;
  double Gmax2 = -kInf;
  int Gmax_idx = -1;
  int Gmin_idx = -1;
  double obj_diff_min = kInf;
  for (int t = 0; t < active_size; t++)
    if (y[t] == +1) {
      if (!is_upper_bound(t))
        if (-G[t] >= Gmax) {
          Gmax = -G[t];
          Gmax_idx = t;
        }
    } else {
      if (!is_lower_bound(t))
        if (G[t] >= Gmax) {
          Gmax = G[t];
          Gmax_idx = t;
        }
    }
  const int i = Gmax_idx;
  const float* Q_i = i != -1 ? get_Q(i) : nullptr;  // not read when i = -1: Gmax is -inf
  for (int j = 0; j < active_size; j++) {
    if (y[j] == +1) {
      if (!is_lower_bound(j)) {
        const double grad_diff = Gmax + G[j];
        if (G[j] >= Gmax2) Gmax2 = G[j];
        if (grad_diff > 0) {
          double obj_diff;
          const double quad_coef = QD[i] + QD[j] - 2.0 * y[i] * Q_i[j];
          if (quad_coef > 0)
            obj_diff = -(grad_diff * grad_diff) / quad_coef;
          else
            obj_diff = -(grad_diff * grad_diff) / kTau;
          if (obj_diff <= obj_diff_min) {
            Gmin_idx = j;
            obj_diff_min = obj_diff;
          }
        }
      }
    } else {
      if (!is_upper_bound(j)) {
        const double grad_diff = Gmax - G[j];
        if (-G[j] >= Gmax2) Gmax2 = -G[j];
        if (grad_diff > 0) {
          double obj_diff;
          const double quad_coef = QD[i] + QD[j] + 2.0 * y[i] * Q_i[j];
          if (quad_coef > 0)
            obj_diff = -(grad_diff * grad_diff) / quad_coef;
          else
            obj_diff = -(grad_diff * grad_diff) / kTau;
          if (obj_diff <= obj_diff_min) {
            Gmin_idx = j;
            obj_diff_min = obj_diff;
          }
        }
      }
    }
  }
  if (Gmax + Gmax2 < eps || Gmin_idx == -1) return true;
  out_i = Gmax_idx;
  out_j = Gmin_idx;
  return false;
}

bool Solver::be_shrunk(int i, double Gmax1, double Gmax2) const {
  if (is_upper_bound(i)) {
    if (y[i] == +1)
      return (-G[i] > Gmax1);
    else
      return (-G[i] > Gmax2);
  } else if (is_lower_bound(i)) {
    if (y[i] == +1)
      return (G[i] > Gmax2);
    else
      return (G[i] > Gmax1);
  } else
    return (false);
}

void Solver::do_shrinking() {
  double Gmax1 = -kInf;  // max { -y_i * grad(f)_i | i in I_up(alpha) }
  double Gmax2 = -kInf;  // max { y_i * grad(f)_i | i in I_low(alpha) }
  for (int i = 0; i < active_size; i++) {
    if (y[i] == +1) {
      if (!is_upper_bound(i)) {
        if (-G[i] >= Gmax1) Gmax1 = -G[i];
      }
      if (!is_lower_bound(i)) {
        if (G[i] >= Gmax2) Gmax2 = G[i];
      }
    } else {
      if (!is_upper_bound(i)) {
        if (-G[i] >= Gmax2) Gmax2 = -G[i];
      }
      if (!is_lower_bound(i)) {
        if (G[i] >= Gmax1) Gmax1 = G[i];
      }
    }
  }
  if (unshrink == false && Gmax1 + Gmax2 <= eps * 10) {
    unshrink = true;
    reconstruct_gradient();
    active_size = l;
  }
  for (int i = 0; i < active_size; i++)
    if (be_shrunk(i, Gmax1, Gmax2)) {
      active_size--;
      while (active_size > i) {
        if (!be_shrunk(active_size, Gmax1, Gmax2)) {
          swap_index(i, active_size);
          break;
        }
        active_size--;
      }
    }
}

double Solver::calculate_rho() const {
  double r;
  int nr_free = 0;
  double ub = kInf, lb = -kInf, sum_free = 0;
  for (int i = 0; i < active_size; i++) {
    const double yG = y[i] * G[i];
    if (is_upper_bound(i)) {
      if (y[i] == -1)
        ub = libsvm_min(ub, yG);
      else
        lb = libsvm_max(lb, yG);
    } else if (is_lower_bound(i)) {
      if (y[i] == +1)
        ub = libsvm_min(ub, yG);
      else
        lb = libsvm_max(lb, yG);
    } else {
      ++nr_free;
      sum_free += yG;
    }
  }
  if (nr_free > 0)
    r = sum_free / nr_free;
  else
    r = (ub + lb) / 2;
  return r;
}

// One iteration of Solver::Solve after the working set: the pair's update within the box,
// then the gradient and G_bar.
void Solver::take_step(int i, int j) {
  const float* Q_i = get_Q(i);
  const float* Q_j = get_Q(j);
  const double C_i = C;
  const double C_j = C;
  const double old_alpha_i = alpha[i];
  const double old_alpha_j = alpha[j];
  if (y[i] != y[j]) {
    double quad_coef = QD[i] + QD[j] + 2 * Q_i[j];
    if (quad_coef <= 0) quad_coef = kTau;
    const double delta = (-G[i] - G[j]) / quad_coef;
    const double diff = alpha[i] - alpha[j];
    alpha[i] += delta;
    alpha[j] += delta;
    if (diff > 0) {
      if (alpha[j] < 0) {
        alpha[j] = 0;
        alpha[i] = diff;
      }
    } else {
      if (alpha[i] < 0) {
        alpha[i] = 0;
        alpha[j] = -diff;
      }
    }
    if (diff > C_i - C_j) {
      if (alpha[i] > C_i) {
        alpha[i] = C_i;
        alpha[j] = C_i - diff;
      }
    } else {
      if (alpha[j] > C_j) {
        alpha[j] = C_j;
        alpha[i] = C_j + diff;
      }
    }
  } else {
    double quad_coef = QD[i] + QD[j] - 2 * Q_i[j];
    if (quad_coef <= 0) quad_coef = kTau;
    const double delta = (G[i] - G[j]) / quad_coef;
    const double sum = alpha[i] + alpha[j];
    alpha[i] -= delta;
    alpha[j] += delta;
    if (sum > C_i) {
      if (alpha[i] > C_i) {
        alpha[i] = C_i;
        alpha[j] = sum - C_i;
      }
    } else {
      if (alpha[j] < 0) {
        alpha[j] = 0;
        alpha[i] = sum;
      }
    }
    if (sum > C_j) {
      if (alpha[j] > C_j) {
        alpha[j] = C_j;
        alpha[i] = sum - C_j;
      }
    } else {
      if (alpha[i] < 0) {
        alpha[i] = 0;
        alpha[j] = sum;
      }
    }
  }

  const double delta_alpha_i = alpha[i] - old_alpha_i;
  const double delta_alpha_j = alpha[j] - old_alpha_j;
  for (int k = 0; k < active_size; k++) G[k] += Q_i[k] * delta_alpha_i + Q_j[k] * delta_alpha_j;

  const bool ui = is_upper_bound(i);
  const bool uj = is_upper_bound(j);
  update_alpha_status(i);
  update_alpha_status(j);
  if (ui != is_upper_bound(i)) {
    if (ui)
      for (int k = 0; k < l; k++) G_bar[k] -= C_i * Q_i[k];
    else
      for (int k = 0; k < l; k++) G_bar[k] += C_i * Q_i[k];
  }
  if (uj != is_upper_bound(j)) {
    if (uj)
      for (int k = 0; k < l; k++) G_bar[k] -= C_j * Q_j[k];
    else
      for (int k = 0; k < l; k++) G_bar[k] += C_j * Q_j[k];
  }
}

UnitPlane Solver::solve(const std::vector<Vec3>& points, const std::vector<char>& positive, double c, double eps_) {
  // svm_group_classes: the classes in order of appearance, except that +1 goes first when
  // the labels are -1 and +1; each class's points keep their order.
  grouped_x.clear();
  grouped_y.clear();
  for (const bool side : {true, false})
    for (std::size_t k = 0; k < points.size(); ++k)
      if ((positive[k] != 0) == side) {
        grouped_x.push_back(points[k]);
        grouped_y.push_back(side ? +1 : -1);
      }
  l = static_cast<int>(grouped_x.size());
  C = c;
  eps = eps_;
  unshrink = false;
  x = grouped_x;
  y = grouped_y;
  QD.resize(l);
  for (int i = 0; i < l; i++) QD[i] = dot(x[i], x[i]);
  Q.resize(static_cast<std::size_t>(l) * l);
  filled.assign(l, 0);
  alpha.assign(l, 0.0);
  alpha_status.resize(l);
  for (int i = 0; i < l; i++) update_alpha_status(i);
  active_set.resize(l);
  std::iota(active_set.begin(), active_set.end(), 0);
  active_size = l;
  // The gradient at alpha = 0 is p; no alpha is off its lower bound yet.
  G.assign(l, -1.0);
  G_bar.assign(l, 0.0);

  int iter = 0;
  const int max_iter = std::max(10000000, l > INT_MAX / 100 ? INT_MAX : 100 * l);
  int counter = std::min(l, 1000) + 1;
  while (iter < max_iter) {
    if (--counter == 0) {
      counter = std::min(l, 1000);
      do_shrinking();
    }
    int i, j;
    if (select_working_set(i, j)) {
      reconstruct_gradient();
      active_size = l;
      if (select_working_set(i, j))
        break;
      else
        counter = 1;  // do shrinking next iteration
    }
    ++iter;
    take_step(i, j);
  }
  if (iter >= max_iter && active_size < l) {
    reconstruct_gradient();
    active_size = l;
  }

  UnitPlane plane;
  plane.rho = calculate_rho();
  grouped_alpha.resize(l);
  for (int i = 0; i < l; i++) grouped_alpha[active_set[i]] = alpha[i];
  // solve_c_svc's alpha * y are svm_train's sv_coef; w sums them over the support vectors
  // (non-zero coefficients) in the grouped order, as a caller of libsvm sums model->SV.
  for (int k = 0; k < l; k++) {
    const double coef = grouped_alpha[k] * grouped_y[k];
    if (std::fabs(coef) > 0) plane.w += coef * grouped_x[k];
  }
  return plane;
}

}  // namespace

UnitPlane solve_linear_svc(const std::vector<Vec3>& x, const std::vector<char>& positive, double c, double eps) {
  const auto n_positive = std::count_if(positive.begin(), positive.end(), [](char p) { return p != 0; });
  // libsvm's svm_check_parameter refuses these; one class gives no decision to take.
  if (x.size() != positive.size() || !(c > 0) || !(eps > 0) || n_positive == 0 ||
      n_positive == static_cast<long>(x.size()))
    return {};
  thread_local Solver solver;
  return solver.solve(x, positive, c, eps);
}

}  // namespace semcollapse
