// SPDX-License-Identifier: GPL-2.0-only
// Linked into the sanitized test executables only (MEMBRANE_SANITIZE not empty, see
// cmake/MembraneSanitizers.cmake); never into the plugin.
//
// 1. Default sanitizer options, so that every run of a test binary (ctest, the
//    gtest_discover_tests listing at build time, a run by hand) behaves the same way.
//    ASAN_OPTIONS / LSAN_OPTIONS / UBSAN_OPTIONS in the environment still override them.
//    fast_unwind_on_malloc=0: liblammps, Open MPI and libc have no frame pointers, so the
//    fast unwinder cuts allocation stacks short inside them; the DWARF unwinder gives the
//    whole stack, which lsan.supp's entries (exact LAMMPS functions) need.
// 2. A no-op dlclose(). LeakSanitizer symbolizes the leaked blocks' stacks at exit; by then
//    LAMMPS has dlclose'd the plugin (plugin_clear() in ~LAMMPS) and Open MPI its MCA
//    components (MPI_Finalize), so their frames print as "<unknown module>": a leak in
//    src/MEMBRANE could be neither attributed nor told apart from one in Open MPI. Keeping
//    the modules mapped in a test process costs nothing. (Linked with
//    -Wl,--export-dynamic-symbol=dlclose so that liblammps and Open MPI bind to it.)

extern "C" {

const char *__asan_default_options()
{
  return "halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:"
         "check_initialization_order=1:strict_init_order=1:print_summary=1:"
         "fast_unwind_on_malloc=0";
}

const char *__lsan_default_options()
{
  return "suppressions=" MEMBRANE_LSAN_SUPPRESSIONS ":print_suppressions=0";
}

const char *__ubsan_default_options()
{
  return "print_stacktrace=1:halt_on_error=1:suppressions=" MEMBRANE_UBSAN_SUPPRESSIONS;
}

int dlclose(void * /*handle*/)
{
  return 0;
}

}    // extern "C"
