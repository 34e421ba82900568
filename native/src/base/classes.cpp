// Class tables: the ASPRS LAS and SUM Helsinki classes, and generated entries
// for ids a table does not name.
#include "semcollapse/classes.hpp"

#include <algorithm>
#include <cmath>

#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

constexpr int unknown_label = -1;

// Stepping the hue by the golden ratio keeps consecutive ids far apart on the
// colour wheel however many there are; the colour depends on the id alone.
std::array<std::uint8_t, 3> generated_colour(int id) {
  const double hue = id * 0.618033988749895 - std::floor(id * 0.618033988749895);
  const double saturation = 0.65, value = 0.95;
  const auto channel = [&](double n) {  // HSV to RGB, n = 5, 3, 1 for red, green, blue
    const double k = std::fmod(n + hue * 6, 6);
    const double c = value - value * saturation * std::clamp(std::min(k, 4 - k), 0.0, 1.0);
    return static_cast<std::uint8_t>(std::lround(255 * c));
  };
  return {channel(5), channel(3), channel(1)};
}

}  // namespace

ClassInfo ClassTable::lookup(int id) const {
  const auto found = classes_.find(id);
  if (found != classes_.end()) return found->second;
  if (id == unknown_label) return {"unknown", {128, 128, 128}};
  return {"class " + std::to_string(id), generated_colour(id)};
}

ClassTable ClassTable::asprs() {
  return ClassTable({{0, {"never classified", {200, 200, 200}}},
                     {1, {"unclassified", {160, 160, 160}}},
                     {2, {"ground", {170, 110, 60}}},
                     {3, {"low vegetation", {170, 230, 120}}},
                     {4, {"medium vegetation", {80, 190, 60}}},
                     {5, {"high vegetation", {20, 120, 30}}},
                     {6, {"building", {220, 60, 50}}},
                     {7, {"low point (noise)", {255, 0, 255}}},
                     {8, {"model key-point (reserved)", {255, 200, 0}}},
                     {9, {"water", {40, 110, 230}}},
                     {10, {"rail", {120, 70, 140}}},
                     {11, {"road surface", {90, 90, 90}}},
                     {12, {"overlap (reserved)", {255, 230, 150}}},
                     {13, {"wire guard (shield)", {240, 240, 0}}},
                     {14, {"wire conductor (phase)", {255, 150, 0}}},
                     {15, {"transmission tower", {140, 40, 40}}},
                     {16, {"wire-structure connector", {0, 200, 200}}},
                     {17, {"bridge deck", {150, 120, 200}}},
                     {18, {"high noise", {255, 100, 180}}}});
}

// The colours of the SUM dataset's own renderings.
ClassTable ClassTable::sum() {
  return ClassTable({{0, {"unclassified", {0, 0, 0}}},
                     {1, {"terrain", {170, 85, 0}}},
                     {2, {"high vegetation", {0, 255, 0}}},
                     {3, {"building", {255, 255, 0}}},
                     {4, {"water", {0, 255, 255}}},
                     {5, {"car", {255, 0, 255}}},
                     {6, {"boat", {0, 0, 153}}}});
}

ClassTable ClassTable::named(const std::string& name) {
  if (name == "asprs") return asprs();
  if (name == "sum") return sum();
  if (name == "generic") return ClassTable();
  throw InputError("unknown class table '" + name + "' (expected asprs, sum or generic)");
}

}  // namespace semcollapse
