/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: frictionless sphere contact laws (header-only kernel).

   Shared by pair_style membrane/contact (sphere-sphere) and fix membrane/box
   (sphere-wall).  No LAMMPS includes; plain numbers in and out.

   Reference: doc/design.rst, section "Contact" (C1)-(C4).
     (C1) overlap  delta = r_i + r_j - r  (contact only for delta > 0)
     (C2) hooke    F = Y delta,                      E = 1/2 Y delta^2     (the paper)
     (C3) hertz    F = 4/3 E* sqrt(R*) delta^{3/2},  E = 8/15 E* sqrt(R*) delta^{5/2}
                   R* = r_i r_j / (r_i + r_j)
   For a sphere against a flat wall (doc/design.rst, "Cube") the same law is used
   with R* = r, the sphere radius.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_CONTACT_KERNEL_H
#define MEMBRANE_CONTACT_KERNEL_H

#include "membrane_kernel_defs.h"

#include <cmath>

namespace membrane {

enum class ContactLaw { hooke, hertz };

struct ContactResult {
  double energy;    // stored elastic energy of the contact (>= 0)
  double fmag;      // repulsive normal force magnitude (>= 0)
};

// R* = r_i r_j / (r_i + r_j)  (doc/design.rst, "Contact")
inline double effective_radius(double ri, double rj)
{
  return ri * rj / (ri + rj);
}

// Normal force and energy of one contact with overlap delta.
// coeff = Y (hooke) or E* (hertz); rstar is used by hertz only.
// delta <= 0 (no overlap, or exact touch) gives zero force and energy.
inline ContactResult contact_law(ContactLaw law, double coeff, double rstar, double delta)
{
  ContactResult res{0.0, 0.0};
  if (!(delta > 0.0)) return res;
  if (law == ContactLaw::hooke) {
    res.fmag = coeff * delta;                    // (C2) F = Y delta
    res.energy = 0.5 * coeff * delta * delta;    // (C2) E = 1/2 Y delta^2
  } else {
    const double sqrt_rd = std::sqrt(rstar * delta);
    // (C3) F = 4/3 E* sqrt(R*) delta^{3/2},  E = 8/15 E* sqrt(R*) delta^{5/2}
    res.fmag = 4.0 / 3.0 * coeff * sqrt_rd * delta;
    res.energy = 8.0 / 15.0 * coeff * sqrt_rd * delta * delta;
  }
  return res;
}

// (C4) Contact stiffness dF/d(delta) at overlap delta > 0 (the stability of the time step):
// hooke Y; hertz 2 E* sqrt(R* delta) (the derivative of F = 4/3 E* sqrt(R*) delta^{3/2}).
inline double contact_stiffness(ContactLaw law, double coeff, double rstar, double delta)
{
  if (law == ContactLaw::hooke) return coeff;
  if (!(delta > 0.0)) return 0.0;
  return 2.0 * coeff * std::sqrt(rstar * delta);    // (C4) 3/2 * 4/3 E* sqrt(R* delta)
}

// Pair helper for the inner loop of the pair style, LAMMPS convention:
// with del = x_i - x_j and rsq = |del|^2, the force on i is del * fpair_over_r
// (and -del * fpair_over_r on j); fpair_over_r >= 0 is repulsive.
// Returns false (fpair_over_r = energy = 0) when the spheres do not overlap
// (r >= r_i + r_j, doc/design.rst, "Contact": contact only for delta > 0).
// Coincident centres (rsq == 0) have no force direction: energy is returned,
// fpair_over_r is 0.
inline bool sphere_contact(ContactLaw law, double coeff, double ri, double rj, double rsq,
                           double &fpair_over_r, double &energy)
{
  fpair_over_r = 0.0;
  energy = 0.0;
  const double radsum = ri + rj;
  if (rsq >= radsum * radsum) return false;
  const double r = std::sqrt(rsq);
  const double delta = radsum - r;    // delta = r_i + r_j - r
  const ContactResult res = contact_law(law, coeff, effective_radius(ri, rj), delta);
  energy = res.energy;
  if (r > 0.0) fpair_over_r = res.fmag / r;    // F_i = F (x_i - x_j)/r
  return true;
}

}    // namespace membrane

#endif
