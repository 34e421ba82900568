// When the collapse loop stops: the first of target_edges, target_ratio and
// max_cost reached (or no legal collapse left), and how far along it is.
#pragma once

#include <cstddef>

#include "semcollapse/params.hpp"

namespace semcollapse {

class StopRule {
 public:
  /// `input_faces`: what target_ratio refers to; edges and faces: the mesh's at the start.
  StopRule(const Params& params, std::size_t input_faces, std::size_t edges, std::size_t faces);

  /// The reason to stop before the next collapse at this size, or nullptr.
  const char* reached(std::size_t edges, std::size_t faces) const;
  /// The cheapest collapse costs more than max_cost.
  bool too_costly(double cost) const { return cost > params_.max_cost; }
  /// Share of the way to the nearest size target, in [0, 1].
  double fraction(std::size_t edges, std::size_t faces) const;

 private:
  const Params& params_;
  double target_faces_;
  std::size_t start_edges_, start_faces_;
};

}  // namespace semcollapse
