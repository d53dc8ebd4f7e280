#!/bin/sh
# Run the deck of one figure into examples/<fig>/results and make the figure there.
#   examples/run_figure.sh fig2             quick variant, 1 rank
#   examples/run_figure.sh fig4 full 8      full variant on 8 ranks (mpirun)
# Each examples/figN/run.sh calls this with its own name.
# LMP (default build/lmp), PYTHON (default /usr/bin/python3) and MPIRUN may be set.
set -e
examples=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$examples/.." && pwd)
fig=${1:?usage: run_figure.sh figN [quick|full] [ranks]}
mode=${2:-quick}
np=${3:-1}
here="$examples/$fig"
[ -f "$here/in.$fig" ] || { echo "run_figure.sh: no deck $here/in.$fig" >&2; exit 1; }
LMP=${LMP:-$root/build/lmp}
PYTHON=${PYTHON:-/usr/bin/python3}
mkdir -p "$here/results"
cd "$here/results"
set -- "$LMP" -in "$here/in.$fig" -var mode "$mode" -var membrane_dir "$root/potentials" \
  -log log.lammps
if [ "$np" -gt 1 ]; then
  ${MPIRUN:-mpirun} --allow-run-as-root --oversubscribe -np "$np" "$@"
else
  "$@"
fi
PYTHONPATH="$root/tools${PYTHONPATH:+:$PYTHONPATH}" "$PYTHON" -m membrane.figures "$examples" \
  --only "$fig" --variant "$mode"
