# SPDX-License-Identifier: GPL-2.0-only
# Locate an installed LAMMPS as the plugins of LAMMPS's examples/plugins do: the plugin is
# compiled against LAMMPS's headers only and does not link liblammps (its LAMMPS symbols
# resolve in the lmp or the library that loads it, so a statically linked lmp gets no second
# copy of LAMMPS).
#
# Input:  any of
#           LAMMPS_ROOT        install prefix (what ./membrane setup passes;
#                              tools/setup/build_lammps.sh makes one and prints it)
#           LAMMPS_DIR         the directory of LAMMPSConfig.cmake (<prefix>/lib/cmake/LAMMPS)
#           CMAKE_PREFIX_PATH  searched by find_package(LAMMPS) as usual
#         LAMMPS_SOURCE_DIR (optional) the source tree of that LAMMPS: an install holds only
#           the library API's headers, the styles derive from classes of src/ and src/BPM;
#           default: the file 'source-dir' of the prefix (tools/setup/build_lammps.sh)
# Checks: LAMMPS is the pinned 4 Feb 2025 release (20250204) with the BPM package: the
#         plugin derives from BPM classes whose layout differs between releases, and LAMMPS
#         loads plugins only of its own version.
# Output: target LAMMPS::lammps (the library: the test executables link it),
#         target membrane_lammps_headers (LAMMPS::lammps's include directories and compile
#           definitions, src/ and src/BPM, MPI; no liblammps): what the plugin links,
#         LAMMPS_LMP (path of the lmp of that install).
set(MEMBRANE_LAMMPS_VERSION 20250204)           # LAMMPSConfigVersion.cmake's version
set(MEMBRANE_LAMMPS_VERSION_TEXT "4 Feb 2025")  # src/version.h's LAMMPS_VERSION

set(LAMMPS_ROOT "" CACHE PATH "Install prefix of LAMMPS (tools/setup/build_lammps.sh)")
if(LAMMPS_ROOT)    # takes precedence over a LAMMPS_DIR cached by an earlier configure
  set(LAMMPS_DIR "${LAMMPS_ROOT}/lib/cmake/LAMMPS" CACHE PATH "Directory of LAMMPSConfig.cmake"
      FORCE)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(LAMMPS CONFIG)
if(NOT LAMMPS_FOUND)
  message(FATAL_ERROR "MEMBRANE: no LAMMPS found: set LAMMPS_ROOT=<install prefix>, "
                      "LAMMPS_DIR=<prefix>/lib/cmake/LAMMPS or CMAKE_PREFIX_PATH, "
                      "or run ./membrane setup (it builds the pinned LAMMPS)")
endif()
if(NOT LAMMPS_VERSION STREQUAL MEMBRANE_LAMMPS_VERSION)
  message(FATAL_ERROR "MEMBRANE: LAMMPS ${LAMMPS_VERSION} in ${LAMMPS_DIR}, but the plugin is "
                      "for LAMMPS ${MEMBRANE_LAMMPS_VERSION} (stable_4Feb2025) only: use that "
                      "release (./membrane setup builds it)")
endif()
get_filename_component(_lmp_prefix "${LAMMPS_DIR}/../../.." ABSOLUTE)

if(NOT LAMMPS_SOURCE_DIR AND EXISTS "${_lmp_prefix}/source-dir")
  file(STRINGS "${_lmp_prefix}/source-dir" LAMMPS_SOURCE_DIR LIMIT_COUNT 1)
endif()
set(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}" CACHE PATH "LAMMPS source tree (style headers)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "MEMBRANE: LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source "
                      "tree: set it to the source of the LAMMPS in ${_lmp_prefix}")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/BPM/bond_bpm.h")
  message(FATAL_ERROR "MEMBRANE: LAMMPS source tree ${LAMMPS_SOURCE_DIR} has no BPM package")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _lmp_version_h REGEX "define LAMMPS_VERSION ")
