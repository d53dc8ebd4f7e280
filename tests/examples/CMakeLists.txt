# SPDX-License-Identifier: GPL-2.0-only
# The examples' decks and figure commands run through build/lmp in their quick variants
# (helpers: tests/common/lmp_decks.py).
# membrane_example_test(<name> <labels> <timeout s>): pytest over test_<name>.py of the
# folder as <folder>.<name> (also used by tests/reliability)
function(membrane_example_test name labels timeout)
  get_filename_component(_folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(_env MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp MEMBRANE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
           MEMBRANE_MPIEXEC=${MPIEXEC_EXECUTABLE})
  add_test(NAME ${_folder}.${name}
           COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(${_folder}.${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${_env}"
                       TIMEOUT ${timeout})
endfunction()

membrane_example_test(potentials "examples" 600)
membrane_example_test(thermo_include "examples" 300)
membrane_example_test(integrator_include "examples" 600)
membrane_example_test(params_record "examples" 600)
membrane_example_test(calibration "examples" 900)
membrane_example_test(quickstart "examples" 1200)
foreach(_fig fig1 fig2 fig3 fig4 fig5 fig6)
  membrane_example_test(${_fig} "examples" 900)
endforeach()
membrane_example_test(run_figure "examples" 900)
membrane_example_test(quasistatic "examples" 900)
membrane_example_test(unfold "examples" 1200)
# every deck's quick variant under -sf omp, 1 and 2 threads, against the plain run
if(MEMBRANE_WITH_OPENMP)
  membrane_example_test(omp_decks "examples;omp" 900)
endif()
