// The placement a collapse takes: the proposal's position of least cost (eq. 13)
// among those that are legal.
#pragma once

#include "collapse/cost.hpp"
#include "collapse/legality.hpp"
#include "collapse/placement.hpp"
#include "collapse/star.hpp"

namespace semcollapse {

/// The chosen placement and its cost; legal false when none is legal.
struct Placed {
  bool legal = false;
  Vec3 position = Vec3::Zero();
  double cost = 0;
};

/// The legal position of least cost: the proposal's, or where it mislabels points
/// (not in the paper; `labeled`: the run follows labels) the cheaper of the endpoints and the
/// midpoint, and the geometric solution where the proposal has one. Nothing is legal when the
/// proposal's own position is not. `cost_scratch.chosen` then holds the star after the collapse
/// at that position.
Placed choose_placement(const Proposal& proposal, const Star& star, const Legality& legality,
                        const CollapseCost& cost, bool labeled, CostScratch& cost_scratch);

}  // namespace semcollapse