if(NOT _lmp_version_h MATCHES "\"${MEMBRANE_LAMMPS_VERSION_TEXT}\"")
  message(FATAL_ERROR "MEMBRANE: ${LAMMPS_SOURCE_DIR}/src/version.h is not LAMMPS "
                      "${MEMBRANE_LAMMPS_VERSION_TEXT} (${_lmp_version_h}): point "
                      "LAMMPS_SOURCE_DIR at the source of the installed LAMMPS")
endif()

# the lmp of this install, not a cached one (a LAMMPS_ROOT changed on the command line must
# change it too)
set(LAMMPS_LMP "${_lmp_prefix}/bin/lmp")
if(NOT EXISTS "${LAMMPS_LMP}")
  message(FATAL_ERROR "MEMBRANE: no ${LAMMPS_LMP}: the LAMMPS install in ${_lmp_prefix} has no "
                      "lmp executable (build LAMMPS with BUILD_TOOLS or its lmp target)")
endif()

get_target_property(_lmp_includes LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_lmp_definitions LAMMPS::lammps INTERFACE_COMPILE_DEFINITIONS)
add_library(membrane_lammps_headers INTERFACE)
target_include_directories(membrane_lammps_headers SYSTEM INTERFACE
  "${LAMMPS_SOURCE_DIR}/src" "${LAMMPS_SOURCE_DIR}/src/BPM" ${_lmp_includes})
if(_lmp_definitions)    # e.g. LAMMPS_SMALLBIG: the sizes of tagint/bigint must match
  target_compile_definitions(membrane_lammps_headers INTERFACE ${_lmp_definitions})
endif()
target_link_libraries(membrane_lammps_headers INTERFACE MPI::MPI_CXX)

# The OpenMP variants (membrane/beam/omp, membrane/contact/omp, membrane/box/omp,
# membrane/damping/omp) derive from the OPENMP package's ThrOMP and need it in that LAMMPS:
# MEMBRANE_OPENMP=AUTO (default) builds them when `lmp -h` lists OPENMP, ON requires it,
# OFF leaves them out. Output: MEMBRANE_WITH_OPENMP.
set(MEMBRANE_OPENMP AUTO CACHE STRING "Build the /omp styles: AUTO, ON or OFF")
set_property(CACHE MEMBRANE_OPENMP PROPERTY STRINGS AUTO ON OFF)
execute_process(COMMAND "${LAMMPS_LMP}" -h OUTPUT_VARIABLE _lmp_help ERROR_QUIET
                RESULT_VARIABLE _lmp_help_rc)
string(REGEX MATCH "Installed packages:[ \t\r\n]*[^\r\n]*" _lmp_packages "${_lmp_help}")
set(MEMBRANE_LAMMPS_HAS_OPENMP OFF)
if(_lmp_packages MATCHES "[ :\n]OPENMP( |$)")
  set(MEMBRANE_LAMMPS_HAS_OPENMP ON)
endif()
if(MEMBRANE_OPENMP STREQUAL "OFF")
  set(MEMBRANE_WITH_OPENMP OFF)
elseif(MEMBRANE_LAMMPS_HAS_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  set(MEMBRANE_WITH_OPENMP ON)
elseif(MEMBRANE_OPENMP STREQUAL "ON")
  message(FATAL_ERROR "MEMBRANE: MEMBRANE_OPENMP=ON, but ${LAMMPS_LMP} -h does not list the "
                      "OPENMP package: build LAMMPS with -D PKG_OPENMP=on, or set "
                      "MEMBRANE_OPENMP=AUTO or OFF")
else()
  set(MEMBRANE_WITH_OPENMP OFF)
endif()
message(STATUS "MEMBRANE: /omp styles ${MEMBRANE_WITH_OPENMP} (LAMMPS OPENMP package: "
               "${MEMBRANE_LAMMPS_HAS_OPENMP})")
