// libFuzzer target: the PLY reader, as a mesh and as a point cloud. Bad input may
// only end in an InputError; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "semcollapse/io.hpp"
#include "semcollapse/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const semcollapse::Mesh mesh = semcollapse::read_mesh_bytes("fuzz.ply", bytes);
    semcollapse::validate(mesh);
  } catch (const semcollapse::InputError&) {
  }
  try {
    const semcollapse::PointCloud cloud = semcollapse::read_points_bytes("fuzz.ply", bytes, {});
    semcollapse::validate(cloud);
  } catch (const semcollapse::InputError&) {
  }
  return 0;
}
