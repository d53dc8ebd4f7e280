#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Runs shellcheck over every shell script of the tree (files whose first line is a sh or bash
# shebang, outside build trees and .git). Exits non-zero on any finding.
#   check_shell.sh SOURCE_DIR [SHELLCHECK]
set -u
root=$1
shellcheck=${2:-shellcheck}
cd "$root" || exit 2
scripts=$(find . -path ./.git -prune -o -path './build*' -prune -o -type f -print | sort |
  while read -r f; do
    head -n 1 "$f" 2>/dev/null | grep -qE '^#!.*/(env )?(ba)?sh( |$)' && echo "$f"
  done)
[ -n "$scripts" ] || { echo "check_shell: no shell scripts found"; exit 2; }
# shellcheck disable=SC2086 # one argument per script (no script name has a space)
if "$shellcheck" --external-sources $scripts; then
  echo "check_shell: $(echo "$scripts" | wc -l) scripts, no findings"
else
  exit 1
fi
