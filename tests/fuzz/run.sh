#!/usr/bin/env bash
# Builds the libFuzzer targets in <repo>/build-fuzz (clang, -fsanitize=fuzzer,address,
# undefined) and runs each for a bounded time over its seed corpus, then prints one
# line per target (runs, executions per second, verdict). Exits 1 when any target
# found a crash, leak, timeout, out-of-memory or sanitizer report; the input that
# did it is left in build-fuzz/artifacts/<target>/.
#
# Usage: tests/fuzz/run.sh [SECONDS_PER_TARGET (default 60)] [TARGET ...]
# Targets: read_mpc read_poly read_msh_ascii read_msh_binary mesh (default: all).
# New inputs that reach new code go to build-fuzz/corpus/<target>/, never into the
# committed seeds (tests/fuzz/corpus/<target>/).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]} > 0)) || targets=(read_mpc read_poly read_msh_ascii read_msh_binary mesh)
build="$repo/build-fuzz"
jobs="${SDMESH_FUZZ_BUILD_JOBS:-$(nproc)}"

cmake -S "$repo" -B "$build" -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++}" \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
  -DSDMESH_BUILD_FUZZ=ON -DSDMESH_BUILD_TESTS=OFF -DSDMESH_BUILD_CLI=OFF -DSDMESH_BUILD_BENCH=OFF >/dev/null
fuzz_targets=()
for t in "${targets[@]}"; do fuzz_targets+=("fuzz_$t"); done
cmake --build "$build" -j"$jobs" --target "${fuzz_targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

failed=()
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  log="$build/logs/$t.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  case "$t" in
    read_mpc | mesh) dict=(-dict="$repo/tests/fuzz/mpc.dict") ;;
    read_poly) dict=(-dict="$repo/tests/fuzz/poly.dict") ;;
    read_msh_*) dict=(-dict="$repo/tests/fuzz/msh.dict") ;;
    *) dict=() ;;
  esac
  rc=0
  "$build/bin/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "${dict[@]}" \
    "$work" "$repo/tests/fuzz/corpus/$t" >"$log" 2>&1 || rc=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  if ((rc == 0)); then
    verdict=ok
  else
    verdict="FAIL (exit $rc, log $log)"
    failed+=("$t")
    grep -E -m 5 'ERROR:|SUMMARY:|runtime error|Finding|terminate called|what\(\)' "$log" >&2 || true
  fi
  printf 'fuzz %-16s %4ss  %10s runs  %7s exec/s  %s\n' "$t" "$seconds" "${runs:-?}" "${rate:-?}" "$verdict"
done

if ((${#failed[@]} > 0)); then
  echo "fuzz: findings in ${failed[*]}; inputs under $build/artifacts/" >&2
  exit 1
fi
