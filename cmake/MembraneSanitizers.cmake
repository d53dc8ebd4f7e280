# SPDX-License-Identifier: GPL-2.0-only
# membrane_sanitize(<target>): compile and link <target> with the sanitizers in
# MEMBRANE_SANITIZE (e.g. "address,undefined"); no-op when it is empty.
#
# LAMMPS (liblammps, lmp) and Open MPI are not instrumented. The ASan runtime comes in with
# the test executables, which link it first; the plugin they dlopen is instrumented but
# not linked against the runtime itself (-shared-libasan is the default with GCC).
# Executables also get tests/sanitizers/sanitizer_runtime.cpp: default sanitizer options
# (LSan/UBSan suppression files tests/sanitizers/*.supp) and a no-op dlclose so that leak
# stacks in the plugin and in Open MPI's components stay symbolized at exit.
set(MEMBRANE_SANITIZER_DIR "${CMAKE_CURRENT_LIST_DIR}/../tests/sanitizers")
get_filename_component(MEMBRANE_SANITIZER_DIR "${MEMBRANE_SANITIZER_DIR}" ABSOLUTE)

if(MEMBRANE_SANITIZE)
  if(NOT MEMBRANE_SANITIZE MATCHES "^(address|undefined|leak)(,(address|undefined|leak))*$")
    message(FATAL_ERROR "MEMBRANE_SANITIZE='${MEMBRANE_SANITIZE}': use a comma-separated "
                        "list of address, undefined, leak")
  endif()
  message(STATUS "MEMBRANE: sanitizers ${MEMBRANE_SANITIZE} for the plugin and its tests")
endif()

function(membrane_sanitize target)
  if(NOT MEMBRANE_SANITIZE)
    return()
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=${MEMBRANE_SANITIZE}
                                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(${target} PRIVATE -fsanitize=${MEMBRANE_SANITIZE})
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "EXECUTABLE")
    target_sources(${target} PRIVATE "${MEMBRANE_SANITIZER_DIR}/sanitizer_runtime.cpp")
    set_source_files_properties("${MEMBRANE_SANITIZER_DIR}/sanitizer_runtime.cpp"
      TARGET_DIRECTORY ${target} PROPERTIES COMPILE_DEFINITIONS
      "MEMBRANE_LSAN_SUPPRESSIONS=\"${MEMBRANE_SANITIZER_DIR}/lsan.supp\";MEMBRANE_UBSAN_SUPPRESSIONS=\"${MEMBRANE_SANITIZER_DIR}/ubsan.supp\"")
    target_link_options(${target} PRIVATE "LINKER:--export-dynamic-symbol=dlclose")
  endif()
endfunction()
