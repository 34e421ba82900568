// Semantic class tables: id -> name and display colour.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace semcollapse {

/// Classes merged for a run: each label the map holds becomes its value. The usual one for the
/// surface meshes of ASPRS clouds is "3,4,5=4": low, medium and high vegetation, stacked on one
/// tree, as one vegetation class a surface can show.
using ClassMap = std::map<int, int>;

struct ClassInfo {
  std::string name;
  std::array<std::uint8_t, 3> rgb;
  /// Other names that mean this class: the material names of mesh files (OBJ `usemtl`,
  /// glTF materials), such as "RoofSurface" for a roof class.
  std::vector<std::string> materials = {};
  /// Noise: points of this class are left out of LAS and LAZ clouds on reading (ASPRS 7 and 18).
  bool noise = false;
  /// The class the points and faces of this class are merged into for a run (a ClassMap entry).
  std::optional<int> merge_into = std::nullopt;
};

class ClassTable {
 public:
  ClassTable() = default;
  explicit ClassTable(std::map<int, ClassInfo> classes) : classes_(std::move(classes)) {}
  /// The class, or a generated name ("class 7") and a stable distinct colour.
  ClassInfo lookup(int id) const;
  const std::map<int, ClassInfo>& classes() const { return classes_; }
  /// The ids of the classes marked noise, in increasing order.
  std::vector<int> noise_labels() const;
  /// The merges of the classes that name one (ClassInfo::merge_into).
  ClassMap class_map() const;

  /// The class called `name`: first one whose name is exactly `name`, then one whose name or one
  /// of whose material names equals it ignoring case, '_', '-' and spaces (so "BuildingWall",
  /// "building_wall" and "Building Wall" are one name); the lowest such id. Nothing when none is.
  std::optional<int> find(const std::string& name) const;
  /// Gives `name` a class of its own: the smallest id above 0 and every id of the table, with
  /// the generated colour of that id (lookup's). Returns the id.
  int add(const std::string& name);
  /// Adds class `id` unless the table has it already; whether it was added.
  bool insert(int id, ClassInfo info);

  /// ASPRS LAS 1.4 standard classes; 7 (low point) and 18 (high noise) are noise. No merges: the
  /// usual one for surface meshes, vegetation as one class, is "3,4,5=4" (a class map).
  static ClassTable asprs();
  static ClassTable sum();    ///< SUM Helsinki semantic urban mesh classes
  /// "asprs", "sum" or "generic" (no names, generated colours); InputError otherwise.
  static ClassTable named(const std::string& name);
  /// A table from a JSON file: a list of {"id": int, "name": str, "color": [r, g, b] or
  /// "#rrggbb", optionally "materials": [str, ...], "noise": bool and "merge": id (not with
  /// noise)}. InputError naming the file and the entry for anything wrong.
  static ClassTable from_json(const std::string& path);
  /// named() for a table's name, from_json() for a path ending in ".json".
  static ClassTable load(const std::string& name_or_path);

 private:
  std::map<int, ClassInfo> classes_;
};

/// "A,B,...=C", several joined by ';' ("3,4,5=4;17=6"); "" is no merge. InputError for anything
/// else, or a label merged into two classes.
ClassMap parse_class_map(const std::string& text);
/// Each label `map` holds replaced by its value.
void map_classes(const ClassMap& map, std::vector<int>& labels);

/// A table ClassTable::named knows: its name, a title and a line saying what it holds.
struct StandardClassTable {
  std::string name, title, description;
};
/// The tables ClassTable::named knows, in the order a menu shows them.
const std::vector<StandardClassTable>& standard_class_tables();

}  // namespace semcollapse
