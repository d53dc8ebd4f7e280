# SPDX-License-Identifier: GPL-2.0-only
# Doc pages: every registered style has doc/<kind>_<name>.rst with the LAMMPS sections, and
# the Examples of each page run through build/lmp (conventions: doc/README.md).
add_test(NAME docs.pages
         COMMAND ${MEMBRANE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(docs.pages PROPERTIES LABELS "docs" TIMEOUT 600
  ENVIRONMENT "MEMBRANE_LMP=${CMAKE_BINARY_DIR}/lmp;MEMBRANE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
