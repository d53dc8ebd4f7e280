# Benchmarks: MEMBRANE styles side by side with the stock LAMMPS styles they replace,
# run by bench/run.sh (./membrane bench). They print ratios; none is a timed test.
#   bench_beam.sh     bond_style membrane/beam vs bpm/rotational, W = 80 sheet
#   bench_contact.sh  pair_style membrane/contact vs granular hertz/material, 2e4 spheres
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS membraneplugin
  USES_TERMINAL
  COMMENT "MEMBRANE benchmarks")
