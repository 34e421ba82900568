# The core library: one source file per unit. include/semcollapse/ holds what
# users may call; src/*.hpp are internal (tests and the bindings see them too).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(semcollapse_core STATIC ${CORE_SOURCES})
# The version has one source, project(VERSION) in the top CMakeLists.txt.
configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/semcollapse/version.hpp" @ONLY)
target_include_directories(semcollapse_core PUBLIC include "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(semcollapse_core PUBLIC Eigen3::Eigen OpenMeshCore nanoflann::nanoflann
                                              libsvm::libsvm OpenMP::OpenMP_CXX)
target_link_libraries(semcollapse_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(semcollapse_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(semcollapse_core PRIVATE -Wall -Wextra)
# The SVM solver rounds as libsvm's compiled code does (svm.h's library, built without fused
# multiply-add) only if no a*b+c is fused, whatever -march a build chooses.
set_source_files_properties(src/linear_svc.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

add_executable(semcollapse cli/main.cpp cli/georef.cpp)
target_link_libraries(semcollapse PRIVATE semcollapse_core CLI11::CLI11 ${CMAKE_DL_LIBS})
# PROJ's header only: cli/georef.cpp loads the library when --crs asks for it.
target_include_directories(semcollapse PRIVATE $<TARGET_PROPERTY:PROJ::proj,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(semcollapse PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(SEMCOLLAPSE_TESTS)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(semcollapse_tests ${TEST_SOURCES})
  target_include_directories(semcollapse_tests PRIVATE src)
  target_link_libraries(semcollapse_tests PRIVATE semcollapse_core GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(semcollapse_tests DISCOVERY_TIMEOUT 60)
endif()

if(SEMCOLLAPSE_PYTHON)
  add_subdirectory(python)
endif()
