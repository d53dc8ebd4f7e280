/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/nve/omp
   membrane/nve with its two per-atom passes split over OpenMP threads
   (package omp, -sf omp); the threads' dissipated energies are summed in
   thread order. Documentation: doc/fix_membrane_nve.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/nve/omp,FixMembraneNVEOMP);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_NVE_OMP_H
#define LMP_FIX_MEMBRANE_NVE_OMP_H

#include "fix_membrane_nve.h"

namespace LAMMPS_NS {

class FixMembraneNVEOMP : public FixMembraneNVE {
 public:
  FixMembraneNVEOMP(class LAMMPS *, int, char **);

 protected:
  void initial_atoms() override;
  void final_atoms(bool tally, Dissipated &step) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
