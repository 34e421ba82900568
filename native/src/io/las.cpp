// LAS point clouds (versions 1.0-1.4): positions and classification labels, and the header
// and point rules the LAZ reader (laz.cpp) shares.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse::detail {
namespace {

// Public header fields (LAS 1.4 R15, table 3), by byte offset.
constexpr std::size_t version_major_at = 24, version_minor_at = 25, header_size_at = 94,
                      point_data_offset_at = 96, vlr_count_at = 100, point_format_at = 104,
                      record_length_at = 105, legacy_point_count_at = 107, scale_at = 131, offset_at = 155,
                      point_count_at = 247;  // 1.4: 64-bit count
constexpr std::size_t header_size_1_0 = 227, header_size_1_4 = 375;

// The smallest record of each point data format 0-10; a file may add extra bytes.
constexpr std::size_t format_record_lengths[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

template <class T>
T field(const char* p) {
  return load<T>(p, false);
}

}  // namespace

bool is_laz(const std::string& bytes) {
  return bytes.size() > point_format_at && (field<std::uint8_t>(bytes.data() + point_format_at) & 0xC0) != 0;
}

LasLayout parse_las_header(const std::string& path, const std::string& bytes) {
  const auto fail = [&](const std::string& why) { return InputError(path + ": " + why); };
  if (bytes.size() < header_size_1_0) throw fail("truncated LAS header");
  const char* header = bytes.data();

  const int major = field<std::uint8_t>(header + version_major_at);
  const int minor = field<std::uint8_t>(header + version_minor_at);
  if (major != 1 || minor > 4)
    throw fail("unsupported LAS version " + std::to_string(major) + "." + std::to_string(minor));
  LasLayout layout;
  const std::size_t header_size = layout.header_size = field<std::uint16_t>(header + header_size_at);
  if (header_size < (minor >= 4 ? header_size_1_4 : header_size_1_0))
    throw fail("LAS header size " + std::to_string(header_size) + " is too small for version 1." +
               std::to_string(minor));
  if (bytes.size() < header_size) throw fail("truncated LAS header");

  // LAZ keeps the LAS header and flags compression in the top bits of the point format.
  layout.compressed = is_laz(bytes);
  const int format = layout.format = field<std::uint8_t>(header + point_format_at) & 0x3F;
  if (format > 10) throw fail("unsupported LAS point data format " + std::to_string(format));
  const std::size_t record_length = layout.record_length = field<std::uint16_t>(header + record_length_at);
  if (record_length < format_record_lengths[format])
    throw fail("LAS point record length " + std::to_string(record_length) + " is shorter than format " +
               std::to_string(format) + "'s " + std::to_string(format_record_lengths[format]) + " bytes");

  std::uint64_t& count = layout.count = field<std::uint32_t>(header + legacy_point_count_at);
  if (minor >= 4 && field<std::uint64_t>(header + point_count_at) != 0)
    count = field<std::uint64_t>(header + point_count_at);
  layout.vlr_count = field<std::uint32_t>(header + vlr_count_at);
  const std::size_t data_offset = layout.data_offset = field<std::uint32_t>(header + point_data_offset_at);
  if (data_offset < header_size) throw fail("LAS point data offset lies inside the header");
  // Compressed points have no fixed size: the LAZ reader checks them as it decodes.
  const std::size_t present = bytes.size() < data_offset ? 0 : (bytes.size() - data_offset) / record_length;
  if (!layout.compressed && present < count)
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

PointCloud start_las_cloud(const std::string& path, const LasLayout& layout, const PointReadOptions& options,
                           std::size_t reserve) {
  const auto fail = [&](const std::string& why) { return InputError(path + ": " + why); };
  if (!options.label_property.empty() && !same_name(options.label_property, "classification"))
    throw fail("LAS holds labels only in 'classification', not '" + options.label_property + "'");
  if (!options.instance_property.empty())
    throw fail("LAS has no instance property '" + options.instance_property + "'");
  PointCloud cloud;
  cloud.label_property = "classification";
  const std::size_t size = static_cast<std::size_t>(std::min<std::uint64_t>(layout.count, reserve));
  cloud.points.reserve(size);
  cloud.labels.reserve(size);
  return cloud;
}

NoiseMask noise_mask(const PointReadOptions& options) {
  NoiseMask mask{};
  for (const int label : options.noise_labels)
    if (label >= 0 && label < static_cast<int>(mask.size())) mask[label] = true;  // others no LAS class
  return mask;
}

void add_las_point(PointCloud& cloud, const LasLayout& layout, const NoiseMask& noise,
                   const std::array<std::int32_t, 3>& xyz, std::uint8_t classification, bool withheld) {
  if (withheld) {
    ++cloud.withheld;
    return;
  }
  // Formats 0-5 keep flags (synthetic, key-point, withheld) in the top 3 bits of the
  // classification byte; formats 6-10 give the class a byte of its own.
  const int label = layout.format <= 5 ? classification & 0x1F : classification;
  if (noise[label]) {
    ++cloud.noise[label];
    return;
  }
  Vec3 p;
  for (int axis = 0; axis < 3; ++axis) p[axis] = xyz[axis] * layout.scale[axis] + layout.offset[axis];
  cloud.points.push_back(p);
  cloud.labels.push_back(label);
}

PointCloud read_las_points(const std::string& path, const std::string& bytes,
                           const PointReadOptions& options) {
  const LasLayout layout = parse_las_header(path, bytes);
  if (layout.compressed) return read_laz_points(path, bytes, options);  // records of no fixed size
  PointCloud cloud = start_las_cloud(path, layout, options, layout.count);
  const std::size_t class_at = layout.format <= 5 ? 15 : 16;
  // The withheld flag: bit 7 of the classification byte (formats 0-5), or bit 2 of the
  // classification flags byte before the class (formats 6-10).
  const std::uint8_t withheld_bit = layout.format <= 5 ? 0x80 : 0x04;
  const NoiseMask noise = noise_mask(options);
  for (std::uint64_t i = 0; i < layout.count; ++i) {
    const char* record = bytes.data() + layout.data_offset + i * layout.record_length;
    const std::array<std::int32_t, 3> xyz = {field<std::int32_t>(record), field<std::int32_t>(record + 4),
                                             field<std::int32_t>(record + 8)};
    add_las_point(cloud, layout, noise, xyz, field<std::uint8_t>(record + class_at),
                  (field<std::uint8_t>(record + 15) & withheld_bit) != 0);
  }
  return cloud;
}

}  // namespace semcollapse::detail
