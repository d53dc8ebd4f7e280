/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: what every physics kernel shares (header-only).

   The kernel contract. A kernel (membrane_<name>_kernel.h) holds the physics
   of one style as inline functions in namespace membrane (helpers of its own
   in membrane::detail), includes only the C++ standard library, this header
   and other kernels (the wrinkle kernel also FFTW), and never LAMMPS. It takes
   plain numbers (double, double[3], small structs of them; positions already
   minimum-imaged, quantities in the caller's consistent units) and gives its
   results back as a returned value or a result struct (XxxResult), or adds
   into arrays passed last; it keeps no state between calls, allocates nothing
   and reports nothing in the per-atom or per-bond functions, and leaves to the
   style the gathering of atoms, neighbour lists, MPI reductions, tallies,
   restart data and errors. Every formula carries the equation tag of
   doc/design.rst (or of the kernel's own comment block) that it implements.
   The unit tests (tests/unit/test_<name>_kernel.cpp) check the kernel against
   closed forms and finite differences; code that only the tests use lives in
   tests/common, not in the kernel. src/MEMBRANE/README.md lists which style
   calls which kernel.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_KERNEL_DEFS_H
#define MEMBRANE_KERNEL_DEFS_H

// Hot-path functions are forced inline: at -O2 g++ 12 otherwise keeps the beam's out of
// line (bench/results.md has the cost).
#if defined(__GNUC__)
#define MEMBRANE_INLINE inline __attribute__((always_inline))
#else
#define MEMBRANE_INLINE inline
#endif

// Function multiversioning of the hot loops (GCC on x86-64, glibc ifunc): clones for
// x86-64-v4 (AVX-512: the lanes of membrane::BeamLanes in one vector) and x86-64-v3 (AVX2,
// FMA) beside the baseline (SSE2). Off with -DMEMBRANE_NO_TARGET_CLONES (nothing sets it: e.g.
// by hand, to profile the baseline). The sanitized build (MEMBRANE_SANITIZE) keeps the clones,
// so that it checks the code that runs: GCC's generated resolvers are not instrumented, and the
// plugin's run at dlopen, after the sanitizer runtime of the test executable has started (an
// ASan+UBSan build of tests/unit/test_beam_kernel.cpp, whose compute_lanes is cloned, passed).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(MEMBRANE_NO_TARGET_CLONES)
#define MEMBRANE_TARGET_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define MEMBRANE_TARGET_CLONES
#endif

namespace membrane {

constexpr double kPi = 3.14159265358979323846;

// I = c m r^2 of a solid sphere, c = 2/5: LAMMPS's spheres (fix nve/sphere, nve/bpm/sphere)
constexpr double kSolidSphereInertia = 0.4;

inline double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// c = a x b (c must not alias a or b)
inline void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

}    // namespace membrane

#endif
