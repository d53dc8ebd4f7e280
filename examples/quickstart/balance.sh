#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# The quickstart's energy balance over seeds (issue 31, item 11; results/balance.md): the deck
# run on each seed in turn (one at a time, MEMBRANE_NP ranks, default 2), plot.sh on each run,
# then one table row per seed: the largest |W_ext - sum E|/W_ext over the thermo rows (W_ext
# > 1: energy.json of plot.sh, the progress line's v_balance_rel), its step, the final one,
# LAMMPS's Loop time and CPU use, and whether the row meets the criterion (<= 1 %).
#
#   examples/quickstart/balance.sh [OUT] [lmp arguments ...]     (default OUT:
#                                     build/quickstart-balance; SEEDS="4928459 1111 2222 3333")
#   SEEDS=1111 MEMBRANE_NP=1 examples/quickstart/balance.sh /tmp/b -var quick 1
#
# MEMBRANE_LMP: the LAMMPS binary (default build/lmp). Writes OUT/sSEED/ (log.lammps, the
# plots) and OUT/balance.txt (the table).
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/build/quickstart-balance}
[ $# -gt 0 ] && shift
lmp=${MEMBRANE_LMP:-$root/build/lmp}
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
seeds=${SEEDS:-4928459 1111 2222 3333}
mkdir -p "$out"
out=$(cd "$out" && pwd)
for s in $seeds; do
  d="$out/s$s"
  mkdir -p "$d"
  (cd "$d" && mpirun -np "${MEMBRANE_NP:-2}" --oversubscribe "$lmp" -in "$here/in.quickstart" \
     -var membrane_dir "$root/potentials" -var seed "$s" -log log.lammps -screen none "$@")
  "$here/plot.sh" "$d" > "$d/plot.txt"
done
/usr/bin/python3 - "$out" "$seeds" <<'EOF' | tee "$out/balance.txt"
import json
import re
import sys

out, seeds = sys.argv[1], sys.argv[2].split()
print("| seed | max |W_ext - sum E|/W_ext | at step | final | <= 1 % | Loop time | CPU use |")
print("|---|---|---|---|---|---|---|")
for s in seeds:
    d = f"{out}/s{s}"
    summary = json.load(open(f"{d}/energy.json"))["summary"]
    log = open(f"{d}/log.lammps").read()
    loop = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", log, re.M)[-1]
    cpu = re.findall(r"^(\S+)% CPU use with", log, re.M)[-1]
    worst = summary["max_abs_relative_residual"]
    print(f"| {s} | {100 * worst:.3g} % | {summary['step_of_max']:.0f} | "
          f"{100 * summary['final_relative_residual']:.3g} % | "
          f"{'yes' if worst <= 0.01 else 'no'} | {float(loop[0]):.1f} s ({loop[1]} ranks, "
          f"{loop[2]} steps) | {cpu} % |")
EOF
