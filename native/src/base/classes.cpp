// Class tables: the standard tables (base/classes.def), and generated entries for ids
// a table does not name. Reading a table from JSON is the I/O layer's (io/class_table.cpp).
#include "semcollapse/classes.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <sstream>
#include <string_view>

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

struct Row {
  std::string_view table;
  int id;
  const char* name;
  std::array<std::uint8_t, 3> rgb;
  bool noise;
};

constexpr Row kRows[] = {
#define SEMCOLLAPSE_CLASS(table, id, name, r, g, b, noise) {#table, id, name, {r, g, b}, noise},
#include "base/classes.def"
#undef SEMCOLLAPSE_CLASS
};

ClassTable standard(std::string_view table) {
  std::map<int, ClassInfo> classes;
  for (const Row& row : kRows)
    if (row.table == table) classes.emplace(row.id, ClassInfo{row.name, row.rgb, {}, row.noise});
  return ClassTable(std::move(classes));
}

}  // namespace

const std::vector<StandardClassTable>& standard_class_tables() {
  static const std::vector<StandardClassTable> tables = {
      {"asprs", "ASPRS", "ASPRS LAS 1.4 standard classes (2 ground, 6 building, ...)"},
      {"sum", "SUM", "SUM Helsinki semantic urban mesh classes"},
      {"generic", "Generic", "Generated names and colours"}};
  return tables;
}

ClassInfo ClassTable::lookup(int id) const {
  const auto found = classes_.find(id);
  if (found != classes_.end()) return found->second;
  if (id == unknown_label) return {"unknown", {128, 128, 128}};
  return {"class " + std::to_string(id), generated_colour(id)};
}

namespace {

/// A name as find() compares it: lower case, without '_', '-' and spaces.
std::string folded(const std::string& name) {
  std::string out;
  for (const unsigned char c : name)
    if (c != '_' && c != '-' && c != ' ') out += static_cast<char>(std::tolower(c));
  return out;
}

}  // namespace

std::optional<int> ClassTable::find(const std::string& name) const {
  for (const auto& [id, info] : classes_)
    if (info.name == name) return id;
  const std::string key = folded(name);
  if (key.empty()) return std::nullopt;
  for (const auto& [id, info] : classes_)
    if (folded(info.name) == key) return id;
  for (const auto& [id, info] : classes_)
    for (const std::string& material : info.materials)
      if (folded(material) == key) return id;
  return std::nullopt;
}

int ClassTable::add(const std::string& name) {
  const int top = std::max(0, classes_.empty() ? 0 : classes_.rbegin()->first);
  if (top == INT_MAX) throw InputError("class '" + name + "': the table has no id left above " + std::to_string(top));
  const int id = top + 1;
  classes_.emplace(id, ClassInfo{name, generated_colour(id)});
  return id;
}

std::vector<int> ClassTable::noise_labels() const {
  std::vector<int> labels;
  for (const auto& [id, info] : classes_)
    if (info.noise) labels.push_back(id);
  return labels;
}

ClassMap ClassTable::class_map() const {
  ClassMap map;
  for (const auto& [id, info] : classes_)
    if (info.merge_into) map.emplace(id, *info.merge_into);
  return map;
}

bool ClassTable::insert(int id, ClassInfo info) { return classes_.emplace(id, std::move(info)).second; }

ClassTable ClassTable::asprs() { return standard("asprs"); }

ClassTable ClassTable::sum() { return standard("sum"); }

ClassTable ClassTable::named(const std::string& name) {
  if (name == "asprs") return asprs();
  if (name == "sum") return sum();
  if (name == "generic") return ClassTable();
  throw InputError("unknown class table '" + name + "' (expected asprs, sum, generic or a .json file)");
}

namespace {

/// The integer `text` is, all of it; InputError naming `map` otherwise.
int class_label(const std::string& text, const std::string& map) {
  std::size_t used = 0;
  int label = 0;
  try {
    label = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError("class map '" + map + "': '" + text + "' is not a label (expected A,B,...=C, several joined by ';')");
  return label;
}

}  // namespace

ClassMap parse_class_map(const std::string& text) {
  ClassMap map;
  std::stringstream merges(text);
  for (std::string merge; std::getline(merges, merge, ';');) {
    const std::size_t equals = merge.find('=');
    if (equals == std::string::npos)
      throw InputError("class map '" + text + "': '" + merge + "' has no '=' (expected A,B,...=C)");
    const int into = class_label(merge.substr(equals + 1), text);
    std::stringstream from(merge.substr(0, equals));
    for (std::string label; std::getline(from, label, ',');) {
      const int id = class_label(label, text);
      if (!map.emplace(id, into).second && map[id] != into)
        throw InputError("class map '" + text + "': label " + std::to_string(id) + " is merged into two classes");
    }
  }
  return map;
}

void map_classes(const ClassMap& map, std::vector<int>& labels) {
  if (map.empty()) return;
  for (int& label : labels) {
    const auto it = map.find(label);
    if (it != map.end()) label = it->second;
  }
}

}  // namespace semcollapse
