#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# The sanitized test run behind the ctest test `sanitize.styles` (label `sanitize`):
# configure and build a second build tree of the same source with
# MEMBRANE_SANITIZE=address,undefined (ccache if present), then run its unit and style
# test binaries and the reference driver on every tests/reference/*.yaml; fail on a failing
# test or on any sanitizer report.
#
#   run_sanitized.sh SOURCE_DIR BINARY_DIR LAMMPS_ROOT [ON|OFF]
#
# It takes minutes (a cold sanitized build), so it only runs when the 4th argument is ON
# (cmake -D MEMBRANE_TEST_SANITIZE=ON) or MEMBRANE_TEST_SANITIZE=1 is in the environment
# (.ci/run sets it); otherwise it exits 77, which ctest reports as "Skipped".
# Environment: MEMBRANE_JOBS (build jobs, default 2), MEMBRANE_SANITIZE_LIST (default
# address,undefined), MEMBRANE_TEST_SANITIZE.
set -uo pipefail
src=$1 bin=$2 lammps_root=$3 enabled=${4:-OFF}
if [ "$enabled" != ON ] && [ "${MEMBRANE_TEST_SANITIZE:-0}" != 1 ]; then
  echo "sanitize: skipped (enable with MEMBRANE_TEST_SANITIZE=1 ctest -L sanitize," \
       "or cmake -D MEMBRANE_TEST_SANITIZE=ON)"
  exit 77
fi
sanitizers=${MEMBRANE_SANITIZE_LIST:-address,undefined}
jobs=${MEMBRANE_JOBS:-2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # the same objects hit the cache from any checkout location
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$src}
fi

step() { echo "sanitize: $*"; }
SECONDS=0
step "configure $bin (MEMBRANE_SANITIZE=$sanitizers)"
cmake -S "$src" -B "$bin" -D LAMMPS_ROOT="$lammps_root" -D MEMBRANE_SANITIZE="$sanitizers" \
  -D MEMBRANE_ENABLE_BENCH=OFF -D MEMBRANE_TEST_SANITIZE=OFF -D CMAKE_BUILD_TYPE=RelWithDebInfo \
  "${launcher[@]}" >"$bin.configure.log" 2>&1 || { cat "$bin.configure.log"; exit 1; }
step "build (-j $jobs)"
cmake --build "$bin" -j "$jobs" --target membrane_unit_tests membrane_style_tests \
  membrane_reference_tests \
  >"$bin.build.log" 2>&1 || { tail -150 "$bin.build.log"; exit 1; }
step "configured and built in ${SECONDS}s"

status=0
report='ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer'
# run_one ARG...: run a test binary of the sanitized tree (path relative to it, then its
# arguments), its output in $bin/<last argument>.log; status=1 on a failure or a report
run_one() {
  local log start=$SECONDS rc
  log="$bin/$(basename "${!#}").log"
  (cd "$bin" && "./$1" "${@:2}") >"$log" 2>&1
  rc=$?
  step "$*: exit $rc in $((SECONDS - start))s ($log)"
  if [ $rc -ne 0 ] || grep -Eq "$report" "$log"; then
    status=1
    grep -E '^\[  FAILED  \]' "$log" | sort -u
    # the first three sanitizer reports in full, then each report's site (first frame
    # outside the sanitizer runtime) with its count; everything is in $log
    awk '/^(==[0-9]+==ERROR|.*runtime error:|Direct leak|Indirect leak)/{if(++n<=3)p=1} p{print} /^$/{p=0}' "$log"
    echo "sanitize: report sites (count, site):"
    awk '/runtime error:/{print "  ubsan " $0; next}
         /^(Direct|Indirect) leak|ERROR: AddressSanitizer/{want=1; kind=$1; next}
         want && /^ *#[0-9]+ / && !/libsanitizer|asan_|lsan_/{sub(/^ *#[0-9]+ 0x[0-9a-f]+ in /,""); print "  " kind " " $0; want=0}' \
      "$log" | sort | uniq -c | sort -rn | head -30
  fi
}

run_one tests/unit/membrane_unit_tests
run_one tests/styles/membrane_style_tests
for reference in "$src"/tests/reference/*.yaml; do
  run_one tests/reference/membrane_reference_tests "$reference"
done
step "total ${SECONDS}s"
exit $status
