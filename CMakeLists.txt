# SPDX-License-Identifier: GPL-2.0-only
# MEMBRANE: a LAMMPS plugin package for stiff tethered membranes.
#
# Out-of-source build against an installed LAMMPS 4Feb2025 with PLUGIN and BPM
# (tools/setup/build_lammps.sh makes one and prints its prefix; cmake/MembraneLAMMPS.cmake
# says what is found how and checked):
#   cmake -S . -B build -D LAMMPS_ROOT=<prefix>     (or -D LAMMPS_DIR=<prefix>/lib/cmake/LAMMPS,
#   cmake --build build                              or CMAKE_PREFIX_PATH=<prefix>)
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use cmake -S . -B build")
endif()

project(MEMBRANE VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release (-O3) by default, as tools/setup/build_lammps.sh builds LAMMPS itself: the
# benchmarks compare the styles with stock ones compiled the same way
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MEMBRANE_ENABLE_TESTS "Build the GoogleTest, MPI and Python test suite" ON)
option(MEMBRANE_ENABLE_BENCH "Build the benchmarks under bench/" ON)
set(MEMBRANE_SANITIZE "" CACHE STRING
    "Sanitizers for the plugin and its tests: empty, or e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MembraneLAMMPS)      # LAMMPS::lammps, membrane_lammps_headers, LAMMPS_LMP
include(MembraneSanitizers)  # membrane_sanitize(<target>)

add_subdirectory(src/MEMBRANE)

if(MEMBRANE_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MEMBRANE_ENABLE_BENCH)
  add_subdirectory(bench)
endif()
