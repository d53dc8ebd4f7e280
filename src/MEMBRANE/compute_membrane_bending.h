/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/bending
   Per-atom local bending p of the paper's Eq. (1) from the three pairs of
   opposite bonds found in the reference lattice; global mean, minimum and
   fraction below a threshold. Physics: membrane_bending_kernel.h;
   documentation: doc/compute_membrane_bending.rst
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(membrane/bending,ComputeMembraneBending);
// clang-format on
#else

#ifndef LMP_COMPUTE_MEMBRANE_BENDING_H
#define LMP_COMPUTE_MEMBRANE_BENDING_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMembraneBending : public Compute {
 public:
  ComputeMembraneBending(class LAMMPS *, int, char **);
  ~ComputeMembraneBending() override;
  void init() override;
  void setup() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  double threshold;
  int min_pairs;    // sites in the global values: at least this many pairs (keyword sites)
  double bulk;      // sites bulk D: only sites at least D from every wall; < 0: no such limit
  char *id_box;     // keyword box: the fix membrane/box of sites bulk (default: the only one)
  class FixMembraneBox *box;
  char *id_fix;
  class FixStoreAtom *fix;
  int nmax;
  double *bending;
  static constexpr int kSummarySize = 4;    // mean p, min p, fraction below, sites counted
  double summary[kSummarySize];

  void find_box();
  bool counted(int i) const;

  void find_pairs(double *interior);
  int partner(int i, tagint tag) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
