#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Fetch the pinned LAMMPS source tarball ("4 Feb 2025", Debian 13 source package
# lammps 20250204+dfsg.1) and check its SHA-256.
#
# Usage: fetch_lammps.sh DEST_DIR
#   Prints the path of the verified tarball on stdout.
#
# Order of sources:
#   1. $LAMMPS_TARBALL (a path to the .orig.tar.xz), if set;
#   2. an already verified copy in DEST_DIR;
#   3. apt's source mechanism, with deb-src entries for Debian 13 derived at run
#      time from the Debian mirrors this machine's apt already uses, in a private
#      apt configuration and state directory (the system's apt sources are not
#      touched and no mirror host is written anywhere in this repository).
set -euo pipefail

readonly LAMMPS_DEB_VERSION="20250204+dfsg.1-2"
readonly LAMMPS_TARBALL_NAME="lammps_20250204+dfsg.1.orig.tar.xz"
readonly LAMMPS_SHA256="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"
readonly DEBIAN_SUITE="trixie"   # Debian 13

dest=${1:?usage: fetch_lammps.sh DEST_DIR}
mkdir -p "$dest"

log() { echo "fetch_lammps: $*" >&2; }

verify() { # file -> 0 if the checksum matches
  [ -f "$1" ] && echo "$LAMMPS_SHA256  $1" | sha256sum --check --status
}

if [ -n "${LAMMPS_TARBALL:-}" ]; then
  verify "$LAMMPS_TARBALL" || { log "LAMMPS_TARBALL=$LAMMPS_TARBALL does not have SHA-256 $LAMMPS_SHA256"; exit 1; }
  echo "$LAMMPS_TARBALL"; exit 0
fi

target="$dest/$LAMMPS_TARBALL_NAME"
if verify "$target"; then echo "$target"; exit 0; fi
rm -f "$target"

command -v apt-get >/dev/null || {
  log "no apt-get here: download the LAMMPS 4Feb2025 release (stable_4Feb2025 on GitHub, or lammps.org)"
  log "and set LAMMPS_TARBALL=path/to/tarball or LAMMPS_SOURCE_DIR=path/to/unpacked/lammps"
  exit 1
}

# Collect the Debian archive URIs the system already uses (deb822 and one-line formats).
uris=$(
  {
    for f in /etc/apt/sources.list.d/*.sources; do
      [ -f "$f" ] || continue
      awk 'BEGIN{RS=""; FS="\n"} /(^|\n)Types:[^\n]*deb/ {
             for (i=1;i<=NF;i++) if ($i ~ /^URIs:/) { sub(/^URIs:[ \t]*/,"",$i); print $i } }' "$f"
    done
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
      [ -f "$f" ] || continue
      awk '$1=="deb" { for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) { print $i; break } }' "$f"
    done
  } | tr ' ' '\n' | grep -E '/debian/?$' | grep -v security | sort -u
)
[ -n "$uris" ] || { log "found no Debian archive in the apt sources of this machine"; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/etc/apt/sources.list.d" "$work/etc/apt/preferences.d" "$work/etc/apt/apt.conf.d" \
         "$work/state/lists/partial" "$work/cache/archives/partial"
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
for u in $uris; do
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: %s\n\n' \
    "$u" "$DEBIAN_SUITE" "$keyring" >> "$work/etc/apt/sources.list.d/membrane-src.sources"
done
aptopts=(-o "Dir::Etc=$work/etc/apt" -o "Dir::Etc::sourcelist=/dev/null"
         -o "Dir::Etc::sourceparts=$work/etc/apt/sources.list.d"
         -o "Dir::State=$work/state" -o "Dir::Cache=$work/cache"
         -o "Debug::NoLocking=1" -o "APT::Sandbox::User=root")

log "updating a private apt index for $DEBIAN_SUITE sources"
apt-get "${aptopts[@]}" update >&2 || log "apt-get update reported errors (continuing)"
# The .dsc may be missing on the mirror while the tarball is there: apt may exit non-zero
# with the tarball downloaded. What counts is the tarball and its checksum.
(cd "$dest" && apt-get "${aptopts[@]}" source --download-only "lammps=$LAMMPS_DEB_VERSION" >&2) \
  || log "apt-get source exited non-zero (checking for the tarball anyway)"
if ! verify "$target"; then
  # Fall back to the URI apt prints for the tarball.
  uri=$(cd "$dest" && apt-get "${aptopts[@]}" source --print-uris "lammps=$LAMMPS_DEB_VERSION" 2>/dev/null \
        | awk -v n="$LAMMPS_TARBALL_NAME" '$2==n {gsub(/\x27/,"",$1); print $1}' | head -n1)
  if [ -n "$uri" ]; then
    /usr/lib/apt/apt-helper "${aptopts[@]}" download-file "$uri" "$target" "SHA256:$LAMMPS_SHA256" >&2 || true
  fi
fi
rm -f "$dest"/*.dsc "$dest"/*.debian.tar.* 2>/dev/null || true
verify "$target" || { log "could not get $LAMMPS_TARBALL_NAME with SHA-256 $LAMMPS_SHA256"; exit 1; }
echo "$target"
