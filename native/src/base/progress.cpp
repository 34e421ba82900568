#include "semcollapse/progress.hpp"

namespace semcollapse {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::Idle: return "idle";
    case Phase::Association: return "association";
    case Phase::Division: return "division";
    case Phase::Costs: return "costs";
    case Phase::Collapse: return "collapse";
    case Phase::Labeling: return "labeling";
    case Phase::Done: return "done";
  }
  return "unknown";
}

}  // namespace semcollapse
