#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Install the Debian packages MEMBRANE needs, only those that are missing.
# Needs root (or sudo) when something is missing; does nothing otherwise.
set -euo pipefail
packages=(
  cmake g++ make pkg-config ccache xz-utils
  libopenmpi-dev openmpi-bin
  libfftw3-dev libpng-dev libjpeg-dev zlib1g-dev
  libgtest-dev libgmock-dev libyaml-dev
  python3 python3-pytest python3-numpy python3-scipy python3-matplotlib python3-mdanalysis
  clang-format
  # the static checks (ctest label static): missing ones fail the suite when
  # MEMBRANE_REQUIRE_TOOLS=1 (CI), are skipped otherwise
  cppcheck clang-tidy-14 shellcheck pyflakes3
)
missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_packages: installing ${missing[*]}" >&2
sudo=()
[ "$(id -u)" -eq 0 ] || sudo=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update >&2 || true
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}" >&2
