# SPDX-License-Identifier: GPL-2.0-only
# The MEMBRANE test suite, all under one ctest run:
#   unit/    header-only kernels, GoogleTest, no LAMMPS
#   styles/  styles through the LAMMPS C++ library API with the plugin loaded: the physics
#   reference/  one reference file per style (<style>.yaml) and the driver that checks it:
#            newton on/off, restart, data file, single(), extract() (label styles)
#   lammps/  LAMMPS's own test_bond_style and test_pair_style (unittest/force-styles of the
#            pinned source, unmodified) on YAML files of theirs for membrane/beam and
#            membrane/contact (label lammps)
#   mpi/     the same physics on 1, 2 and 4 MPI ranks compared with a serial run
#   python/  pytest for tools/
#   examples/  the example decks and figure commands run in quick variants (pytest)
#   reliability/  bad input, restart and data files, invariants, usability of build/lmp
#   docs/    doc pages: one per registered style, LAMMPS sections, Examples run (pytest)
#   sanitizers/  sanitize.styles: unit and style tests in a sanitized build (label sanitize)
#   static/  cppcheck and clang-tidy over src/MEMBRANE (label static)
#   bench/   the benchmark harness (bench/run.sh --tiny), no timing asserted
find_package(GTest REQUIRED)
include(GoogleTest)
# libyaml: the reference files of reference/ and LAMMPS's force-style drivers of lammps/
find_package(PkgConfig REQUIRED)
pkg_check_modules(MEMBRANE_YAML REQUIRED IMPORTED_TARGET yaml-0.1)

set(MEMBRANE_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter with Debian's numpy/scipy/MDAnalysis/pytest")
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
# Open MPI refuses root without these; --oversubscribe allows more ranks than cores.
set(MEMBRANE_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe
    --mca btl self,vader --mca rmaps_base_oversubscribe 1)

# Test fixture shared by the LAMMPS-driven tests; their main() (MPI + GoogleTest) is
# membrane_test_main, except for the reference driver, which has its own (--generate).
add_library(membrane_test_fixture STATIC common/lammps_fixture.cpp)
target_include_directories(membrane_test_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
# The tests drive LAMMPS through its library, so they link it (the plugin does not).
target_link_libraries(membrane_test_fixture PUBLIC membrane_lammps_headers LAMMPS::lammps
                      GTest::gtest)
target_compile_definitions(membrane_test_fixture PRIVATE
  MEMBRANE_PLUGIN_FILE="$<TARGET_FILE:membraneplugin>")
if(MEMBRANE_WITH_OPENMP)    # the plugin has the /omp styles (tests/styles/test_plugin.cpp)
  target_compile_definitions(membrane_test_fixture PUBLIC MEMBRANE_WITH_OPENMP)
endif()
add_dependencies(membrane_test_fixture membraneplugin)
membrane_sanitize(membrane_test_fixture)
add_library(membrane_test_main STATIC common/gtest_mpi_main.cpp)
target_link_libraries(membrane_test_main PUBLIC GTest::gtest membrane_lammps_headers)
membrane_sanitize(membrane_test_main)

# The plugin is built against LAMMPS's headers only (cmake/MembraneLAMMPS.cmake): no liblammps
# among its needed libraries.
add_test(NAME build.plugin_headers_only
         COMMAND sh -c "readelf -d \"$1\" | grep NEEDED && ! readelf -d \"$1\" | grep -q liblammps"
                 sh $<TARGET_FILE:membraneplugin>)
set_tests_properties(build.plugin_headers_only PROPERTIES LABELS "styles")

add_subdirectory(unit)
add_subdirectory(styles)
add_subdirectory(reference)
add_subdirectory(lammps)
add_subdirectory(mpi)
add_subdirectory(python)
add_subdirectory(examples)
add_subdirectory(reliability)
add_subdirectory(docs)
add_subdirectory(sanitizers)
add_subdirectory(static)
add_subdirectory(bench)
