# Locate the pinned LAMMPS build made by tools/setup/build_lammps.sh.
#
# Input:  LAMMPS_ROOT  install prefix of LAMMPS (bin/lmp, lib/liblammps.so,
#                      lib/cmake/LAMMPS, and a file 'source-dir' naming its source tree)
#         LAMMPS_SOURCE_DIR (optional) the unpacked LAMMPS source tree, if not in 'source-dir'
# Output: target LAMMPS::lammps (library, LAMMPS_SMALLBIG etc., MPI),
#         target membrane_lammps_headers (LAMMPS headers of core and the BPM package),
#         LAMMPS_LMP (path of the pinned lmp executable).
set(LAMMPS_ROOT "" CACHE PATH "Install prefix of the LAMMPS build (tools/setup/build_lammps.sh)")
if(NOT LAMMPS_ROOT)
  message(FATAL_ERROR "Set LAMMPS_ROOT to the LAMMPS install prefix (run tools/setup/build_lammps.sh)")
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(LAMMPS CONFIG REQUIRED PATHS "${LAMMPS_ROOT}" NO_DEFAULT_PATH)

if(NOT LAMMPS_SOURCE_DIR AND EXISTS "${LAMMPS_ROOT}/source-dir")
  file(STRINGS "${LAMMPS_ROOT}/source-dir" LAMMPS_SOURCE_DIR LIMIT_COUNT 1)
endif()
set(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}" CACHE PATH "LAMMPS source tree (headers)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/BPM/bond_bpm.h")
  message(FATAL_ERROR "LAMMPS source tree ${LAMMPS_SOURCE_DIR} has no BPM package")
endif()

file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _lmp_version REGEX "LAMMPS_VERSION")
message(STATUS "MEMBRANE: building against LAMMPS ${_lmp_version} in ${LAMMPS_ROOT}")

find_program(LAMMPS_LMP lmp PATHS "${LAMMPS_ROOT}/bin" NO_DEFAULT_PATH REQUIRED)

add_library(membrane_lammps_headers INTERFACE)
target_include_directories(membrane_lammps_headers SYSTEM INTERFACE
  "${LAMMPS_SOURCE_DIR}/src" "${LAMMPS_SOURCE_DIR}/src/BPM")
target_link_libraries(membrane_lammps_headers INTERFACE LAMMPS::lammps MPI::MPI_CXX)
