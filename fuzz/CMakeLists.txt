# libFuzzer targets of the readers, built with clang when SEMCOLLAPSE_FUZZ is on
# (scripts/sanitize.sh: with AddressSanitizer and UBSan, the core instrumented for coverage).
foreach(target fuzz_ply fuzz_las fuzz_laz)
  add_executable(${target} ${target}.cpp)
endforeach()
# The mesh readers beside PLY: one source, each target reading its format's file name.
foreach(format obj off stl gltf)
  add_executable(fuzz_${format} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE SEMCOLLAPSE_FUZZ_FILE="fuzz.${format}")
endforeach()
foreach(target fuzz_ply fuzz_las fuzz_laz fuzz_obj fuzz_off fuzz_stl fuzz_gltf)
  target_link_libraries(${target} PRIVATE semcollapse_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach()
