#include "collapse/choice.hpp"

namespace semcollapse {

Placed choose_placement(const Proposal& p, const Star& star, const Legality& legality, const CollapseCost& cost,
                        bool labeled, CostScratch& cs) {
  Placed placed;
  placed.position = p.position;
  if (!legality.placement_ok(placed.position, star)) return placed;
  placed.legal = true;
  cost.start(star, cs);
  placed.cost = cost.cost(placed.position, p.system, star, cs);
  cs.keep();
  const auto try_position = [&](const Vec3& x) {
    if (!legality.placement_ok(x, star)) return;
    const double c = cost.cost(x, p.system, star, cs);
    if (c < placed.cost) placed.cost = c, placed.position = x, cs.keep();
  };
  // A label corner a single plane misses, a direct search gone astray: the
  // endpoints and the midpoint may mislabel fewer points.
  if (labeled && !p.fixed && cs.mislabel_change > 0)
    for (const Vec3& x : {star.geometry.v0, star.geometry.v1, Vec3(0.5 * (star.geometry.v0 + star.geometry.v1))})
      try_position(x);
  if (p.geometric) try_position(p.geometric_system.solve());
  return placed;
}

}  // namespace semcollapse
