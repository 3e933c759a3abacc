#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build/fuzz and runs each for SECONDS (60 by
# default), one after the other, printing its exec count and coverage:
#   tools/fuzz.sh [SECONDS [TARGET...]]     (all targets by default)
# Targets: scene_toml_fuzz, and one mesh loader target per format family, mesh_FORMAT_fuzz for
# FORMAT in obj ply stl off gltf fbx dae 3ds (fuzz/mesh_fuzz.cpp; mesh_fuzz runs them all).
# Each target starts from its seed corpus tests/fuzz_corpus/NAME (read only; mesh/FORMAT for the
# mesh targets) and keeps what it finds in build/fuzz/corpus/NAME; a crashing input is written to
# build/fuzz/artifacts/ and the script exits 1 (add the input to tests/fuzz_corpus/NAME once fixed:
# docs/robustness.md). FUZZ_NICE=1 runs the fuzzers under `nice -n 19`. FUZZ_ASAN=0 builds without
# AddressSanitizer (UBSan only) into build/fuzz-noasan: the mesh targets' long runs (CMakeLists.txt).
# FUZZ_KEEP_GOING=1 runs libFuzzer in fork mode past crashes, timeouts and OOMs (assimp's own bugs,
# docs/robustness.md), writing each to the artifacts folder, and counts them at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
# (libFuzzer reads -max_total_time=0 as "no limit")
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: SECONDS must be a whole number >= 1, got '$seconds'" >&2; exit 2; }
mesh_formats=(obj ply stl off gltf fbx dae 3ds)
declare -A corpus_of=([scene_toml_fuzz]=scene_toml)
mesh_targets=()
for format in "${mesh_formats[@]}"; do
  corpus_of[mesh_${format}_fuzz]="mesh/$format"
  mesh_targets+=("mesh_${format}_fuzz")
done
targets=()
for target in "$@"; do
  if [ "$target" = mesh_fuzz ]; then targets+=("${mesh_targets[@]}"); else targets+=("$target"); fi
done
[ ${#targets[@]} -eq 0 ] && targets=(scene_toml_fuzz "${mesh_targets[@]}")
for target in "${targets[@]}"; do
  [ -n "${corpus_of[$target]:-}" ] || { echo "fuzz.sh: unknown target '$target' (scene_toml_fuzz, mesh_fuzz, ${mesh_targets[*]})" >&2; exit 2; }
done
nice=()
[ "${FUZZ_NICE:-0}" = 1 ] && nice=(nice -n 19)
keep_going=()
[ "${FUZZ_KEEP_GOING:-0}" = 1 ] && keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
build=build/fuzz
asan=ON
if [ "${FUZZ_ASAN:-1}" = 0 ]; then build=build/fuzz-noasan; asan=OFF; fi
cmake -S . -B "$build" -DLAHAUT_FUZZ_ASAN=$asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DLAHAUT_FUZZ=ON -DLAHAUT_APP=OFF -DLAHAUT_GUI=OFF -DLAHAUT_TESTS=OFF -DLAHAUT_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" --target "${targets[@]}" -j "$(nproc)"

# Leaks inside third-party libraries (assimp's importers) are not findings: tools/sanitizers/lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0"
status=0
for target in "${targets[@]}"; do
  corpus="${corpus_of[$target]}"
  mkdir -p "$build/corpus/$corpus" "$build/artifacts"
  log="$build/$target.log"
  dict=()
  [ -f "fuzz/$corpus.dict" ] && dict=(-dict="../../fuzz/$corpus.dict")
  seeds="../../tests/fuzz_corpus/$corpus"
  echo "fuzz: $target for ${seconds}s (log: $log)"
  # Run from build/fuzz so a relative `extends` never reads the source tree's files by accident.
  if ! (cd "$build" && "${nice[@]}" "./fuzz/$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="artifacts/$target-" "${keep_going[@]}" "${dict[@]}" \
        "corpus/$corpus" "$seeds") >"$log" 2>&1; then
    status=1
    echo "fuzz: $target STOPPED ON AN INPUT (crash, leak or timeout): $(grep -m1 -E '^==[0-9]+==ERROR|SUMMARY|deadly signal|Test unit written' "$log" || tail -1 "$log")"
  fi
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  if [ ${#keep_going[@]} -gt 0 ]; then  # fork mode: the parent's last "#N: ... exec/s R ... time: Ts" line
    last=$(grep -E '^#[0-9]+: cov' "$log" | tail -1 || true)
    execs=$(sed -n 's/^#\([0-9]*\): .*/\1/p' <<<"$last")
    elapsed=$(sed -n 's/.* time: \([0-9]*\)s.*/\1/p' <<<"$last")
    rate=$(( ${execs:-0} / ${elapsed:-1} ))
    echo "fuzz: $target: $(ls "$build/artifacts" | grep -c "^$target-" || true) inputs kept in $build/artifacts"
  fi
  echo "fuzz: $target: ${execs:-?} execs (${rate:-?}/s); last status: ${last:-none}"
done
exit "$status"
