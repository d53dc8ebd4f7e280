# Benchmarks: MEMBRANE styles side by side with stock LAMMPS styles in one run
# (bench/run.sh). Nothing to compile yet beyond the plugin.
