#!/usr/bin/env bash
# Sets up semcollapse and turns the bundled example scene into a structured mesh.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEMCOLLAPSE_BUILD:-$root/build}
"$root/scripts/setup.sh"

mkdir -p "$build/example"
"$build/bin/semcollapse" simplify "$root/examples/data/city_mesh.ply" "$root/examples/data/city_points.ply" \
  -o "$build/example/city_structured.ply" --edges 3000 "$@"
echo "structured mesh: $build/example/city_structured.ply"
