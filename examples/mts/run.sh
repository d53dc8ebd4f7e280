#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Multiple time stepping against the plain integration: the quick figures with
# bond_style membrane/beam every K (-var membrane_beam_every K) over the seeds of the committed
# ensembles (examples/figN/results/ensemble, every 1), then each number compared
# (python3 -m membrane.stats.ensemble_compare: the test ensemble's mean in the reference's 95% CI,
# Welch's t test, the paired differences of the same seeds).
#   sh examples/mts/run.sh [K] [FIGURES]      (default: 4, all six; ~40 core-minutes for K = 4)
# writes examples/mts/results/everyK/<fig>/<fig>.json (the ensembles) and
# examples/mts/results/everyK/compare.md. Runs go to the cache folder of run_figure.sh.
set -eu
k=${1:-4}
figures=${2:-"fig1 fig2 fig3 fig4 fig5 fig6"}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seeds="4928459 11 22 33 44 55 66 77"
out=$here/results/every$k
mkdir -p "$out"
for fig in $figures; do
  sh "$root/examples/run_figure.sh" "$fig" quick 1 --seeds "$seeds" --out "$out" \
    -var membrane_beam_every "$k"
  rm -rf "$out/$fig/seeds"    # each member's figure: kept in the run folders, not here
done
{
  echo "# bond_style membrane/beam every $k against every 1: the quick figures"
  echo
  echo "Made by \`sh examples/mts/run.sh $k\`; reference: examples/figN/results/ensemble."
  for fig in $figures; do
    echo
    echo "## $fig"
    echo
    PYTHONPATH="$root/tools" "${PYTHON:-/usr/bin/python3}" -m membrane.stats.ensemble_compare \
      "$root/examples/$fig/results/ensemble/$fig.json" "$out/$fig/$fig.json" \
      --ref-name "every 1" --test-name "every $k"
  done
} >"$out/compare.md"
echo "examples/mts/run.sh: $out/compare.md"
