// libFuzzer target of a mesh reader beside PLY: one file, built once per format
// (fuzz/CMakeLists.txt: fuzz_obj, fuzz_off, fuzz_stl, fuzz_gltf), whose file name
// SEMCOLLAPSE_FUZZ_FILE gives the extension read_mesh_bytes falls back on. Bad input may only end
// in an InputError; anything else (a crash, a sanitizer report, another exception, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    semcollapse::MeshReadReport report;
    const semcollapse::Mesh mesh = semcollapse::read_mesh_bytes(SEMCOLLAPSE_FUZZ_FILE, bytes, {}, &report);
    semcollapse::validate(mesh);
    for (const auto& [name, id] : report.added_classes) report.classes.lookup(id);
  } catch (const semcollapse::InputError&) {
  }
  return 0;
}
