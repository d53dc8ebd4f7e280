/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/damping/omp
   membrane/damping with its per-atom loop split over OpenMP threads
   (package omp, -sf omp); the threads' dissipated energies are summed in
   thread order. Documentation: doc/fix_membrane_damping.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/damping/omp,FixMembraneDampingOMP);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_DAMPING_OMP_H
#define LMP_FIX_MEMBRANE_DAMPING_OMP_H

#include "fix_membrane_damping.h"

namespace LAMMPS_NS {

class FixMembraneDampingOMP : public FixMembraneDamping {
 public:
  FixMembraneDampingOMP(class LAMMPS *, int, char **);

 protected:
  void damp_atoms(bool tally, Dissipated &step) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
