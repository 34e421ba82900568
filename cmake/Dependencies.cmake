# Every dependency comes from Debian's archive; a missing one stops the
# configuration with the name of the package that provides it.
# scripts/setup.sh installs them all.

macro(semcollapse_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "semcollapse: ${what} not found. Install it with: apt-get install ${package}")
  endif()
endmacro()

find_package(Eigen3 3.4 CONFIG QUIET)
semcollapse_require(Eigen3_FOUND "Eigen 3.4" libeigen3-dev)

# OpenMesh's package config carries no version: read it from its header.
find_package(OpenMesh CONFIG QUIET)
semcollapse_require(OpenMesh_FOUND "OpenMesh 9" libopenmesh-dev)
find_file(OPENMESH_CONFIG_H OpenMesh/Core/System/config.h)
file(STRINGS "${OPENMESH_CONFIG_H}" _om_version REGEX "^#define OM_VERSION 0x[0-9]+")
if(NOT _om_version MATCHES "0x9[0-9]+")
  message(FATAL_ERROR "semcollapse: OpenMesh 9 required, found '${_om_version}'. Install libopenmesh-dev from Debian 12")
endif()

find_package(nanoflann 1.4 CONFIG QUIET)
semcollapse_require(nanoflann_FOUND "nanoflann 1.4" libnanoflann-dev)

find_path(LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm)
find_library(LIBSVM_LIBRARY svm)
if(LIBSVM_INCLUDE_DIR AND LIBSVM_LIBRARY)
  set(LIBSVM_FOUND TRUE)
  add_library(libsvm::libsvm UNKNOWN IMPORTED)
  set_target_properties(libsvm::libsvm PROPERTIES
    IMPORTED_LOCATION "${LIBSVM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIBSVM_INCLUDE_DIR}")
endif()
semcollapse_require(LIBSVM_FOUND "libsvm 3.24" libsvm-dev)

# Mesh readers: OBJ (the double-precision build: national-grid coordinates stay exact) and glTF.
find_package(tinyobjloader CONFIG QUIET)  # Debian 12: version "2rc10", which no version request matches
semcollapse_require(tinyobjloader_FOUND "tinyobjloader 2" libtinyobjloader-dev)
find_package(TinyGLTF 2.7 CONFIG QUIET)
semcollapse_require(TinyGLTF_FOUND "TinyGLTF 2.7" libtinygltf-dev)

# Qhull's 2-D Delaunay triangulation: a mesh from a classified cloud (semcollapse mesh).
find_package(Qhull 8.0 CONFIG QUIET)
semcollapse_require(Qhull_FOUND "Qhull 2020.2" libqhull-dev)

# The command line's parser (header-only).
find_package(CLI11 2.1 CONFIG QUIET)
semcollapse_require(CLI11_FOUND "CLI11 2.1" libcli11-dev)

find_package(nlohmann_json 3.11 CONFIG QUIET)
semcollapse_require(nlohmann_json_FOUND "nlohmann-json 3.11" nlohmann-json3-dev)

# PROJ places the command line's glTF results on the globe (the Python package uses pyproj);
# its header is needed to build, its library (libproj25) only to run --crs.
find_package(PROJ 9 CONFIG QUIET)
semcollapse_require(PROJ_FOUND "PROJ 9" libproj-dev)

find_package(OpenMP QUIET COMPONENTS CXX)
semcollapse_require(OpenMP_CXX_FOUND "OpenMP (libgomp)" g++)

if(SEMCOLLAPSE_TESTS)
  find_package(GTest 1.12 CONFIG QUIET)
  semcollapse_require(GTest_FOUND "GoogleTest 1.12" libgtest-dev)
endif()

if(SEMCOLLAPSE_PYTHON)
  # Debian's interpreter (/usr/bin/python3) is the one Blender and numpy share:
  # pass -DPython3_EXECUTABLE=/usr/bin/python3 where another python3 comes first on PATH.
  find_package(Python3 3.11 QUIET COMPONENTS Interpreter Development.Module)
  semcollapse_require(Python3_FOUND "Python 3.11 headers" python3-dev)
  find_package(pybind11 2.10 CONFIG QUIET)
  semcollapse_require(pybind11_FOUND "pybind11 2.10" pybind11-dev)
endif()
