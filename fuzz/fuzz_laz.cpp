// libFuzzer target: the LAZ reader (io/laz.cpp's checks, then LASzip's decoder). Bad input
// may only end in an InputError; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding. The compression bit is set on every input, so that
// mutations of it do not wander off to the LAS reader (fuzz_las has that).
#include <cstddef>
#include <cstdint>
#include <string>

#include "semcollapse/io.hpp"
#include "semcollapse/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  constexpr std::size_t point_format_at = 104;
  if (bytes.size() > point_format_at) bytes[point_format_at] = static_cast<char>(bytes[point_format_at] | 0x80);
  try {
    const semcollapse::PointCloud cloud = semcollapse::read_points_bytes("fuzz.laz", bytes, {});
    semcollapse::validate(cloud);
  } catch (const semcollapse::InputError&) {
  }
  return 0;
}
