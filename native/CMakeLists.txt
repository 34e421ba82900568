# The core library: src/ in folders by layer (docs/architecture.md; scripts/check_layers.py
# keeps includes running down the layers). include/semcollapse/ holds what users may call;
# src/ is internal: the CLI, the bindings and the fuzz targets see the public headers only.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "/linear_svc\\.cpp$")
# The SVM solver rounds as libsvm's compiled code does (svm.h's library, built without fused
# multiply-add) only if no a*b+c is fused, whatever -march a build chooses: a target of its own
# carries the flag, wherever the file lives.
add_library(semcollapse_linear_svc OBJECT src/planes/linear_svc.cpp)
target_include_directories(semcollapse_linear_svc PRIVATE src include)
target_link_libraries(semcollapse_linear_svc PRIVATE Eigen3::Eigen)
target_compile_definitions(semcollapse_linear_svc PRIVATE _USE_MATH_DEFINES)
target_compile_options(semcollapse_linear_svc PRIVATE -Wall -Wextra -ffp-contract=off)

add_subdirectory(third_party/laszip)  # LASzip's decoder, for io/laz.cpp
add_library(semcollapse_core STATIC ${CORE_SOURCES} $<TARGET_OBJECTS:semcollapse_linear_svc>)
# The version has one source, project(VERSION) in the top CMakeLists.txt.
configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/semcollapse/version.hpp" @ONLY)
target_include_directories(semcollapse_core PUBLIC include "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_include_directories(semcollapse_core PRIVATE src)
# The public headers need Eigen only; the rest is the core's own business.
target_link_libraries(semcollapse_core PUBLIC Eigen3::Eigen)
target_link_libraries(semcollapse_core PRIVATE OpenMeshCore nanoflann::nanoflann OpenMP::OpenMP_CXX
                                               nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader_double
                                               TinyGLTF::TinyGLTF Qhull::qhull_r semcollapse_laszip)
target_compile_definitions(semcollapse_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(semcollapse_core PRIVATE -Wall -Wextra)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(semcollapse ${CLI_SOURCES})
target_link_libraries(semcollapse PRIVATE semcollapse_core CLI11::CLI11 ${CMAKE_DL_LIBS})
# PROJ's header only: cli/georef.cpp loads the library when --crs asks for it.
target_include_directories(semcollapse PRIVATE $<TARGET_PROPERTY:PROJ::proj,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(semcollapse PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(SEMCOLLAPSE_TESTS)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(semcollapse_tests ${TEST_SOURCES})
  # Tests see the internal headers and link the core's private libraries themselves;
  # libsvm is theirs alone (the reference the linear solver is checked against).
  target_include_directories(semcollapse_tests PRIVATE src)
  target_link_libraries(semcollapse_tests PRIVATE semcollapse_core OpenMeshCore nanoflann::nanoflann
                                                  OpenMP::OpenMP_CXX libsvm::libsvm GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(semcollapse_tests DISCOVERY_TIMEOUT 60)
endif()

if(SEMCOLLAPSE_PYTHON)
  add_subdirectory(python)
endif()
