/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/box/omp
   membrane/box with its per-atom wall loop split over OpenMP threads
   (package omp, -sf omp); the threads' sums are merged in thread order.
   Documentation: doc/fix_membrane_box.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/box/omp,FixMembraneBoxOMP);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_BOX_OMP_H
#define LMP_FIX_MEMBRANE_BOX_OMP_H

#include "fix_membrane_box.h"

namespace LAMMPS_NS {

class FixMembraneBoxOMP : public FixMembraneBox {
 public:
  FixMembraneBoxOMP(class LAMMPS *, int, char **);

 protected:
  void wall_atoms(WallSums &) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
