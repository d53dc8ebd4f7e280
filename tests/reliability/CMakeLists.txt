# SPDX-License-Identifier: GPL-2.0-only
# build/lmp as a user meets it, beyond the examples: the entry points (-in, stdin, mpirun),
# the bad-input catalogue (every error message of the styles, see test_bad_input.py), restart
# and data files, the invariants of a whole crumple, 1/2/4 ranks agreeing, usability
# (helpers: tests/common/lmp_decks.py; membrane_example_test: tests/examples/CMakeLists.txt).
membrane_example_test(entry_points "reliability;mpi" 600)
membrane_example_test(bad_input "reliability" 600)
membrane_example_test(restart_and_data "reliability;mpi" 600)
membrane_example_test(ranks_agree "reliability;mpi" 600)
membrane_example_test(crumple_invariants "reliability" 600)
membrane_example_test(usability "reliability" 600)
