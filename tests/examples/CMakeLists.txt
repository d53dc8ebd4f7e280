# Decks run through build/lmp: -in, stdin and mpirun; quick variants of the examples.
set(_env "MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp;MEMBRANE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MEMBRANE_MPIEXEC=${MPIEXEC_EXECUTABLE}")
add_test(NAME examples.entry_points
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_entry_points.py)
set_tests_properties(examples.entry_points PROPERTIES LABELS "examples;mpi" ENVIRONMENT "${_env}")
add_test(NAME examples.potentials
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_potentials.py)
set_tests_properties(examples.potentials PROPERTIES LABELS "examples" ENVIRONMENT "${_env}")
add_test(NAME examples.quickstart
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_quickstart.py)
set_tests_properties(examples.quickstart PROPERTIES LABELS "examples" ENVIRONMENT "${_env}"
                     TIMEOUT 1200)
foreach(_fig fig4 fig5 fig6)
  add_test(NAME examples.${_fig}
           COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_fig}.py)
  set_tests_properties(examples.${_fig} PROPERTIES LABELS "examples" ENVIRONMENT "${_env}"
                       TIMEOUT 900)
endforeach()
foreach(_fig fig1 fig2 fig3)
  add_test(NAME examples.${_fig}
           COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_fig}.py)
  set_tests_properties(examples.${_fig} PROPERTIES LABELS "examples" ENVIRONMENT "${_env}"
                       TIMEOUT 600)
endforeach()
add_test(NAME examples.restart
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py)
set_tests_properties(examples.restart PROPERTIES LABELS "examples;mpi" ENVIRONMENT "${_env}"
                     TIMEOUT 600)
add_test(NAME examples.mpi_quickstart
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_quickstart.py)
set_tests_properties(examples.mpi_quickstart PROPERTIES LABELS "examples;mpi" ENVIRONMENT "${_env}"
                     TIMEOUT 600)
add_test(NAME examples.bad_input
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.py)
set_tests_properties(examples.bad_input PROPERTIES LABELS "examples" ENVIRONMENT "${_env}"
                     TIMEOUT 600)
add_test(NAME examples.invariants
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_invariants.py)
set_tests_properties(examples.invariants PROPERTIES LABELS "examples" ENVIRONMENT "${_env}"
                     TIMEOUT 600)
