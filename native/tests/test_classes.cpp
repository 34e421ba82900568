#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"

using namespace semcollapse;

TEST(ClassTable, AsprsStandardClasses) {
  const ClassTable table = ClassTable::asprs();
  ASSERT_EQ(table.classes().size(), 19u);
  EXPECT_EQ(table.lookup(0).name, "never classified");
  EXPECT_EQ(table.lookup(1).name, "unclassified");
  EXPECT_EQ(table.lookup(2).name, "ground");
  EXPECT_EQ(table.lookup(5).name, "high vegetation");
  EXPECT_EQ(table.lookup(6).name, "building");
  EXPECT_EQ(table.lookup(9).name, "water");
  EXPECT_EQ(table.lookup(17).name, "bridge deck");
  EXPECT_EQ(table.lookup(18).name, "high noise");
  std::set<std::array<std::uint8_t, 3>> colours;
  for (const auto& [id, info] : table.classes()) colours.insert(info.rgb);
  EXPECT_EQ(colours.size(), table.classes().size()) << "every class has its own colour";
}

TEST(ClassTable, SumHelsinkiClasses) {
  const ClassTable table = ClassTable::sum();
  const char* names[] = {"unclassified", "terrain", "high vegetation", "building", "water", "car", "boat"};
  ASSERT_EQ(table.classes().size(), 7u);
  for (int id = 0; id < 7; ++id) EXPECT_EQ(table.lookup(id).name, names[id]);
  EXPECT_EQ(table.lookup(3).rgb, (std::array<std::uint8_t, 3>{255, 255, 0}));
}

TEST(ClassTable, UnknownLabelIsGrey) {
  for (const ClassTable& table : {ClassTable::asprs(), ClassTable::sum(), ClassTable()}) {
    const ClassInfo unknown = table.lookup(-1);
    EXPECT_EQ(unknown.name, "unknown");
    EXPECT_EQ(unknown.rgb, (std::array<std::uint8_t, 3>{128, 128, 128}));
  }
}

TEST(ClassTable, GeneratedEntriesAreStableAndDistinct) {
  const ClassTable generic = ClassTable::named("generic");
  EXPECT_TRUE(generic.classes().empty());
  EXPECT_EQ(generic.lookup(7).name, "class 7");
  EXPECT_EQ(ClassTable::asprs().lookup(42).name, "class 42");
  EXPECT_EQ(generic.lookup(42).rgb, ClassTable::asprs().lookup(42).rgb)
      << "the colour depends on the id only";
  std::set<std::array<std::uint8_t, 3>> colours;
  for (int id = -50; id < 100; ++id)
    if (id != -1) colours.insert(generic.lookup(id).rgb);
  EXPECT_EQ(colours.size(), 149u);
  // Consecutive ids are far apart.
  for (int id = 0; id < 20; ++id) {
    const auto a = generic.lookup(id).rgb, b = generic.lookup(id + 1).rgb;
    int difference = 0;
    for (int c = 0; c < 3; ++c) difference += std::abs(a[c] - b[c]);
    EXPECT_GT(difference, 60) << "ids " << id << " and " << id + 1;
  }
}

TEST(ClassTable, NamedTables) {
  EXPECT_EQ(ClassTable::named("asprs").classes().size(), 19u);
  EXPECT_EQ(ClassTable::named("sum").classes().size(), 7u);
  EXPECT_THROW(ClassTable::named("cityjson"), InputError);
  try {
    ClassTable::named("cityjson");
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("cityjson"), std::string::npos);
  }
}

TEST(ClassTable, CustomTableTakesPrecedence) {
  const ClassTable table({{-1, {"void", {1, 2, 3}}}, {4, {"tree", {0, 200, 0}}}});
  EXPECT_EQ(table.lookup(-1).name, "void");
  EXPECT_EQ(table.lookup(4).rgb, (std::array<std::uint8_t, 3>{0, 200, 0}));
  EXPECT_EQ(table.lookup(5).name, "class 5");
}

TEST(ClassTable, StandardTablesAreTheNamedOnes) {
  ASSERT_EQ(standard_class_tables().size(), 3u);
  for (const StandardClassTable& table : standard_class_tables()) {
    EXPECT_FALSE(table.title.empty());
    EXPECT_FALSE(table.description.empty());
    EXPECT_EQ(ClassTable::named(table.name).classes().size(), ClassTable::load(table.name).classes().size());
  }
}

TEST(ClassTable, LoadsAJsonTable) {
  const std::string path = testing::TempDir() + "semcollapse_classes.json";
  {
    std::ofstream out(path);
    out << R"([{"id": 3, "name": "roof", "color": [200, 40, 30]}, {"id": -2, "name": "water", "color": "#1E90ff"}])";
  }
  const ClassTable table = ClassTable::load(path);
  ASSERT_EQ(table.classes().size(), 2u);
  EXPECT_EQ(table.lookup(3).name, "roof");
  EXPECT_EQ(table.lookup(-2).rgb, (std::array<std::uint8_t, 3>{30, 144, 255}));
  {
    std::ofstream out(path);
    out << R"([{"id": 1, "name": "a", "color": [1, 2, 3]}, {"id": 1, "name": "b", "color": [1, 2, 3]}])";
  }
  try {
    ClassTable::load(path);
    FAIL() << "a duplicate id is refused";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": entry 1: id 1 appears twice");
  }
  EXPECT_THROW(ClassTable::load(testing::TempDir() + "absent.json"), InputError);
  EXPECT_THROW(ClassTable::load("asprs2"), InputError);
}
