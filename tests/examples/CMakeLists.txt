# Decks run through build/lmp: -in, stdin and mpirun; quick variants of the examples.
set(_env "MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp;MEMBRANE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MEMBRANE_MPIEXEC=${MPIEXEC_EXECUTABLE}")

# membrane_example_test(<name> <labels> <timeout s>): pytest over test_<name>.py as examples.<name>
function(membrane_example_test name labels timeout)
  add_test(NAME examples.${name}
           COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(examples.${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${_env}"
                       TIMEOUT ${timeout})
endfunction()

membrane_example_test(entry_points "examples;mpi" 600)
membrane_example_test(potentials "examples" 600)
membrane_example_test(calibration "examples" 900)
membrane_example_test(quickstart "examples" 1200)
foreach(_fig fig1 fig2 fig3 fig4 fig5 fig6)
  membrane_example_test(${_fig} "examples" 900)
endforeach()
membrane_example_test(restart "examples;mpi" 600)
membrane_example_test(mpi_quickstart "examples;mpi" 600)
membrane_example_test(bad_input "examples" 600)
membrane_example_test(invariants "examples" 600)
membrane_example_test(usability "examples" 600)
membrane_example_test(run_figure "examples" 900)
