#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# The C++ of the tree is clang-formatted with the committed .clang-format: every *.h and *.cpp
# under src/, tests/ and bench/. Lists the files that are not; exits non-zero if any.
#   check_format.sh SOURCE_DIR [CLANG_FORMAT]
set -u
root=$1
clang_format=${2:-clang-format}
cd "$root" || exit 2
status=0
count=0
for f in $(find src tests bench -name '*.h' -o -name '*.cpp' | sort); do
  count=$((count + 1))
  if ! "$clang_format" --style=file --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "check_format: $f is not clang-formatted (clang-format -i $f)"
    status=1
  fi
done
[ $status -eq 0 ] && echo "check_format: $count files, all formatted"
exit $status
