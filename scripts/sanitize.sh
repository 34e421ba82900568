#!/usr/bin/env bash
# The sanitized runs of the test suite (scripts/test.sh runs both), with Debian's clang 14:
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer, assertions and libstdc++'s checks on:
#         the C++ tests (but the end-to-end suites), a CLI run on the bundled example, the libFuzzer targets of
#         the PLY, LAS, LAZ, OBJ, OFF, STL and glTF readers for $SEMCOLLAPSE_FUZZ_SECONDS each (default 30)
#         from fuzz/corpus
#   tsan  ThreadSanitizer, OpenMP through LLVM's runtime and its Archer tool: the parallel first
#         costing and two concurrent Python calls (tests/sanitize/concurrent_calls.py)
# Usage: scripts/sanitize.sh [asan] [tsan]     (none: both; run scripts/setup.sh first)
# Builds go to $SEMCOLLAPSE_BUILD/asan and $SEMCOLLAPSE_BUILD/tsan. docs/robustness.md has more.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEMCOLLAPSE_BUILD:-$root/build}
fuzz_seconds=${SEMCOLLAPSE_FUZZ_SECONDS:-30}
jobs=$(nproc)
export CC=clang-14 CXX=clang++-14
export PATH=/usr/lib/llvm-14/bin:$PATH  # llvm-symbolizer: reports with function names and lines

# configure DIR "SANITIZER FLAGS" CMAKE-ARGS...: -O1 with line tables for readable reports,
# without -DNDEBUG so that assert() checks too.
configure() {
  local dir=$1 flags=$2
  shift 2
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="$flags -fno-omit-frame-pointer" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DPython3_EXECUTABLE=/usr/bin/python3 "$@" >/dev/null
}

asan() {
  local dir=$build/asan
  echo "semcollapse: sanitize: address + undefined behaviour, in $dir"
  # fuzzer-no-link: the core carries libFuzzer's coverage counters, so one build serves the tests and the fuzz targets.
  configure "$dir" "-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link -D_GLIBCXX_ASSERTIONS" \
    -DSEMCOLLAPSE_PYTHON=OFF -DSEMCOLLAPSE_FUZZ=ON
  cmake --build "$dir" -j "$jobs" --target semcollapse_tests semcollapse fuzz_ply fuzz_las fuzz_laz fuzz_obj fuzz_off \
    fuzz_stl fuzz_gltf
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
  # All but the end-to-end suites, which run 30-60 times slower under the sanitizers (the CLI run
  # below takes the whole method through them), and two SVM quality bounds: the fitted plane's
  # angle follows libsvm's path, which this compiler's rounding changes (6.3 and 10 degrees for 6);
  # and the allocation count of a warm candidate costing, a property of the Release build (gcc,
  # -O3), which ctest checks, not of this instrumented one (clang, -O1, library assertions).
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" \
    -E '^(Pipeline|Locks|Allocations)\.|^Svm\.(NoisyLabelsGiveTheirShareOfErrorAndAClosePlane|LargeSetIsThinnedAndStillFitsAllPoints)$'

  local out=$dir/cli
  rm -rf "$out" && mkdir -p "$out"
  "$dir/bin/semcollapse" simplify "$root/examples/data/city_mesh.ply" "$root/examples/data/city_points.ply" \
    -o "$out/city.ply" --ratio 0.5 >"$out/simplify.log"
  "$dir/bin/semcollapse" evaluate "$root/examples/data/city_mesh.ply" "$root/examples/data/city_points.ply" \
    "$out/city.ply" --json >"$out/evaluate.json"

  for format in ply las laz obj off stl gltf; do
    # A scratch corpus takes what the run finds; the committed seeds stay as they are.
    local work=$dir/fuzz/$format
    rm -rf "$work" && mkdir -p "$work/corpus"
    local dict=()
    [ -f "$root/fuzz/$format.dict" ] && dict=(-dict="$root/fuzz/$format.dict")
    "$dir/bin/fuzz_$format" "${dict[@]}" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$root/fuzz/corpus/$format" \
      >"$work/log" 2>&1 || { tail -n 60 "$work/log"; echo "semcollapse: fuzz_$format found a crash: $work"; exit 1; }
    grep -E "^stat::number_of_executed_units" "$work/log" | sed "s/^/semcollapse: fuzz_$format: /"
  done
}

tsan() {
  local dir=$build/tsan
  echo "semcollapse: sanitize: threads, in $dir"
  configure "$dir" "-fsanitize=thread" -DSEMCOLLAPSE_TESTS=OFF
  cmake --build "$dir" -j "$jobs" --target _core
  # Python is not built with TSan: preload a TSan runtime, GCC 12's (clang 14's shared one crashes
  # Python at start-up; both are LLVM's TSan and take clang's instrumentation). Archer tells TSan how
  # OpenMP synchronises; the uninstrumented OpenMP runtime and Python are not reported on.
  TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1" \
    OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so LD_PRELOAD="$(g++ -print-file-name=libtsan.so.2)" \
    PYTHONPATH="$dir/python" /usr/bin/python3 "$root/tests/sanitize/concurrent_calls.py"
}

steps=("$@")
((${#steps[@]})) || steps=(asan tsan)
for step in "${steps[@]}"; do
  case $step in
    asan | tsan) "$step" ;;
    *) echo "usage: scripts/sanitize.sh [asan] [tsan]" >&2; exit 2 ;;
  esac
done
echo "semcollapse: sanitized runs passed"
