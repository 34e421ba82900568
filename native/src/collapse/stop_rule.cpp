#include "collapse/stop_rule.hpp"

#include <algorithm>

namespace semcollapse {

StopRule::StopRule(const Params& params, std::size_t input_faces, std::size_t edges, std::size_t faces)
    : params_(params),
      target_faces_(params.target_ratio * static_cast<double>(input_faces)),
      start_edges_(edges),
      start_faces_(faces) {}

const char* StopRule::reached(std::size_t edges, std::size_t faces) const {
  if (params_.target_edges > 0 && edges <= params_.target_edges) return "target edges";
  if (params_.target_ratio > 0 && static_cast<double>(faces) <= target_faces_) return "target ratio";
  return nullptr;
}

double StopRule::fraction(std::size_t edges, std::size_t faces) const {
  double fraction = 0;
  if (params_.target_edges > 0 && start_edges_ > params_.target_edges)
    fraction = std::max(fraction, double(start_edges_ - edges) / double(start_edges_ - params_.target_edges));
  if (params_.target_ratio > 0 && start_faces_ > target_faces_)
    fraction = std::max(fraction, (double(start_faces_) - faces) / (double(start_faces_) - target_faces_));
  return std::min(1.0, fraction);
}

}  // namespace semcollapse
