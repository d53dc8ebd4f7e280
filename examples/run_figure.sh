#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Run the deck of one figure and make the figure.
#   examples/run_figure.sh fig2                    quick variant, 1 rank, in examples/fig2/quick/results
#                                                  (ignored by git; the committed results/ untouched)
#   examples/run_figure.sh fig4 full 8             full variant on 8 ranks (mpirun), as a long run
#   examples/run_figure.sh fig6 full 2 --resume    go on from the newest checkpoint of that run
# Options (after figN [mode] [ranks]):
#   --resume          continue the run of these arguments from its newest checkpoint (a run that
#                     finished is not run again: only its figures are made)
#   --checkpoint N    restart files every N steps (default: about 10 minutes of wall time, from
#                     the measured cost below; long runs only)
#   --figures "A B"   the figures to make from this run (default: figN; fig6's run also makes
#                     fig4's W = 40 curve and fig5, the same schedule)
#   --out DIR         long runs: the figures go to DIR/<fig>/ (default examples/<fig>/results/<mode>)
#   --with RUN        long runs: the figures also read the stitched log of the run folder RUN (a
#                     path, or a name under the runs folder below) as a further width: fig4 of
#                     W = 80 with --with fig6-full adds the W = 40 curve of the fig6 run
#   --seeds "S1 S2.." an ensemble: one run per seed (-var seed S, each in its own folder, no
#                     checkpoints), each member's figure in OUT/seeds/seed-S/<fig>/, and the
#                     ensemble's numbers (mean, 95% CI; python3 -m membrane.stats.ensemble) in OUT/
#                     (OUT = --out DIR/<fig>, default examples/<fig>/results/ensemble); fig4
#                     also the runs' curves on one grid, OUT/curves.json, drawn in OUT/fig4.png
#                     (python3 -m membrane.workflow.runs curves)
#   -var NAME VALUE   passed to lmp (part of the run folder's name)
#   LAMMPS switches   passed to lmp as they are (not part of the run folder's name): -sf/-suffix
#                     STYLE, -pk/-package STYLE ARGS... (up to the next argument that starts
#                     with -), -nocite, -nonbuf, -echo WHERE, -screen FILE, e.g.
#                     examples/run_figure.sh fig6 quick -sf omp -pk omp 2
# Long runs (mode full, or --resume, or --checkpoint) run in a folder outside the work tree,
#   ${MEMBRANE_RUNS:-${XDG_CACHE_HOME:-~/.cache}/membrane/runs}/figN-<mode>[-NAME-VALUE...],
# with checkpoints (the deck's -var checkpoint: restart.a/restart.b, restart.end at the end), a
# log per continuation (log.resume<K>.lammps) and cmd.txt (every command, where it resumed, wall
# times; paths relative to the repository, or $MEMBRANE_RUNS/...); the figures are made from the stitched logs and dumps (python3 -m membrane.workflow.runs) into
# examples/figN/results/<mode>/ with the stitched log (log.lammps.gz) and cmd.txt beside them.
# Each examples/figN/run.sh calls this with its own name.
# Environment (for a copy of examples/ outside the repository, set the first three):
#   LMP                  the lmp with the MEMBRANE styles (default: build/lmp of the repository)
#   MEMBRANE_TOOLS       the folder that holds the Python package membrane (default: tools/)
#   MEMBRANE_POTENTIALS  the folder of the parameter files, paper.membrane (default: potentials/)
#   PYTHON (default /usr/bin/python3), MPIRUN (default mpirun), MEMBRANE_RUNS (see above)
set -e
examples=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$examples/.." && pwd)
usage="usage: run_figure.sh figN [quick|full] [ranks] [--resume] [--checkpoint N] [--figures \"figA figB\"] [--out DIR] [--with RUN]... [--seeds \"S1 S2 ...\"] [-var NAME VALUE]... [-sf STYLE] [-pk STYLE ARGS...] [-nocite] [-nonbuf] [-echo WHERE] [-screen FILE]"
fig=${1:?$usage}
shift
mode=quick
np=1
case "${1:-}" in quick | full) mode=$1; shift ;; esac
case "${1:-}" in [0-9]*) np=$1; shift ;; esac
resume=0
checkpoint=
figures=$fig
outroot=
seeds=
with=
vars=
switches= # LAMMPS command-line switches, passed through to lmp
tag=
while [ $# -gt 0 ]; do
  case "$1" in
    --resume) resume=1 ;;
    --checkpoint) checkpoint=${2:?--checkpoint needs a number of steps}; shift ;;
    --figures) figures=${2:?--figures needs a list of figures}; shift ;;
    --out) outroot=${2:?--out needs a folder}; shift ;;
    --seeds) seeds=${2:?--seeds needs a list of seeds}; shift ;;
    --with) with="$with ${2:?--with needs a run folder}"; shift ;;
    -var)
      [ $# -ge 3 ] || { echo "run_figure.sh: -var needs a name and a value" >&2; exit 1; }
      vars="$vars -var $2 $3"
      tag="$tag-$2-$(echo "$3" | tr -c 'A-Za-z0-9.\n' '_')"
      shift 2 ;;
    -sf | -suffix | -echo | -screen)
      [ $# -ge 2 ] || { echo "run_figure.sh: $1 needs a value" >&2; exit 1; }
      switches="$switches $1 $2"
      shift ;;
    -pk | -package)
      [ $# -ge 2 ] || { echo "run_figure.sh: $1 needs a package style (e.g. -pk omp 2)" >&2; exit 1; }
      switches="$switches $1 $2"
      shift
      while [ $# -ge 2 ]; do
        case "$2" in -*) break ;; esac
        switches="$switches $2"
        shift
      done ;;
    -nocite | -nonbuf) switches="$switches $1" ;;
    *) echo "run_figure.sh: unknown argument '$1'. $usage" >&2; exit 1 ;;
  esac
  shift
