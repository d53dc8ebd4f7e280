#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Static analysis of src/MEMBRANE with the compile flags of a build tree's
# compile_commands.json (CMAKE_EXPORT_COMPILE_COMMANDS is on): cppcheck 2.10 and clang-tidy 14.
# Exits non-zero on any finding. Run by ctest as static.cppcheck and static.clang-tidy
# (label static).
#
#   tools/setup/static_analysis.sh [cppcheck|clang-tidy|all] [BUILD_DIR]   (default: all build)
#
# cppcheck: --enable=warning,style,performance,portability, suppressions in
#   tests/static/cppcheck.supp (each with its reason), inline "// cppcheck-suppress id".
# clang-tidy: the checks of the committed .clang-tidy (reasons for disabled checks there),
#   all warnings are errors, "// NOLINT(check): reason" for a justified false positive.
# LAMMPS headers are system headers: cppcheck reads them (-I, for the class hierarchy) but
# does not report or check them; clang-tidy gets them as -isystem from the build and
# reports only src/MEMBRANE (HeaderFilterRegex).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tool=${1:-all}
build=$(cd "${2:-$root/build}" && pwd) || exit 2
db=$build/compile_commands.json
jobs=${MEMBRANE_JOBS:-2}
[ -f "$db" ] || { echo "static_analysis: no $db (configure the build first)" >&2; exit 2; }

# The plugin's translation units, as the build compiles them.
mapfile -t sources < <(/usr/bin/python3 -c '
import json, sys
for e in json.load(open(sys.argv[1])):
    f = e["file"]
    if "/src/MEMBRANE/" in f and f.endswith(".cpp"):
        print(f)' "$db" | sort -u)
[ ${#sources[@]} -gt 0 ] || { echo "static_analysis: no src/MEMBRANE sources in $db" >&2; exit 2; }
lammps_src=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' "$build/CMakeCache.txt")

run_cppcheck() {
  local out status=0
  out=$(cd "$root" && cppcheck --project="$db" --file-filter="$root/src/MEMBRANE/*" \
          -I "$lammps_src/src" -I "$lammps_src/src/BPM" --config-exclude="$lammps_src" \
          --enable=warning,style,performance,portability --std=c++17 --inline-suppr \
          --suppressions-list="$root/tests/static/cppcheck.supp" --error-exitcode=3 \
          -j "$jobs" -q --template='{file}:{line}: {severity}: {message} [{id}]' 2>&1) || status=$?
  [ -n "$out" ] && echo "$out"
  if [ $status -ne 0 ] || [ -n "$out" ]; then
    echo "static_analysis: cppcheck: $(grep -c ': \(error\|warning\|style\|performance\|portability\|information\):' <<<"$out") finding(s)"
    return 1
  fi
  echo "static_analysis: cppcheck: ${#sources[@]} files, no findings"
}

run_clang_tidy() {
  local log status=0
  log=$(mktemp)
  # one clang-tidy per file, $jobs at a time; --quiet drops the "N warnings suppressed" noise
  printf '%s\n' "${sources[@]}" |
    xargs -P "$jobs" -n 1 clang-tidy-14 -p "$build" --quiet --config-file="$root/.clang-tidy" \
      >"$log" 2>&1 || status=$?
  # clang-tidy prints "N warnings generated." for warnings in system headers it then hides
  grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter|^Error while processing' "$log"
  local findings
  findings=$(grep -c -E '(warning|error): .*\[[a-z0-9.,-]+\]$' "$log")
  rm -f "$log"
  if [ $status -ne 0 ] || [ "$findings" -ne 0 ]; then
    echo "static_analysis: clang-tidy: $findings finding(s)"
    return 1
  fi
  echo "static_analysis: clang-tidy: ${#sources[@]} files, no findings"
}

case "$tool" in
  cppcheck) run_cppcheck ;;
  clang-tidy) run_clang_tidy ;;
  all) rc=0; run_cppcheck || rc=1; run_clang_tidy || rc=1; exit $rc ;;
  *) sed -n '3,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 2 ;;
esac
