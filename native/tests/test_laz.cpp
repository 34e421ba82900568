// LAZ reading (io/laz.cpp over the vendored LASzip). The LAZ files are the fuzz seeds
// (fuzz/corpus/laz, written by fuzz/make_corpus.py with lazrs: the LAS seeds' four points,
// compressed in chunks of 2, or of 1 and 3 points); C++ has no LAZ writer here. Bad files
// are those seeds cut or altered byte by byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>

#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"

using namespace semcollapse;
namespace fs = std::filesystem;

namespace {

const fs::path corpus = fs::path(__FILE__).parent_path() / "../../fuzz/corpus";
const fs::path real_data = fs::path(__FILE__).parent_path() / "../../../shared/datasets/real";

std::string load(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
T peek(const std::string& bytes, std::size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

template <class T>
void poke(std::string& bytes, std::size_t at, T value) {
  std::memcpy(&bytes[at], &value, sizeof(T));
}

/// Where a seed's parts are: the LASzip record's payload, the points, the chunk table.
struct Parts {
  std::size_t record, points, table;
};

Parts parts(const std::string& laz) {
  const std::size_t points = peek<std::uint32_t>(laz, 96);
  return {peek<std::uint16_t>(laz, 94) + std::size_t{54}, points,
          static_cast<std::size_t>(peek<std::int64_t>(laz, points))};
}

/// `read` throws an InputError that starts with `file` and says `fragment`.
void expect_input_error(const std::function<void()>& read, const std::string& file, const std::string& fragment) {
  try {
    read();
    ADD_FAILURE() << "no error for " << file << " (expected: " << fragment << ")";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message << "\n  expected: " << fragment;
  }
}

void expect_laz_error(const std::string& bytes, const std::string& fragment) {
  expect_input_error([&] { read_points_bytes("bad.laz", bytes); }, "bad.laz", fragment);
}

const char* const seeds[] = {"las12_format3.laz", "las14_format6.laz", "las14_format8_variable.laz"};

}  // namespace

TEST(LazRead, GivesTheSamePointsAsTheUncompressedFile) {
  for (const char* name : {"las12_format3", "las14_format6"}) {
    const PointCloud las = read_points((corpus / "las" / (std::string(name) + ".las")).string());
    const std::string laz_path = (corpus / "laz" / (std::string(name) + ".laz")).string();
    ASSERT_NE(peek<std::uint8_t>(load(laz_path), 104) & 0x80, 0) << "not compressed: " << laz_path;
    const PointCloud laz = read_points(laz_path);
    ASSERT_EQ(laz.points.size(), 4u) << name;
    EXPECT_EQ(laz.points, las.points) << name;  // bit for bit
    EXPECT_EQ(laz.labels, las.labels) << name;
    EXPECT_EQ(laz.labels, (std::vector<int>{2, 3, 2, 3})) << name;
    EXPECT_EQ(laz.label_property, "classification");
    EXPECT_TRUE(laz.instances.empty());
  }
  // Variable-size chunks (1 and 3 points), as COPC has them.
  const PointCloud variable = read_points((corpus / "laz" / "las14_format8_variable.laz").string());
  ASSERT_EQ(variable.points.size(), 4u);
  EXPECT_EQ(variable.points[2], Vec3(1001, 2001, 0.5));
  EXPECT_EQ(variable.labels, (std::vector<int>{2, 3, 2, 3}));
}

TEST(LazRead, LabelOptionsFollowTheLasRules) {
  const std::string path = (corpus / "laz" / seeds[0]).string();
  EXPECT_EQ(read_points(path, {"Classification", ""}).labels.size(), 4u);
  expect_input_error([&] { read_points(path, {"label", ""}); }, path,
                     "LAS holds labels only in 'classification', not 'label'");
  expect_input_error([&] { read_points(path, {"", "instance"}); }, path, "LAS has no instance property 'instance'");
}

TEST(LazRead, EveryCutIsAnInputError) {
  for (const char* name : seeds) {
    const std::string laz = load(corpus / "laz" / name);
    for (std::size_t size = 0; size < laz.size(); ++size) {
      SCOPED_TRACE(std::string(name) + " cut to " + std::to_string(size) + " bytes");
      EXPECT_THROW(read_points_bytes("cut.laz", laz.substr(0, size)), InputError);
    }
    const std::string cut = laz.substr(0, parts(laz).points + 20);  // in the compressed points
    expect_laz_error(cut, "truncated LAZ file: its chunk table at byte " + std::to_string(parts(laz).table) +
                              " lies beyond its " + std::to_string(cut.size()) + " bytes");
    expect_laz_error(laz.substr(0, laz.size() - 4), "truncated LAZ file: its chunk table is cut short");
  }
}

TEST(LazRead, EveryAlteredByteReadsOrIsAnInputError) {
  for (const char* name : seeds) {
    const std::string laz = load(corpus / "laz" / name);
    for (std::size_t at = 0; at < laz.size(); ++at)
      for (const unsigned char mask : {0x01, 0x80, 0xFF}) {
        std::string bad = laz;
        bad[at] = static_cast<char>(bad[at] ^ mask);
        try {
          const PointCloud cloud = read_points_bytes("bad.laz", bad);
          validate(cloud);
        } catch (const InputError&) {
        } catch (const std::exception& error) {
          ADD_FAILURE() << name << ", byte " << at << " ^ " << int(mask) << ": " << error.what();
        }
      }
  }
}

TEST(LazRead, CorruptPartsAreNamed) {
  const std::string pointwise = load(corpus / "laz" / seeds[0]), layered = load(corpus / "laz" / seeds[1]);
  const Parts p = parts(pointwise), l = parts(layered);
  std::string bad = pointwise;
  poke<std::uint16_t>(bad, p.record, 9);  // compressor
  expect_laz_error(bad, "unsupported LAZ compression: compressor 9 not supported");
  bad = pointwise;
  poke<std::uint16_t>(bad, p.record, 3);  // layered, for format 3
  expect_laz_error(bad, "unsupported LAZ compression: compressor 3 for point data format 3");
  bad = pointwise;
  poke<std::uint16_t>(bad, p.record + 34, 14);  // the first item: BYTE14, not POINT10
  expect_laz_error(bad, "LAZ items do not match point data format 3 of 34 bytes");
  bad = pointwise;
  poke<std::uint16_t>(bad, p.record + 34, 99);
  expect_laz_error(bad, "unsupported LAZ item type 99");
  bad = pointwise;
  poke<std::uint16_t>(bad, p.record + 32, 7);  // the item count
  expect_laz_error(bad, "corrupt LASzip record (52 bytes)");
  bad = layered;
  poke<std::uint16_t>(bad, l.record + 38, 0);  // POINT14, version 0: uncompressed
  expect_laz_error(bad, "unsupported LAZ item POINT14 version 0");

  bad = pointwise;
  poke<std::uint32_t>(bad, p.table + 4, 3);  // 3 chunks
  expect_laz_error(bad, "corrupt LAZ chunk table: ");
  bad = pointwise;
  poke<std::uint32_t>(bad, p.table + 4, 0xFFFFFFFF);
  expect_laz_error(bad, "corrupt LAZ chunk table: 4294967295 chunks");
  bad = pointwise;
  poke<std::uint32_t>(bad, 107, 5);  // the point count
  expect_laz_error(bad, "corrupt LAZ chunk table: 2 chunks hold 4 points, the header says 5");
  bad = pointwise;
  poke<std::int64_t>(bad, p.points, 100);
  expect_laz_error(bad, "corrupt LAZ chunk table position 100");
  bad = pointwise;
  poke<std::int64_t>(bad, p.points, static_cast<std::int64_t>(p.points));
  expect_laz_error(bad, "LAZ without a chunk table (its writer was interrupted?)");

  // Layered: the first chunk's layer sizes, after its raw first point (30 bytes) and count.
  const std::size_t sizes = l.points + 8 + 30 + 4;
  bad = layered;
  poke<std::uint32_t>(bad, sizes + 4, 0xFFFFFFF0);  // z: with the others, 32 bits overflow
  expect_laz_error(bad, "corrupt LAZ chunk 0: its layer sizes do not fit its ");
  bad = layered;
  poke<std::uint32_t>(bad, sizes, 0);
  expect_laz_error(bad, "corrupt LAZ chunk 0: its layer sizes do not fit its ");
  // A stream that starts as no arithmetic coder's output can (four 0xFF bytes).
  bad = pointwise;
  poke<std::uint32_t>(bad, p.points + 8 + 34, 0xFFFFFFFF);
  expect_laz_error(bad, "corrupt LAZ point data at point 0 of 4 (chunk with index 0 of ");
}

TEST(LazRead, CompressionBitsWithoutTheLaszipRecord) {
  std::string las = load(corpus / "las" / "las12_format3.las");
  EXPECT_EQ(read_points_bytes("tile.laz", las).points.size(), 4u);  // the content decides, not the name
  for (const std::uint8_t bit : {0x80, 0x40}) {
    std::string flagged = las;
    flagged[104] = static_cast<char>(flagged[104] | bit);
    expect_laz_error(flagged, "LAZ without its LASzip record (VLR 'laszip encoded', 22204)");
  }
}

// The real tiles (../shared/datasets/real/README.md): their class counts; the ASPRS noise (7, 18)
// left out by default, IGN's artefacts (65) when a table says they are noise.
TEST(LazRead, RealTiles) {
  const std::map<std::string, std::map<int, std::size_t>> tiles = {
      {"ign_stbarth_100m.laz", {{1, 114784}, {2, 30825}, {5, 49196}, {6, 54277}, {7, 38}}},
      {"ign_building_50m.laz", {{1, 2430}, {2, 33888}, {3, 17836}, {4, 5179}, {5, 60410}, {6, 17636}}},
      {"ign_water_50m.laz", {{1, 223}, {2, 64856}, {3, 6540}, {4, 9106}, {5, 125650}, {9, 14940}, {65, 250}}},
  };
  if (!fs::is_directory(real_data)) GTEST_SKIP() << "no real data at " << real_data;
  for (const auto& [name, expected] : tiles) {
    if (!fs::exists(real_data / name)) GTEST_SKIP() << "missing " << real_data / name;
    const std::string path = (real_data / name).string();
    for (const std::vector<int>& noise : {std::vector<int>{}, std::vector<int>{7, 18}, std::vector<int>{7, 18, 65}}) {
      PointReadOptions options;
      options.noise_labels = noise;
      const PointCloud cloud = read_points(path, options);
      std::map<int, std::size_t> counts, left_out;
      for (const int label : cloud.labels) ++counts[label];
      for (const auto& [label, count] : expected)
        if (std::find(noise.begin(), noise.end(), label) != noise.end()) left_out[label] = count;
      EXPECT_EQ(cloud.noise, left_out) << name;
      for (const auto& [label, count] : left_out) counts[label] = count;
      EXPECT_EQ(counts, expected) << name << ": what is not noise is kept";
    }
  }
}
