#!/usr/bin/env bash
# Run by .ci/run inside the brand-new root, after tools/test.sh installed what the project needs:
# the whole suite again under ASan + UBSan, then every fuzzer for APFM_FUZZ_SECONDS.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=tools/ccache.sh
. tools/ccache.sh

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp"
# -O1: the sanitizers find the same faults, and the suite runs several times faster than at -O0.
# GCC 12 at -O1 with the sanitizers warns "maybe uninitialized" inside libstdc++'s std::regex
# (std::function in its automaton): a known false positive; the release build keeps the warning.
# Not the Python module: Debian's python3 cannot load an ASan-built extension without preloading
# the ASan runtime into the interpreter, whose own leaks would then be reported.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g -Wno-maybe-uninitialized" \
  -DAPFM_WERROR=ON -DAPFM_SANITIZE=ON \
  -DAPFM_BUILD_BENCH=OFF -DAPFM_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
QT_QPA_PLATFORM=offscreen ctest --test-dir build-asan --output-on-failure -j "$(nproc)"

echo "== libFuzzer: every reader for ${APFM_FUZZ_SECONDS:-30} s"
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAPFM_FUZZ=ON \
  -DAPFM_BUILD_PLOTTER=OFF -DAPFM_BUILD_BENCH=OFF >/dev/null
fuzzers=$(sed -n 's/^apfm_add_fuzzer(\([a-z0-9_]*\).*/\1/p' tests/fuzz/CMakeLists.txt)
# shellcheck disable=SC2086
cmake --build build-fuzz -j "$(nproc)" --target $fuzzers
# One fuzzer per core at a time; each writes its own log, and the first failure is shown whole.
fuzz_one() {
  local f=$1 corpus="build-fuzz/corpus/$1" seeds rc=0
  mkdir -p "$corpus"
  seeds=$(tr '\n' ' ' < "tests/fuzz/$f.seeds")
  # shellcheck disable=SC2086
  "build-fuzz/tests/fuzz/$f" -max_total_time="${APFM_FUZZ_SECONDS:-30}" -rss_limit_mb=4096 \
    -max_len=1048576 -print_final_stats=1 "$corpus" $seeds > "build-fuzz/$f.log" 2>&1 || rc=$?
  echo "$rc" > "build-fuzz/$f.rc"
}
running=0
for f in $fuzzers; do
  fuzz_one "$f" &
  running=$((running + 1))
  if [ "$running" -ge "$(nproc)" ]; then wait -n || true; running=$((running - 1)); fi
done
wait
failed=0
for f in $fuzzers; do
  grep -E "^(stat::number_of_executed_units|Done)" "build-fuzz/$f.log" | sed "s/^/$f: /"
  rc=$(cat "build-fuzz/$f.rc")
  if [ "$rc" -ne 0 ]; then
    echo "$f: exit $rc"; tail -n 60 "build-fuzz/$f.log"; failed=$rc
  fi
done
exit "$failed"
