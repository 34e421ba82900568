#!/usr/bin/env bash
# Sets up semcollapse and runs every test: the C++ suite (ctest), the Python, CLI
# and Blender suites (pytest), then the sanitized runs and a bounded fuzzing of the
# readers (scripts/sanitize.sh). Exits non-zero on any failure.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SEMCOLLAPSE_BUILD=${SEMCOLLAPSE_BUILD:-$root/build}
"$root/scripts/setup.sh"

/usr/bin/python3 "$root/scripts/check_layers.py"   # the include rules (docs/architecture.md)
ctest --test-dir "$SEMCOLLAPSE_BUILD" --output-on-failure -j "$(nproc)"
cd "$root"
"${SEMCOLLAPSE_VENV:-$root/.venv}/bin/python" -m pytest tests
"$root/scripts/sanitize.sh"
