#!/bin/sh
# Fig. 5: run the deck into examples/fig5/results and make the figure there.
#   ./run.sh            quick variant, 1 rank
#   ./run.sh full 8     full variant on 8 ranks (mpirun)
# LMP (default build/lmp), PYTHON (default /usr/bin/python3) and MPIRUN may be set.
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mode=${1:-quick}
np=${2:-1}
LMP=${LMP:-$root/build/lmp}
PYTHON=${PYTHON:-/usr/bin/python3}
mkdir -p "$here/results"
cd "$here/results"
if [ "$np" -gt 1 ]; then
  ${MPIRUN:-mpirun} --allow-run-as-root --oversubscribe -np "$np" "$LMP" -in "$here/in.fig5" \
    -var mode "$mode" -var membrane_dir "$root/potentials" -log log.lammps
else
  "$LMP" -in "$here/in.fig5" -var mode "$mode" -var membrane_dir "$root/potentials" -log log.lammps
fi
PYTHONPATH="$root/tools${PYTHONPATH:+:$PYTHONPATH}" "$PYTHON" -m membrane.figures "$root/examples" \
  --only fig5 --variant "$mode"
