// LAS point clouds (versions 1.0-1.4, uncompressed): positions and classification labels.
#include <cstdint>
#include <filesystem>
#include <string>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse::detail {
namespace {

// Public header fields (LAS 1.4 R15, table 3), by byte offset.
constexpr std::size_t version_major_at = 24, version_minor_at = 25, header_size_at = 94,
                      point_data_offset_at = 96, point_format_at = 104, record_length_at = 105,
                      legacy_point_count_at = 107, scale_at = 131, offset_at = 155,
                      point_count_at = 247;  // 1.4: 64-bit count
constexpr std::size_t header_size_1_0 = 227, header_size_1_4 = 375;

// The smallest record of each point data format 0-10; a file may add extra bytes.
constexpr std::size_t format_record_lengths[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

template <class T>
T field(const char* p) {
  return load<T>(p, false);
}

std::string laz_message(const std::string& path) {
  std::filesystem::path output(path);
  output.replace_extension(".las");
  if (output == path) output.replace_filename(output.stem().string() + "_decompressed.las");
  return path + ": LAZ (compressed LAS) is read by the Python package, semcollapse.read_points(path) (with "
         "laspy and lazrs), not here; or decompress it first (e.g. laszip -i " + path + " -o " + output.string() +
         ")";
}

/// Where a LAS file's points are and how to decode them, from its public header.
struct Layout {
  int format = 0;
  std::size_t record_length = 0, data_offset = 0;
  std::uint64_t count = 0;
  Vec3 scale, offset;
};

/// The layout of `bytes`, every field checked against the file's size and the specification.
Layout parse_header(const std::string& path, const std::string& bytes) {
  const auto fail = [&](const std::string& why) { return InputError(path + ": " + why); };
  if (bytes.size() < header_size_1_0) throw fail("truncated LAS header");
  const char* header = bytes.data();

  // LAZ keeps the LAS header and flags compression in the top bits of the point format.
  const std::uint8_t format_id = field<std::uint8_t>(header + point_format_at);
  if ((format_id & 0xC0) != 0 || same_name(std::filesystem::path(path).extension().string(), ".laz"))
    throw fail(laz_message(path));

  const int major = field<std::uint8_t>(header + version_major_at);
  const int minor = field<std::uint8_t>(header + version_minor_at);
  if (major != 1 || minor > 4)
    throw fail("unsupported LAS version " + std::to_string(major) + "." + std::to_string(minor));
  const std::size_t header_size = field<std::uint16_t>(header + header_size_at);
  if (header_size < (minor >= 4 ? header_size_1_4 : header_size_1_0))
    throw fail("LAS header size " + std::to_string(header_size) + " is too small for version 1." +
               std::to_string(minor));
  if (bytes.size() < header_size) throw fail("truncated LAS header");

  Layout layout;
  const int format = layout.format = format_id;
  if (format > 10) throw fail("unsupported LAS point data format " + std::to_string(format));
  const std::size_t record_length = layout.record_length = field<std::uint16_t>(header + record_length_at);
  if (record_length < format_record_lengths[format])
    throw fail("LAS point record length " + std::to_string(record_length) + " is shorter than format " +
               std::to_string(format) + "'s " + std::to_string(format_record_lengths[format]) + " bytes");

  std::uint64_t& count = layout.count = field<std::uint32_t>(header + legacy_point_count_at);
  if (minor >= 4 && field<std::uint64_t>(header + point_count_at) != 0)
    count = field<std::uint64_t>(header + point_count_at);
  const std::size_t data_offset = layout.data_offset = field<std::uint32_t>(header + point_data_offset_at);
  if (data_offset < header_size) throw fail("LAS point data offset lies inside the header");
  const std::size_t present = bytes.size() < data_offset ? 0 : (bytes.size() - data_offset) / record_length;
  if (present < count)
    throw fail("truncated LAS point data (" + std::to_string(present) + " of " + std::to_string(count) +
               " points present)");
  if (count == 0) throw fail("no points");

  Vec3 &scale = layout.scale, &offset = layout.offset;
  for (int axis = 0; axis < 3; ++axis) {
    scale[axis] = field<double>(header + scale_at + 8 * axis);
    offset[axis] = field<double>(header + offset_at + 8 * axis);
  }
  if (!scale.allFinite() || !offset.allFinite() || (scale.array() == 0).any())
    throw fail("invalid LAS scale or offset");
  return layout;
}

}  // namespace

PointCloud read_las_points(const std::string& path, const std::string& bytes,
                           const PointReadOptions& options) {
  const auto fail = [&](const std::string& why) { return InputError(path + ": " + why); };
  const Layout layout = parse_header(path, bytes);
  if (!options.label_property.empty() && !same_name(options.label_property, "classification"))
    throw fail("LAS holds labels only in 'classification', not '" + options.label_property + "'");
  if (!options.instance_property.empty())
    throw fail("LAS has no instance property '" + options.instance_property + "'");

  // Formats 0-5 keep flags (synthetic, key-point, withheld) in the top 3 bits of the
  // classification byte; formats 6-10 give the class a byte of its own.
  const std::size_t class_at = layout.format <= 5 ? 15 : 16;
  const std::uint8_t class_mask = layout.format <= 5 ? 0x1F : 0xFF;

  PointCloud cloud;
  cloud.label_property = "classification";
  cloud.points.reserve(layout.count);
  cloud.labels.reserve(layout.count);
  for (std::uint64_t i = 0; i < layout.count; ++i) {
    const char* record = bytes.data() + layout.data_offset + i * layout.record_length;
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis)
      p[axis] = field<std::int32_t>(record + 4 * axis) * layout.scale[axis] + layout.offset[axis];
    cloud.points.push_back(p);
    cloud.labels.push_back(field<std::uint8_t>(record + class_at) & class_mask);
  }
  return cloud;
}

}  // namespace semcollapse::detail
