# SPDX-License-Identifier: GPL-2.0-only
# pytest over tools/ (Debian's interpreter: it has numpy, scipy, MDAnalysis).
add_test(NAME python.tools
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.tools PROPERTIES LABELS "python"
  ENVIRONMENT "MEMBRANE_BUILD_DIR=${CMAKE_BINARY_DIR};MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp")
