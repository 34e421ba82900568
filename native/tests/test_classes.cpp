#include <gtest/gtest.h>

#include <climits>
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

TEST(ClassTable, FindsNamesAndMaterialNames) {
  const ClassTable table({{2, {"ground", {1, 1, 1}, {"TerrainSurface"}}},
                          {6, {"building wall", {2, 2, 2}, {"WallSurface", "Facade"}}},
                          {7, {"Building_Wall", {3, 3, 3}}},
                          {9, {"water", {4, 4, 4}}}});
  EXPECT_EQ(table.find("ground"), 2);
  EXPECT_EQ(table.find("GROUND"), 2) << "case-insensitive";
  EXPECT_EQ(table.find("Building_Wall"), 7) << "an exact name first";
  EXPECT_EQ(table.find("BuildingWall"), 6) << "ignoring case, '_', '-' and spaces: the lowest id";
  EXPECT_EQ(table.find("building-wall"), 6);
  EXPECT_EQ(table.find("wall_surface"), 6) << "a material name";
  EXPECT_EQ(table.find("Terrain Surface"), 2);
  EXPECT_EQ(table.find("roof"), std::nullopt);
  EXPECT_EQ(table.find(""), std::nullopt);
  EXPECT_EQ(table.find("_ -"), std::nullopt);
  EXPECT_EQ(ClassTable::asprs().find("High Vegetation"), 5);
}

TEST(ClassTable, AddGivesTheNextFreeIdAndAGeneratedColour) {
  ClassTable asprs = ClassTable::asprs();
  EXPECT_EQ(asprs.add("roof"), 19);
  EXPECT_EQ(asprs.add("chimney"), 20);
  EXPECT_EQ(asprs.lookup(19).name, "roof");
  EXPECT_EQ(asprs.lookup(19).rgb, ClassTable().lookup(19).rgb) << "the id's generated colour";
  EXPECT_EQ(asprs.find("Roof"), 19);
  ClassTable empty;
  EXPECT_EQ(empty.add("a"), 1) << "above 0 too";
  ClassTable negative({{-5, {"void", {0, 0, 0}}}});
  EXPECT_EQ(negative.add("a"), 1);
  ClassTable full({{INT_MAX, {"last", {0, 0, 0}}}});
  EXPECT_THROW(full.add("a"), InputError);
  EXPECT_TRUE(empty.insert(42, {"answer", {4, 2, 0}}));
  EXPECT_FALSE(empty.insert(42, {"other", {0, 0, 0}})) << "an id the table has stays as it is";
  EXPECT_EQ(empty.lookup(42).name, "answer");
}

TEST(ClassTable, JsonEntriesMayListMaterials) {
  const std::string path = testing::TempDir() + "semcollapse_materials.json";
  {
    std::ofstream out(path);
    out << R"([{"id": 5, "name": "roof", "color": "#c82828", "materials": ["RoofSurface", "Dak"]},
               {"id": 6, "name": "wall", "color": [1, 2, 3]}])";
  }
  const ClassTable table = ClassTable::from_json(path);
  EXPECT_EQ(table.lookup(5).materials, (std::vector<std::string>{"RoofSurface", "Dak"}));
  EXPECT_TRUE(table.lookup(6).materials.empty());
  EXPECT_EQ(table.find("dak"), 5);
  for (const char* bad : {R"("materials": "Roof")", R"("materials": [""])", R"("materials": [3])"}) {
    {
      std::ofstream out(path);
      out << R"([{"id": 5, "name": "roof", "color": [1, 2, 3], )" << bad << "}]";
    }
    try {
      ClassTable::from_json(path);
      ADD_FAILURE() << bad;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(path + ": entry 0: materials must be a list of non-empty strings"),
                std::string::npos)
          << error.what();
    }
  }
}

TEST(ClassTable, AsprsNoiseAndNoMerges) {
  EXPECT_EQ(ClassTable::asprs().noise_labels(), (std::vector<int>{7, 18}));
  EXPECT_TRUE(ClassTable::asprs().class_map().empty()) << "3,4,5=4 is a choice, not the table's";
  EXPECT_TRUE(ClassTable::sum().noise_labels().empty());
  EXPECT_TRUE(ClassTable::named("generic").noise_labels().empty());
}

TEST(ClassTable, JsonEntriesMayBeNoiseOrMerge) {
  const std::string path = testing::TempDir() + "semcollapse_roles.json";
  {
    std::ofstream out(path);
    out << R"([{"id": 3, "name": "low", "color": [1, 2, 3], "merge": 4},
               {"id": 4, "name": "vegetation", "color": [1, 2, 3]},
               {"id": 5, "name": "high", "color": [1, 2, 3], "merge": 4, "noise": false},
               {"id": 65, "name": "artefact", "color": [1, 2, 3], "noise": true},
               {"id": 7, "name": "low point", "color": [1, 2, 3], "noise": true}])";
  }
  const ClassTable table = ClassTable::from_json(path);
  EXPECT_EQ(table.noise_labels(), (std::vector<int>{7, 65}));
  EXPECT_EQ(table.class_map(), (ClassMap{{3, 4}, {5, 4}}));
  EXPECT_EQ(table.class_map(), parse_class_map("3,5=4"));
  const std::pair<const char*, const char*> bad[] = {
      {R"({"id": 3, "name": "a", "color": [1, 2, 3], "noise": 1})", "entry 0: noise must be true or false, got 1"},
      {R"({"id": 3, "name": "a", "color": [1, 2, 3], "merge": "4"})", "entry 0: merge must be a 32-bit integer"},
      {R"({"id": 3, "name": "a", "color": [1, 2, 3], "merge": 4, "noise": true})", "entry 0: a noise class is left out"},
      {R"({"id": 3, "name": "a", "color": [1, 2, 3], "merge": 7}, {"id": 7, "name": "n", "color": [1, 2, 3], "noise": true})",
       "entry 0: merge into 7, a noise class"},
      {R"({"id": 3, "name": "a", "color": [1, 2, 3], "role": "noise"})", "entry 0: unknown key role"}};
  for (const auto& [entries, message] : bad) {
    {
      std::ofstream out(path);
      out << "[" << entries << "]";
    }
    try {
      ClassTable::from_json(path);
      ADD_FAILURE() << entries;
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()).rfind(path + ": " + message, 0), 0u) << error.what();
    }
  }
}
