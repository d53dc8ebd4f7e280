# Static analysis of src/MEMBRANE with this build's compile_commands.json (label static):
# cppcheck (seconds) and clang-tidy (about 80 s of CPU for the plugin's files). Any finding
# fails the test; configuration in tests/static/cppcheck.supp and /.clang-tidy.
find_program(MEMBRANE_CPPCHECK cppcheck)
find_program(MEMBRANE_CLANG_TIDY clang-tidy-14)
set(_sa ${PROJECT_SOURCE_DIR}/tools/setup/static_analysis.sh)
if(MEMBRANE_CPPCHECK)
  add_test(NAME static.cppcheck COMMAND ${_sa} cppcheck ${CMAKE_BINARY_DIR})
  set_tests_properties(static.cppcheck PROPERTIES LABELS "static" TIMEOUT 600)
else()
  message(STATUS "MEMBRANE: cppcheck not found, no static.cppcheck test")
endif()
if(MEMBRANE_CLANG_TIDY)
  add_test(NAME static.clang-tidy COMMAND ${_sa} clang-tidy ${CMAKE_BINARY_DIR})
  set_tests_properties(static.clang-tidy PROPERTIES LABELS "static" TIMEOUT 1200 PROCESSORS 2)
else()
  message(STATUS "MEMBRANE: clang-tidy-14 not found, no static.clang-tidy test")
endif()
