#include "labels/rule.hpp"

#include <cmath>

#include "mesh/geometry.hpp"

namespace semcollapse {

int majority_label(const int* labels, std::size_t count) {
  int best = kNoLabel;
  std::size_t best_count = 0;
  // Few distinct labels per face: a quadratic count beats any map here.
  for (std::size_t i = 0; i < count; ++i) {
    const int l = labels[i];
    if (l == kUnlabeled || (best_count > 0 && l == best)) continue;
    std::size_t n = 0;
    for (std::size_t j = 0; j < count; ++j) n += labels[j] == l;
    if (n > best_count || (n == best_count && l < best)) best = l, best_count = n;
  }
  return best;
}

int LabelRule::label(const int* labels, std::size_t count, const Vec3& a, const Vec3& b, const Vec3& c,
                     double weight) const {
  const double expected = density_.expected(a, b, c);
  const double represented = static_cast<double>(count) * weight;
  if (count > 0 && represented >= min_occupancy_ * expected) return majority_label(labels, count);
  if (significant_shortfall(static_cast<std::size_t>(std::llround(represented)), expected)) return kUnknown;
  return count > 0 ? majority_label(labels, count) : kNoLabel;
}

bool LabelRule::significant_shortfall(std::size_t count, double expected) const {
  if (!density_.tests_chance()) return expected >= 1;
  // P(X <= count) for X ~ Poisson(expected), its terms in logarithms (a large face
  // expects thousands of points). count < expected here, so the terms grow with i
  // and (count + 1) x the last bounds the sum: most calls stop at that bound.
  const auto log_term = [&](std::size_t i) {
    return -expected + static_cast<double>(i) * std::log(expected) - std::lgamma(static_cast<double>(i) + 1);
  };
  if (std::log(static_cast<double>(count) + 1) + log_term(count) < std::log(kChance)) return true;
  double p = 0;
  for (std::size_t i = 0; i <= count; ++i) p += std::exp(log_term(i));
  return p < kChance;
}

double LabelRule::fill_length(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
                              bool relaxed) const {
  const double length = (p - q).norm();
  if (relaxed || !density_.unseen(a, b, c)) return length;
  return p.z() + q.z() >= 2 * (a.z() + b.z() + c.z()) / 3 ? length : -1;
}

int LabelRule::mislabeled(const int* labels, std::size_t count, int label) {
  int wrong = 0;
  for (std::size_t i = 0; i < count; ++i) wrong += labels[i] != label && labels[i] != kUnlabeled;
  return wrong;
}

void LengthVote::add(int label, double length) {
  if (label == kNoLabel || label == kUnknown) return;
  for (auto& [l, total] : votes_)
    if (l == label) {
      total += length;
      return;
    }
  votes_.emplace_back(label, length);
}

int LengthVote::winner() const {
  auto best = votes_.begin();
  for (auto it = votes_.begin(); it != votes_.end(); ++it)
    if (it->second > best->second || (it->second == best->second && it->first < best->first)) best = it;
  return best->first;
}

}  // namespace semcollapse
