# SPDX-License-Identifier: GPL-2.0-only
# The benchmark harness (bench/run.sh -> bench/bench.py --tiny) on tiny systems, so that it
# does not rot; no timing is asserted. Writes only to a pytest temporary directory.
set(_env "MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp;MEMBRANE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MEMBRANE_MPIEXEC=${MPIEXEC_EXECUTABLE}")
add_test(NAME bench.harness
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_harness.py)
set_tests_properties(bench.harness PROPERTIES LABELS "bench;mpi" ENVIRONMENT "${_env}"
                     TIMEOUT 900)
add_test(NAME bench.cost_model
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_cost_model.py)
set_tests_properties(bench.cost_model PROPERTIES LABELS "bench" ENVIRONMENT "${_env}")
add_test(NAME bench.report
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_report.py)
set_tests_properties(bench.report PROPERTIES LABELS "bench" ENVIRONMENT "${_env}")
add_test(NAME bench.log
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_log.py)
set_tests_properties(bench.log PROPERTIES LABELS "bench" ENVIRONMENT "${_env}")
