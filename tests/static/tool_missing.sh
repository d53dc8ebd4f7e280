#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# A static check whose tool is not installed: fails when MEMBRANE_REQUIRE_TOOLS=1 (CI sets it,
# .ci/run), is skipped (exit 77, ctest's SKIP_RETURN_CODE) otherwise.
#   tool_missing.sh TOOL
echo "static: $1 is not installed (tools/setup/install_packages.sh installs it)"
if [ "${MEMBRANE_REQUIRE_TOOLS:-0}" = 1 ]; then
  echo "static: MEMBRANE_REQUIRE_TOOLS=1: failing"
  exit 1
fi
exit 77
