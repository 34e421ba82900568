#include "planes/svm.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace semcollapse {
namespace {

// Points in the unit frame the solver sees: centred at their mean, scaled by their RMS radius.
struct Frame {
  Vec3 centre = Vec3::Zero();
  double scale = 0;
  Vec3 to_local(const Vec3& x) const { return (x - centre) / scale; }
};

Frame unit_frame(const std::vector<Vec3>& points) {
  Frame frame;
  for (const Vec3& p : points) frame.centre += p;
  frame.centre /= static_cast<double>(points.size());
  double sum_sq = 0;
  for (const Vec3& p : points) sum_sq += (p - frame.centre).squaredNorm();
  frame.scale = std::sqrt(sum_sq / static_cast<double>(points.size()));
  return frame;
}

// libsvm's work grows about as n^2 and, on labels that are not separable, with C.
// Callers pass 10-300 points; a larger set is thinned to this many, evenly and
// deterministically within each side, in proportion but keeping at least a tenth
// of the training set (or all) for the smaller side.
constexpr std::size_t kMaxTrainingPoints = 300;

void take_evenly(const std::vector<std::size_t>& from, std::size_t count, std::vector<std::size_t>& out) {
  for (std::size_t i = 0; i < count; ++i) out.push_back(from[i * from.size() / count]);
}

std::vector<std::size_t> training_indices(const std::vector<char>& positive) {
  std::vector<std::size_t> sides[2];
  for (std::size_t i = 0; i < positive.size(); ++i) sides[positive[i] != 0].push_back(i);
  const std::size_t minor = sides[0].size() < sides[1].size() ? 0 : 1;
  const std::size_t proportional = kMaxTrainingPoints * sides[minor].size() / positive.size();
  const std::size_t minor_count = std::min(sides[minor].size(), std::max(proportional, kMaxTrainingPoints / 10));
  const std::size_t major_count = std::min(sides[1 - minor].size(), kMaxTrainingPoints - minor_count);
  std::vector<std::size_t> indices;
  indices.reserve(minor_count + major_count);
  take_evenly(sides[minor], minor_count, indices);
  take_evenly(sides[1 - minor], major_count, indices);
  return indices;
}

// C applies in the unit frame, so that a plane does not depend on the mesh's unit,
// and is capped there: a larger C barely turns the plane but slows libsvm down and
// tilts the plane out of the surface (figures: docs/measurements.md, "SVM").
constexpr double kMaxUnitFrameC = 100;

constexpr double kEps = 1e-3;  // libsvm's default stopping tolerance

}  // namespace

PlaneFit fit_separating_plane(const std::vector<Vec3>& points, const std::vector<char>& positive, double c) {
  if (points.size() != positive.size())
    throw std::invalid_argument("fit_separating_plane: one flag per point expected");
  PlaneFit fit;
  const auto n_positive = std::count_if(positive.begin(), positive.end(), [](char p) { return p != 0; });
  if (n_positive == 0 || n_positive == static_cast<long>(points.size())) return fit;
  const Frame frame = unit_frame(points);
  if (!(frame.scale > 0)) return fit;

  const std::vector<std::size_t> indices = training_indices(positive);
  std::vector<Vec3> x(indices.size());
  std::vector<char> sides(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    x[i] = frame.to_local(points[indices[i]]);
    sides[i] = positive[indices[i]];
  }
  const UnitPlane unit = solve_linear_svc(x, sides, std::min(c, kMaxUnitFrameC), kEps);
  const double w_norm = unit.w.norm();
  if (!(w_norm > 0)) return fit;

  // w.(x - centre)/scale - rho > 0  <=>  n.x - (n.centre + rho*scale/|w|) > 0
  fit.plane.normal = unit.w / w_norm;
  fit.plane.offset = fit.plane.normal.dot(frame.centre) + unit.rho * frame.scale / w_norm;
  fit.valid = true;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if ((fit.plane.signed_distance(points[i]) > 0) != (positive[i] != 0)) ++wrong;
  fit.error_fraction = static_cast<double>(wrong) / static_cast<double>(points.size());
  return fit;
}

std::size_t PlaneFitCache::KeyHash::operator()(const Key& key) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the ids
  for (std::uint32_t id : key) h = (h ^ id) * 1099511628211ull;
  return static_cast<std::size_t>(h);
}

bool PlaneFitCache::find(const Key& key, PlaneFit& fit) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = fits_.find(key);
  if (it == fits_.end()) return false;
  fit = it->second;
  return true;
}

void PlaneFitCache::insert(const Key& key, const PlaneFit& fit) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t bytes = kEntryBytes + key.size() * sizeof(Key::value_type);
  if (bytes_ + bytes > kMaxBytes) {
    fits_.clear();
    bytes_ = 0;
  }
  if (fits_.emplace(key, fit).second) bytes_ += bytes;
}

}  // namespace semcollapse
