# SPDX-License-Identifier: GPL-2.0-only
# Benchmarks: MEMBRANE styles side by side with the stock LAMMPS styles they replace, run by
# bench/run.sh (./membrane bench, or the "bench" target), which writes bench/results.md and
# bench/results.json. None is a timed test; tests/bench runs the harness with --tiny.
#   bench.py             the command line (main): runs the cases, writes the results
#   bench_harness.py     running decks (Runner), parsing logs, statistics, the machine
#   bench_cases.py       cases beam, contact, crumple, scaling, parallel; sizes and targets
#   bench_parallel.py    cases hybrid (MPI x OpenMP), costmodel, profile (perf)
#   cost_model.py        the cluster cost model (M1-M4), tested in tests/bench
#   bench_report.py      results.md: the numbers and rows of the template results.md.in (the prose)
#   in.ghosts            ghost counts and ghost communication time of a dense packing
#   in.beam*             membrane/beam vs bpm/rotational, deformed W = 80 sheet
#   in.contact.*         membrane/contact vs granular hertz/material and gran/hooke, 2e4 spheres
#   in.crumple.*         the quickstart step mix vs the closest stock set-up, same crumpled state
#   profile.sh           callgrind instruction profiles of small cases
#   bench_reader.py      membrane.mda's dump reader vs the old parser (in.reader: 100 frames, W = 80)
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS membraneplugin
  USES_TERMINAL
  COMMENT "MEMBRANE benchmarks")
