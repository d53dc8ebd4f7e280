# SPDX-License-Identifier: GPL-2.0-only
# Reference-data tests (as LAMMPS's unittest/force-styles): one ctest reference.<style> per
# reference file <style>.yaml of this folder, found when CMake configures (a new file needs
# no edit here), run by one driver. `cmake --build build --target reference_generate`
# rewrites every file's results from the code (reference_generate_<style>: one file); no
# ctest runs it. The keys of a file: README.md.
add_executable(membrane_reference_tests test_reference_styles.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/../common/reference_file.cpp)
target_link_libraries(membrane_reference_tests PRIVATE membrane_test_fixture
                      PkgConfig::MEMBRANE_YAML)
membrane_sanitize(membrane_reference_tests)

file(GLOB _references CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set(_generate_all)
foreach(_reference ${_references})
  get_filename_component(_style ${_reference} NAME_WE)
  add_test(NAME reference.${_style} COMMAND membrane_reference_tests ${_reference})
  set_tests_properties(reference.${_style} PROPERTIES LABELS "styles;reference" TIMEOUT 600)
  add_custom_target(reference_generate_${_style}
                    COMMAND membrane_reference_tests --generate ${_reference}
                    DEPENDS membrane_reference_tests VERBATIM)
  list(APPEND _generate_all COMMAND membrane_reference_tests --generate ${_reference})
endforeach()
add_custom_target(reference_generate ${_generate_all} DEPENDS membrane_reference_tests VERBATIM)
