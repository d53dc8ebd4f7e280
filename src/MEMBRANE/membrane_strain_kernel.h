/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: beam strain statistics, physics kernel.

   Header-only, no LAMMPS includes. Used by compute membrane/strain and by the
   beam's self-avoidance warning. Documentation: doc/compute_membrane_strain.rst

   (S1) strain of a beam: eps = (L - L0)/L0.
   (S2) A sphere of a triangular sheet of diameter d can slip through the
        triangle of its bonded neighbours once a beam is longer than sqrt(3) d
        (the tether limit of the tethered-membrane model of Kantor, Kardar and
        Nelson); for a lattice at rest (L0 = d) that is eps = sqrt(3) - 1.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_STRAIN_KERNEL_H
#define MEMBRANE_STRAIN_KERNEL_H

#include "membrane_kernel_defs.h"

#include <algorithm>

namespace membrane {

constexpr double kSelfAvoidLength = 1.7320508075688772;        // sqrt(3), L/d of (S2)
constexpr double kSelfAvoidStrain = kSelfAvoidLength - 1.0;    // (S2) for L0 = d
constexpr double kDefaultStrainThreshold = 0.2;                // compute membrane/strain

// (S1) from the stretch s = L - L0 of a beam of rest length L0 > 0.
inline double axial_strain(double stretch, double L0)
{
  return stretch / L0;
}

// Running statistics of beam strains (S1), to be merged over processors.
struct StrainSummary {
  double max_strain = 0.0;    // largest eps seen (0 if none)
  double sum_strain = 0.0;
  double count = 0.0;     // beams
  double above = 0.0;     // beams with eps > threshold
  double longer = 0.0;    // beams longer than sqrt(3) d (S2)

  // One beam of current length L, rest length L0 > 0, between spheres of contact
  // distance d (sum of the radii).
  void add(double L, double L0, double d, double threshold)
  {
    const double eps = axial_strain(L - L0, L0);    // (S1)
    max_strain = count > 0.0 ? std::max(max_strain, eps) : eps;
    sum_strain += eps;
    count += 1.0;
    if (eps > threshold) above += 1.0;
    if (L > kSelfAvoidLength * d) longer += 1.0;
  }
  double mean() const { return count > 0.0 ? sum_strain / count : 0.0; }
  double fraction_above() const { return count > 0.0 ? above / count : 0.0; }
};

}    // namespace membrane

#endif