done
case "$outroot" in "" | /*) ;; *) outroot="$PWD/$outroot" ;; esac
here="$examples/$fig"
say() { echo "run_figure.sh $fig $mode: $*" >&2; }
[ -f "$here/in.$fig" ] || { echo "run_figure.sh: no deck $here/in.$fig" >&2; exit 1; }
LMP=${LMP:-$root/build/lmp}
tools=${MEMBRANE_TOOLS:-$root/tools}
potentials=${MEMBRANE_POTENTIALS:-$root/potentials}
PYTHON=${PYTHON:-/usr/bin/python3}
py() { PYTHONPATH="$tools${PYTHONPATH:+:$PYTHONPATH}" "$PYTHON" "$@"; }
command -v "$LMP" >/dev/null 2>&1 || {
  say "no lmp at $LMP: set LMP to the lmp with the MEMBRANE styles (build/lmp of the repository)"
  exit 1
}
[ -f "$tools/membrane/figures/make.py" ] || {
  say "no Python package membrane in $tools: set MEMBRANE_TOOLS to the repository's tools/"
  exit 1
}
[ -f "$potentials/paper.membrane" ] || {
  say "no paper.membrane in $potentials: set MEMBRANE_POTENTIALS to the repository's potentials/"
  exit 1
}
record= # deck writes its command line into this file, if set
relative() { # a command line with the repository's and the runs folder's paths made portable
  printf '%s\n' "$1" | sed -e "s#$root/##g" -e "s#${MEMBRANE_RUNS:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane/runs}/#\$MEMBRANE_RUNS/#g"
}
deck() { # deck LOG ARGS...: the deck in the current folder, on np ranks
  log=$1; shift
  # shellcheck disable=SC2086 # vars and switches are lists of words
  set -- "$LMP" -in "$here/in.$fig" -var mode "$mode" -var membrane_dir "$potentials" \
    -log "$log" $vars $switches "$@"
  [ -z "$record" ] || echo "$(date -Is) ${np} rank(s): $(relative "$*")" >>"$record"
  if [ "$np" -gt 1 ]; then
    ${MPIRUN:-mpirun} --allow-run-as-root --oversubscribe -np "$np" "$@"
  else
    "$@"
  fi
}
lmp_run() { # lmp_run LOG ARGS...: deck, with the command and its wall time in cmd.txt
  start=$(date +%s)
  record=cmd.txt
  deck "$@"
  echo "$(date -Is) ended, wall $(($(date +%s) - start)) s on $np rank(s)" >>cmd.txt
}

if [ -n "$seeds" ]; then
  ens=${outroot:+$outroot/$fig}
  ens=${ens:-$here/results/ensemble}
  members=
  folders= # seed-S=RUN_FOLDER of each member (the run folder that the call below makes)
  again=
  [ "$resume" = 1 ] && again=--resume
  runs=${MEMBRANE_RUNS:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane/runs}
  for s in $seeds; do
    # shellcheck disable=SC2086 # vars and switches are lists of words
    sh "$examples/run_figure.sh" "$fig" "$mode" "$np" --checkpoint 0 \
      --out "$ens/seeds/seed-$s" $vars $switches -var seed "$s" $again
    rm -f "$ens/seeds/seed-$s/$fig/$fig.png" "$ens/seeds/seed-$s/$fig/$fig.svg"
    members="$members $ens/seeds/seed-$s/$fig/$fig.json"
    folders="$folders seed-$s=$runs/$fig-$mode$tag-seed-$(echo "$s" | tr -c 'A-Za-z0-9.\n' '_')"
  done
  say "the ensemble of $(echo "$seeds" | wc -w) runs: $ens"
  # the members' curves on one grid (fig4: F/(Y_s W) against phi per W; membrane.stats.curves),
  # drawn with the numbers; a figure without curves writes none
  rm -f "$ens/curves.json"
  # shellcheck disable=SC2086 # folders is a list of NAME=FOLDER words
  py -m membrane.workflow.runs curves "$fig" "$here" "$ens" $folders --variant "$mode"
  curves=
  [ -f "$ens/curves.json" ] && curves="--curves $ens/curves.json"
  # shellcheck disable=SC2086 # members is a list of paths, curves one option or none
  py -m membrane.stats.ensemble "$fig" $members --out "$ens" $curves
  exit 0
fi

if [ "$mode" = quick ] && [ "$resume" = 0 ] && [ -z "$checkpoint" ]; then
  # into the ignored folder quick/ (.gitignore), never over the committed results/: the deck's
  # outputs in quick/results, where the figure's analysis.quick.json finds them
  mkdir -p "$here/quick/results"
  cd "$here/quick/results"
  say "stage 1 of 2: running in.$fig on $np rank(s) into $here/quick/results (thermo: cpuremain = time left)"
  deck log.lammps
  say "stage 2 of 2: making the figure ($PYTHON -m membrane.cli $fig)"
  py -m membrane.cli "$fig" "$here/quick" --variant "$mode" --analysis "$here"
  say "done: $here/quick/results (copy $fig.json and $fig.png to $here/results to commit them)"
  exit 0
fi

# ---- a long run in its folder
runs=${MEMBRANE_RUNS:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane/runs}
folder="$runs/$fig-$mode$tag"
mkdir -p "$folder"
cd "$folder"
if [ -z "$checkpoint" ]; then
  # about 10 minutes of wall time (membrane.workflow.runs.checkpoint_interval: the measured
  # cost per atom-step, the sheet's sites); W from -var W, else the full decks' W = 40
  W=$(echo "$vars" | awk '{for (i = 1; i < NF; i++) if ($i == "-var" && $(i+1) == "W") w = $(i+2)} END {print w ? w : 40}')
  checkpoint=$(py -m membrane.workflow.runs checkpoint "$W" "$np")
fi
if [ -f finished ]; then
  say "the run in $folder has finished: making its figures only"
elif [ "$resume" = 1 ] && [ -f log.lammps ]; then
  facts=$(py -m membrane.workflow.runs prepare .) || {
    say "cannot go on in $folder (see above)"
    exit 1
  }
  step=''
  log=''
  stage_from=''
  for fact in $facts; do # resume=a|b step=S log=log.resumeK.lammps stage_from=K (no eval)
    case "$fact" in
      resume=a | resume=b) resume=${fact#resume=} ;;
      step=*) step=${fact#step=} ;;
      log=log.resume*.lammps) log=${fact#log=} ;;
      stage_from=*) stage_from=${fact#stage_from=} ;;
      *) say "unexpected fact from membrane.workflow.runs prepare: $fact"; exit 1 ;;
    esac
  done
  say "resuming in $folder from restart.$resume at step $step, log $log"
  echo "$(date -Is) resuming from restart.$resume at step $step (the dumps cut before it)" >>cmd.txt
  lmp_run "$log" -var checkpoint "$checkpoint" -var resume "$resume" -var stage_from "$stage_from"
  touch finished
else
  if [ -f log.lammps ]; then
    say "$folder has a run already: add --resume to go on from its newest checkpoint, or remove the folder to start again"
    exit 1
  fi
  say "running in.$fig on $np rank(s) in $folder, checkpoints every $checkpoint steps"
  lmp_run log.lammps -var checkpoint "$checkpoint"
  touch finished
fi

say "making the figures ($figures) from the stitched logs and dumps"
py -m membrane.workflow.runs stitch . stitched >/dev/null
also=
for r in $with; do
  case "$r" in /*) ;; *) r="$runs/$r" ;; esac
  [ -f "$r/log.lammps" ] || { say "--with $r: no run folder there (no log.lammps)"; exit 1; }
  also="$also --also $r"
done
for f in $figures; do
  out=${outroot:+$outroot/$f}
  out=${out:-$examples/$f/results/$mode}
  mkdir -p "$out"
  # shellcheck disable=SC2086 # also is a list of words
  py -m membrane.workflow.runs figure "$f" . "$examples/$f" "$out" --variant "$mode" $also
  gzip -9 -n -c stitched/log.lammps >"$out/log.lammps.gz"
  cp cmd.txt "$out/cmd.txt"
done
say "done: $folder (figures in ${outroot:-examples/<fig>/results/$mode})"
