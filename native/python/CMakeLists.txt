# The extension semcollapse._core and the pure-Python package around it, assembled
# in <build>/python/semcollapse so that PYTHONPATH=<build>/python imports the package.
set(PACKAGE_SOURCE_DIR "${PROJECT_SOURCE_DIR}/python/semcollapse")
set(PACKAGE_BINARY_DIR "${CMAKE_BINARY_DIR}/python/semcollapse")

# One unit per part of the API (arrays.hpp declares them); bindings.cpp makes the module.
file(GLOB BINDING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
pybind11_add_module(_core ${BINDING_SOURCES})
target_link_libraries(_core PRIVATE semcollapse_core)
target_compile_options(_core PRIVATE -Wall -Wextra)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PACKAGE_BINARY_DIR}")

# Copied, not linked: the build tree must import the same way an installed package does.
file(GLOB PACKAGE_FILES CONFIGURE_DEPENDS "${PACKAGE_SOURCE_DIR}/*.py" "${PACKAGE_SOURCE_DIR}/*.pyi"
     "${PACKAGE_SOURCE_DIR}/py.typed")
set(PACKAGE_STAMP "${CMAKE_CURRENT_BINARY_DIR}/package.stamp")
add_custom_command(
  OUTPUT "${PACKAGE_STAMP}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${PACKAGE_BINARY_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different ${PACKAGE_FILES} "${PACKAGE_BINARY_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E touch "${PACKAGE_STAMP}"
  DEPENDS ${PACKAGE_FILES}
  COMMENT "Copying the semcollapse Python package"
  VERBATIM)
add_custom_target(semcollapse_python_package DEPENDS "${PACKAGE_STAMP}")
add_dependencies(_core semcollapse_python_package)

# `pip install .` (scikit-build-core): the package with _core inside, and the command-line tool in
# semcollapse/bin (the console entry point semcollapse._cli runs it). Each carries the libraries
# beyond the platform's base set it loads, so the package works on a machine without Debian's
# packages (Blender's Python, another distribution): _core's (OpenMesh, libgomp) beside it,
# any others of the tool's in semcollapse/bin. DT_RPATH, not DT_RUNPATH: the loader then looks there
# for the libraries' own dependencies too.
if(SKBUILD)
  set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN")
  set_target_properties(semcollapse PROPERTIES INSTALL_RPATH "$ORIGIN:$ORIGIN/..")
  target_link_options(_core PRIVATE "LINKER:--disable-new-dtags")
  target_link_options(semcollapse PRIVATE "LINKER:--disable-new-dtags")
  install(FILES ${PACKAGE_FILES} DESTINATION semcollapse)
  install(TARGETS _core LIBRARY DESTINATION semcollapse)
  install(TARGETS semcollapse RUNTIME DESTINATION semcollapse/bin)
  # Each library once, under the name the linker recorded (a wheel cannot hold symbolic links).
  install(CODE [[
    function(bundle binary kind destination)
      file(GET_RUNTIME_DEPENDENCIES ${kind} "${binary}" RESOLVED_DEPENDENCIES_VAR libraries
        # The platform's base set: glibc, the C++ runtime and the dynamic loader.
        PRE_EXCLUDE_REGEXES "^ld-linux" "^lib(c|m|dl|rt|pthread)\.so" "^libstdc\+\+\.so" "^libgcc_s\.so")
      foreach(library IN LISTS libraries)
        get_filename_component(name "${library}" NAME)
        if(NOT EXISTS "${CMAKE_INSTALL_PREFIX}/semcollapse/${name}")  # not one of _core's already
          file(REAL_PATH "${library}" file)
          message(STATUS "Bundling ${file} as ${destination}/${name}")
          file(COPY_FILE "${file}" "${CMAKE_INSTALL_PREFIX}/${destination}/${name}")
        endif()
      endforeach()
    endfunction()
    bundle("$<TARGET_FILE:_core>" LIBRARIES semcollapse)
    bundle("$<TARGET_FILE:semcollapse>" EXECUTABLES semcollapse/bin)
  ]])
endif()
