# SPDX-License-Identifier: GPL-2.0-only
# The same decks on 1, 2 and 4 MPI ranks, compared inside one mpirun with a serial
# instance that rank 0 runs on MPI_COMM_SELF.
set(MEMBRANE_MPI_TESTS
  mpi_compare.cpp
  test_mpi_agreement.cpp
  test_mpi_box.cpp
  test_mpi_computes.cpp
  test_mpi_contact.cpp
  test_mpi_sheet.cpp
)
add_executable(membrane_mpi_tests ${MEMBRANE_MPI_TESTS})
target_link_libraries(membrane_mpi_tests PRIVATE membrane_test_fixture membrane_test_main)
membrane_sanitize(membrane_mpi_tests)
foreach(np 1 2 4)
  add_test(NAME mpi.np${np}
           COMMAND ${MEMBRANE_MPIEXEC} -np ${np} $<TARGET_FILE:membrane_mpi_tests>)
  set_tests_properties(mpi.np${np} PROPERTIES LABELS "mpi" PROCESSORS ${np} TIMEOUT 900)
endforeach()
