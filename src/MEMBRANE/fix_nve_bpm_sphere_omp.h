/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix nve/bpm/sphere/omp
   The BPM package's fix nve/bpm/sphere (velocity Verlet with Richardson
   quaternion updates) with its per-atom loops split over OpenMP threads, so
   that -sf omp threads the whole step of a membrane deck, not only the force
   styles, and its quaternion updates run several atoms at a time (vector
   instructions). Each atom's update is the stock fix's arithmetic on that
   atom alone: results are bit for bit the stock fix's on any number of
   threads.
   Documentation: doc/fix_membrane_damping.rst (Accelerator variant).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/bpm/sphere/omp,FixNVEBPMSphereOMP);
// clang-format on
#else

#ifndef LMP_FIX_NVE_BPM_SPHERE_OMP_H
#define LMP_FIX_NVE_BPM_SPHERE_OMP_H

#include "fix_nve_bpm_sphere.h"

namespace LAMMPS_NS {

class FixNVEBPMSphereOMP : public FixNVEBPMSphere {
 public:
  FixNVEBPMSphereOMP(class LAMMPS *, int, char **);
  void initial_integrate(int) override;
  void final_integrate() override;

 private:
  int integrated_atoms() const;
  void initial_range(int from, int to);
  void half_kick(int i) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
