#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Unpack and build the pinned LAMMPS once, cached outside the work tree.
#
# Usage: build_lammps.sh
#   Prints the install prefix on stdout (it holds bin/lmp, lib/liblammps.so,
#   lib/cmake/LAMMPS and a file 'source-dir' naming the unpacked source tree).
#
# Environment:
#   MEMBRANE_CACHE     cache root (default ${XDG_CACHE_HOME:-$HOME/.cache}/membrane)
#   LAMMPS_SOURCE_DIR  use this unpacked LAMMPS tree instead of the pinned tarball
#   LAMMPS_TARBALL     use this tarball (checked against the pinned SHA-256)
#   MEMBRANE_JOBS      parallel build jobs (default: nproc)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
log() { echo "build_lammps: $*" >&2; }

cache=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}
jobs=${MEMBRANE_JOBS:-$(nproc)}
readonly LAMMPS_VERSION_TAG="20250204"

# The configuration: changing any of it changes the cache key.
lammps_options=(
  -D CMAKE_BUILD_TYPE=Release
  -D BUILD_SHARED_LIBS=on
  -D BUILD_MPI=on
  -D BUILD_OMP=on
  -D BUILD_TOOLS=off
  -D ENABLE_TESTING=off
  -D LAMMPS_SIZES=smallbig
  -D FFT=FFTW3
  -D WITH_PNG=on
  -D WITH_JPEG=on
  -D WITH_GZIP=on
  -D PKG_PLUGIN=on
  -D PKG_MOLECULE=on
  -D PKG_GRANULAR=on
  -D PKG_BPM=on
  -D PKG_KSPACE=on
  -D PKG_EXTRA-FIX=on
  -D PKG_EXTRA-COMPUTE=on
  -D PKG_EXTRA-MOLECULE=on
  -D PKG_OPENMP=on
)

if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  src=$(cd "$LAMMPS_SOURCE_DIR" && pwd)
  [ -f "$src/cmake/CMakeLists.txt" ] || { log "LAMMPS_SOURCE_DIR=$src has no cmake/CMakeLists.txt"; exit 1; }
  srckey=$(printf '%s' "$src" | sha256sum | cut -c1-12)
else
  tarball=$("$here/fetch_lammps.sh" "$cache/download")
  src="$cache/src/lammps-$LAMMPS_VERSION_TAG"
  if [ ! -f "$src/.unpacked" ]; then
    log "unpacking $tarball"
    rm -rf "$src" "$src.tmp"; mkdir -p "$src.tmp"
    tar -xJf "$tarball" -C "$src.tmp" --strip-components=1
    touch "$src.tmp/.unpacked"; mv "$src.tmp" "$src"
  fi
  srckey="pinned"
fi

key=$(printf '%s\n' "$LAMMPS_VERSION_TAG" "$srckey" "${lammps_options[@]}" "$(c++ --version | head -n1)" \
      | sha256sum | cut -c1-16)
build="$cache/build/lammps-$LAMMPS_VERSION_TAG-$key"
prefix="$cache/install/lammps-$LAMMPS_VERSION_TAG-$key"

if [ -f "$prefix/.complete" ]; then
  echo "$prefix"; exit 0
fi

launcher=()
command -v ccache >/dev/null && launcher=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache)

log "configuring LAMMPS in $build"
cmake -S "$src/cmake" -B "$build" -G "Unix Makefiles" "${lammps_options[@]}" "${launcher[@]}" \
  -D CMAKE_INSTALL_PREFIX="$prefix" \
  -D CMAKE_INSTALL_LIBDIR=lib \
  -D CMAKE_INSTALL_RPATH="$prefix/lib" \
  -D CMAKE_BUILD_WITH_INSTALL_RPATH=off >&2
log "building LAMMPS with $jobs jobs (about 7 minutes on 2 cores when cold)"
cmake --build "$build" -j "$jobs" >&2
cmake --install "$build" >&2
printf '%s\n' "$src" > "$prefix/source-dir"
printf '%s\n' "$build" > "$prefix/build-dir"

# The lmp handed out must load its own liblammps (a system liblammps.so.0 has the same soname).
# (ldd's output is taken whole first: with pipefail, `ldd | grep -q` fails when grep exits
# before ldd has written everything, as it did once right after a build)
deps=$(ldd "$prefix/bin/lmp")
if ! grep -q "$prefix/lib/liblammps" <<<"$deps"; then
  log "$prefix/bin/lmp does not resolve liblammps from $prefix/lib:"; echo "$deps" >&2; exit 1
fi
help=$("$prefix/bin/lmp" -h)
for pkg in PLUGIN BPM GRANULAR MOLECULE KSPACE OPENMP; do
  grep -qw "$pkg" <<<"$help" || { log "lmp -h does not list package $pkg"; exit 1; }
done
touch "$prefix/.complete"
echo "$prefix"
