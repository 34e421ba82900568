// Semantic class tables: id -> name and display colour.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

namespace semcollapse {

struct ClassInfo {
  std::string name;
  std::array<std::uint8_t, 3> rgb;
};

class ClassTable {
 public:
  ClassTable() = default;
  explicit ClassTable(std::map<int, ClassInfo> classes) : classes_(std::move(classes)) {}
  /// The class, or a generated name ("class 7") and a stable distinct colour.
  ClassInfo lookup(int id) const;
  const std::map<int, ClassInfo>& classes() const { return classes_; }

  static ClassTable asprs();  ///< ASPRS LAS 1.4 standard classes
  static ClassTable sum();    ///< SUM Helsinki semantic urban mesh classes
  /// "asprs", "sum" or "generic" (no names, generated colours); InputError otherwise.
  static ClassTable named(const std::string& name);

 private:
  std::map<int, ClassInfo> classes_;
};

}  // namespace semcollapse
