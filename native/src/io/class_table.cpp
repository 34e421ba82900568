// Class tables as JSON: a list of {"id": int, "name": str, "color": [r, g, b] or "#rrggbb",
// optionally "materials": [str, ...]: material names of mesh files that mean the class, "noise":
// bool: its points are left out of LAS and LAZ clouds, "merge": id: the class it is merged into
// for a run}, the one form a user passes to the command line, the Python package and the add-on.
#include <climits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/detail.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using json = nlohmann::json;

const std::set<std::string> kKeys = {"id", "name", "color"};  // required
const std::set<std::string> kOptionalKeys = {"materials", "noise", "merge"};

/// The 32-bit integer `value` is; InputError saying that `key` must be one otherwise.
int class_id(const json& value, const std::string& where, const char* key = "id") {
  if (value.is_number_integer()) {
    const auto id = value.get<long long>();
    if (id >= INT_MIN && id <= INT_MAX && !(value.is_number_unsigned() && value.get<unsigned long long>() > INT_MAX))
      return static_cast<int>(id);
  }
  throw InputError(where + ": " + key + " must be a 32-bit integer, got " + value.dump());
}

std::string class_name(const json& value, const std::string& where) {
  if (value.is_string() && !value.get<std::string>().empty()) return value.get<std::string>();
  throw InputError(where + ": name must be a non-empty string, got " + value.dump());
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::array<std::uint8_t, 3> class_colour(const json& value, const std::string& where) {
  std::array<std::uint8_t, 3> rgb{};
  bool ok = false;
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    ok = text.size() == 7 && text[0] == '#';
    for (std::size_t i = 1; ok && i < 7; ++i) ok = hex_digit(text[i]) >= 0;
    for (int c = 0; ok && c < 3; ++c) rgb[c] = static_cast<std::uint8_t>(16 * hex_digit(text[1 + 2 * c]) + hex_digit(text[2 + 2 * c]));
  } else if (value.is_array() && value.size() == 3) {
    ok = true;
    for (int c = 0; ok && c < 3; ++c) {
      const json& channel = value[c];
      ok = channel.is_number_integer() && channel.get<long long>() >= 0 && channel.get<long long>() <= 255;
      if (ok) rgb[c] = static_cast<std::uint8_t>(channel.get<int>());
    }
  }
  if (!ok) throw InputError(where + ": color must be [r, g, b] with integers 0-255 or \"#rrggbb\", got " + value.dump());
  return rgb;
}

std::vector<std::string> class_materials(const json& value, const std::string& where) {
  std::vector<std::string> names;
  const auto bad = [&] {
    return InputError(where + ": materials must be a list of non-empty strings, got " + value.dump());
  };
  if (!value.is_array()) throw bad();
  for (const json& name : value) {
    if (!name.is_string() || name.get<std::string>().empty()) throw bad();
    names.push_back(name.get<std::string>());
  }
  return names;
}

std::string joined(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The roles of a class: "noise" (a boolean) and "merge" (a class id), never both.
void class_roles(const json& entry, const std::string& where, ClassInfo& info) {
  if (entry.contains("noise")) {
    if (!entry["noise"].is_boolean()) throw InputError(where + ": noise must be true or false, got " + entry["noise"].dump());
    info.noise = entry["noise"].get<bool>();
  }
  if (entry.contains("merge")) info.merge_into = class_id(entry["merge"], where, "merge");
  if (info.noise && info.merge_into)
    throw InputError(where + ": a noise class is left out, it cannot merge into another (noise and merge)");
}

std::pair<int, ClassInfo> class_entry(const json& entry, const std::string& where) {
  if (!entry.is_object()) throw InputError(where + ": expected an object with id, name and color, got " + entry.dump());
  std::set<std::string> missing = kKeys, unknown;
  for (const auto& [key, value] : entry.items()) {
    if (kKeys.count(key))
      missing.erase(key);
    else if (!kOptionalKeys.count(key))
      unknown.insert(key);
  }
  if (!missing.empty()) throw InputError(where + ": missing " + joined(missing));
  if (!unknown.empty())
    throw InputError(where + ": unknown key " + joined(unknown) + " (expected id, name, color, materials, noise, merge)");
  ClassInfo info{class_name(entry["name"], where), class_colour(entry["color"], where)};
  if (entry.contains("materials")) info.materials = class_materials(entry["materials"], where);
  class_roles(entry, where, info);
  return {class_id(entry["id"], where), std::move(info)};
}

}  // namespace

ClassTable ClassTable::from_json(const std::string& path) {
  json document;
  try {
    document = json::parse(detail::load_file(path));
  } catch (const json::parse_error& error) {
    throw InputError(path + ": not valid JSON (" + error.what() + ")");
  }
  if (!document.is_array())
    throw InputError(path + ": expected a JSON list of classes, got " + std::string(document.type_name()));
  std::map<int, ClassInfo> classes;
  for (std::size_t i = 0; i < document.size(); ++i) {
    const std::string where = path + ": entry " + std::to_string(i);
    auto [id, info] = class_entry(document[i], where);
    if (!classes.emplace(id, std::move(info)).second)
      throw InputError(where + ": id " + std::to_string(id) + " appears twice");
  }
  for (std::size_t i = 0; i < document.size(); ++i) {  // each entry is an object with an id by now
    const auto into = classes.at(class_id(document[i]["id"], path)).merge_into;
    if (into && classes.count(*into) && classes.at(*into).noise)
      throw InputError(path + ": entry " + std::to_string(i) + ": merge into " + std::to_string(*into) +
                       ", a noise class, whose points are left out");
  }
  return ClassTable(std::move(classes));
}

ClassTable ClassTable::load(const std::string& name_or_path) {
  const std::string suffix = ".json";
  const bool json_file = name_or_path.size() > suffix.size() &&
                         name_or_path.compare(name_or_path.size() - suffix.size(), suffix.size(), suffix) == 0;
  return json_file ? from_json(name_or_path) : named(name_or_path);
}

}  // namespace semcollapse
