#!/bin/sh
# Run the deck of one figure into examples/<fig>/results and make the figure there.
#   examples/run_figure.sh fig2             quick variant, 1 rank
#   examples/run_figure.sh fig4 full 8      full variant on 8 ranks (mpirun)
# Each examples/figN/run.sh calls this with its own name.
# Environment (for a copy of examples/ outside the repository, set the first three):
#   LMP                  the lmp with the MEMBRANE styles (default: build/lmp of the repository)
#   MEMBRANE_TOOLS       the folder that holds the Python package membrane (default: tools/)
#   MEMBRANE_POTENTIALS  the folder of the parameter files, paper.membrane (default: potentials/)
#   PYTHON (default /usr/bin/python3), MPIRUN (default mpirun)
set -e
examples=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$examples/.." && pwd)
fig=${1:?usage: run_figure.sh figN [quick|full] [ranks]}
mode=${2:-quick}
np=${3:-1}
here="$examples/$fig"
say() { echo "run_figure.sh $fig $mode: $*" >&2; }
[ -f "$here/in.$fig" ] || { echo "run_figure.sh: no deck $here/in.$fig" >&2; exit 1; }
LMP=${LMP:-$root/build/lmp}
tools=${MEMBRANE_TOOLS:-$root/tools}
potentials=${MEMBRANE_POTENTIALS:-$root/potentials}
PYTHON=${PYTHON:-/usr/bin/python3}
command -v "$LMP" >/dev/null 2>&1 || {
  say "no lmp at $LMP: set LMP to the lmp with the MEMBRANE styles (build/lmp of the repository)"
  exit 1
}
[ -f "$tools/membrane/figures.py" ] || {
  say "no Python package membrane in $tools: set MEMBRANE_TOOLS to the repository's tools/"
  exit 1
}
[ -f "$potentials/paper.membrane" ] || {
  say "no paper.membrane in $potentials: set MEMBRANE_POTENTIALS to the repository's potentials/"
  exit 1
}
mkdir -p "$here/results"
cd "$here/results"
say "stage 1 of 2: running in.$fig on $np rank(s) into $here/results (thermo: cpuremain = time left)"
set -- "$LMP" -in "$here/in.$fig" -var mode "$mode" -var membrane_dir "$potentials" \
  -log log.lammps
if [ "$np" -gt 1 ]; then
  ${MPIRUN:-mpirun} --allow-run-as-root --oversubscribe -np "$np" "$@"
else
  "$@"
fi
say "stage 2 of 2: making the figure ($PYTHON -m membrane.figures)"
PYTHONPATH="$tools${PYTHONPATH:+:$PYTHONPATH}" "$PYTHON" -m membrane.figures "$examples" \
  --only "$fig" --variant "$mode"
say "done: $here/results"
