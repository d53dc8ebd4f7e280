# SPDX-License-Identifier: GPL-2.0-only
# sanitize.styles (label sanitize): a second, sanitized build tree of the same source
# (${CMAKE_BINARY_DIR}/sanitize, MEMBRANE_SANITIZE=address,undefined) whose unit and style
# tests must pass with no sanitizer report. A cold sanitized build takes several minutes,
# so the test is skipped unless MEMBRANE_TEST_SANITIZE is ON here or =1 in the environment
# (.ci/run sets it): MEMBRANE_TEST_SANITIZE=1 ctest -L sanitize
option(MEMBRANE_TEST_SANITIZE "Run the sanitized build's tests (ctest label sanitize) by default" OFF)
if(NOT MEMBRANE_SANITIZE)    # not from inside the sanitized tree itself
  add_test(NAME sanitize.styles
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sanitized.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/sanitize ${LAMMPS_ROOT} ${MEMBRANE_TEST_SANITIZE})
  set_tests_properties(sanitize.styles PROPERTIES LABELS "sanitize" SKIP_RETURN_CODE 77
                       TIMEOUT 3600 PROCESSORS 2)
endif()
