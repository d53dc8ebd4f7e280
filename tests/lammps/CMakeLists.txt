# SPDX-License-Identifier: GPL-2.0-only
# LAMMPS's own force-style tests of the MEMBRANE styles: test_bond_style and test_pair_style of
# the pinned source's unittest/force-styles, compiled unmodified from that tree, on the YAML
# files of this folder (bond-<name>.yaml, pair-<name>.yaml: the format of unittest/force-styles/
# tests; found when CMake configures). What they check: README.md.
#
# Built here rather than by reconfiguring the cached LAMMPS with ENABLE_TESTING=on (what
# LAMMPS's own CMake would do): tools/setup/build_lammps.sh keys its cache on LAMMPS's
# configuration, so ENABLE_TESTING would change the key and rebuild LAMMPS cold (7-14 min on
# 2 cores) in every existing set-up and CI cache, and its test tree would build LAMMPS's own
# hundreds of tests and fetch googletest. The drivers need nothing of that build: they are
# four library sources (yaml_writer, error_stats, test_config_reader, test_main) and one .cpp
# per driver, using LAMMPS's C++ API (the headers of src/, as the plugin) and liblammps. So
# they are compiled here from ${LAMMPS_SOURCE_DIR}/unittest/force-styles (the source tree
# cmake/MembraneLAMMPS.cmake has checked to be the pinned release), linked to the same
# liblammps as every other test, with GoogleTest/GoogleMock and libyaml from Debian, and with
# TEST_INPUT_FOLDER (the drivers' folder of input files) this folder. The plugin comes in
# through LAMMPS_PLUGIN_PATH (LAMMPS loads it in its constructor): the drivers check the
# YAML's prerequisites before they run its pre_commands, so a `plugin load` there is too late.
set(_lmp_tests ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
if(NOT EXISTS ${_lmp_tests}/test_bond_style.cpp)
  message(FATAL_ERROR "MEMBRANE: ${_lmp_tests} has no test_bond_style.cpp: LAMMPS_SOURCE_DIR "
                      "must be a complete LAMMPS source tree (the pinned tarball is)")
endif()

add_library(lammps_style_tests STATIC ${_lmp_tests}/yaml_writer.cpp ${_lmp_tests}/error_stats.cpp
            ${_lmp_tests}/test_config_reader.cpp ${_lmp_tests}/test_main.cpp)
target_compile_definitions(lammps_style_tests PRIVATE
                           TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(lammps_style_tests PUBLIC ${_lmp_tests})
target_link_libraries(lammps_style_tests PUBLIC membrane_lammps_headers LAMMPS::lammps
                      GTest::gmock GTest::gtest PkgConfig::MEMBRANE_YAML)
membrane_sanitize(lammps_style_tests)

set(_env "LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:membraneplugin>" "OMP_PROC_BIND=false")
set(_generate_all)
foreach(_kind bond pair)
  add_executable(test_${_kind}_style ${_lmp_tests}/test_${_kind}_style.cpp)
  target_link_libraries(test_${_kind}_style PRIVATE lammps_style_tests)
  add_dependencies(test_${_kind}_style membraneplugin)
  membrane_sanitize(test_${_kind}_style)

  file(GLOB _yamls CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_kind}-*.yaml)
  foreach(_yaml ${_yamls})
    get_filename_component(_name ${_yaml} NAME_WE)
    add_test(NAME lammps.${_name} COMMAND test_${_kind}_style ${_yaml}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(lammps.${_name} PROPERTIES LABELS "styles;lammps" TIMEOUT 600
                         ENVIRONMENT "${_env}")
    # the results of the file, rewritten by the driver's -g (its header comment is kept)
    set(_generate COMMAND ${CMAKE_COMMAND} -E env ${_env}
        ${CMAKE_CURRENT_SOURCE_DIR}/generate.sh $<TARGET_FILE:test_${_kind}_style> ${_yaml})
    add_custom_target(lammps_generate_${_name} ${_generate}
                      DEPENDS test_${_kind}_style membraneplugin VERBATIM)
    list(APPEND _generate_all ${_generate})
  endforeach()
endforeach()
add_custom_target(lammps_generate ${_generate_all}
                  DEPENDS test_bond_style test_pair_style membraneplugin VERBATIM)
