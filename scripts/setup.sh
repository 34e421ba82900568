#!/usr/bin/env bash
# Installs the Debian packages semcollapse needs (when missing) and builds it.
# Usage: scripts/setup.sh [--bench]    build directory: $SEMCOLLAPSE_BUILD or build/
#        --bench also installs what benchmarks/speed.py needs (CGAL, meshoptimizer)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEMCOLLAPSE_BUILD:-$root/build}

packages=(
  cmake g++ make                       # toolchain
  libeigen3-dev libopenmesh-dev libnanoflann-dev libsvm-dev   # the core's libraries
  libtinyobjloader-dev libtinygltf-dev libqhull-dev          # mesh readers (OBJ, glTF); Delaunay for meshes from points
  libcli11-dev                         # the command line's parser
  nlohmann-json3-dev libproj-dev       # glTF writer; the command line's georeferencing
  libgtest-dev                         # C++ tests
  clang-14 libclang-rt-14-dev libomp-14-dev llvm-14   # sanitized runs and fuzzing (scripts/sanitize.sh)
  python3-dev python3-venv pybind11-dev python3-numpy        # Python module, its venv; numpy for Blender 3.4
  blender xvfb xdotool                 # the add-on, its tests and its screenshots
  chromium                             # the glTF viewer's browser test
  time                                 # GNU time: the benchmarks' peak memory
)

if [ "${1:-}" = --bench ]; then packages+=(libcgal-dev libmeshoptimizer-dev); fi
# Node.js and npm for the web tools, from Debian unless the machine already has them (from anywhere).
command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "semcollapse: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}"
fi

# A venv from Debian's /usr/bin/python3 (the interpreter the native module is built for, and that
# Blender 3.4 embeds) with the pinned packages of a requirements file; redone when the file changes.
ensure_venv() {
  local venv=$1 requirements=$2 stamp="$1/.requirements.sha256" want
  want=$(sha256sum "$requirements" | cut -d' ' -f1)
  if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "semcollapse: setting up the Python venv $venv"
    /usr/bin/python3 -m venv --clear "$venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$requirements"
    echo "$want" >"$stamp"
  fi
}

# The project venv: test and tool packages from PyPI.
ensure_venv "${SEMCOLLAPSE_VENV:-$root/.venv}" "$root/requirements-dev.txt"
# One venv per Blender release the add-on supports beside Debian's (requirements-bpy-X.Y.txt ->
# .venv-bpy-X.Y): Blender as a Python module (bpy), for the headless add-on tests.
for requirements in "$root"/requirements-bpy-*.txt; do
  version=$(basename "$requirements" .txt)
  ensure_venv "$root/.venv-${version#requirements-}" "$requirements"
done

# Web tools, pinned in docs/viewer/package-lock.json: three.js for the viewer, the Khronos
# glTF validator and playwright-core (driving Debian's chromium) for the tests.
viewer="$root/docs/viewer"
stamp="$viewer/node_modules/.package-lock.sha256"
want=$(sha256sum "$viewer/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "semcollapse: installing the web tools in $viewer/node_modules"
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" >"$stamp"
fi

# Debian's /usr/bin/python3 is the interpreter Blender and numpy share.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$build" -j "$(nproc)"
echo "semcollapse: built in $build"
