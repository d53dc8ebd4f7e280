/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/strain
   Global statistics of the axial strains of the membrane/beam bonds of a group:
   max, mean, fraction above a threshold, number longer than sqrt(3) d.
   Physics: membrane_strain_kernel.h; documentation: doc/compute_membrane_strain.rst
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(membrane/strain,ComputeMembraneStrain);
// clang-format on
#else

#ifndef LMP_COMPUTE_MEMBRANE_STRAIN_H
#define LMP_COMPUTE_MEMBRANE_STRAIN_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMembraneStrain : public Compute {
 public:
  ComputeMembraneStrain(class LAMMPS *, int, char **);
  void init() override;
  void compute_vector() override;

  static constexpr int kNumValues = 4;    // max, mean, fraction above, number longer

 private:
  double threshold;
  class BondMembraneBeam *beam;
  double values[kNumValues];
};

}    // namespace LAMMPS_NS

#endif
#endif
