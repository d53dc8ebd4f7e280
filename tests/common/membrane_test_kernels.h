/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE tests: closed forms and mappings that only the tests use, beside
   the kernels of src/MEMBRANE (which ship only what the styles call).
------------------------------------------------------------------------- */

#ifndef MEMBRANE_TEST_KERNELS_H
#define MEMBRANE_TEST_KERNELS_H

#include "membrane_bending_kernel.h"
#include "membrane_contact_kernel.h"
#include "membrane_damping_kernel.h"
#include "membrane_wall_kernel.h"

#include <algorithm>

namespace membrane_test {

using membrane::BendingSummary;
using membrane::WallResult;

// ---------------------------------------------------------------- walls (W2), (W3)

// F = sum of the normal force magnitudes on the six walls (doc/design.rst, "Cube").
inline double total_wall_force(const WallResult &res)
{
  double sum = 0.0;
  for (double fw : res.wall_force) sum += fw;
  return sum;
}

// Rate of work done by the moving walls on the sphere, dW_ext/dt = sum_w F_w v_w
// (doc/design.rst, "Cube"), each wall moving inward at v_w = -1/2 dX/dt; positive when
// the cube shrinks (dXdt < 0) on a pressed sphere.  Equals -dE_ext/dX * dX/dt at
// fixed x, since d(delta_w)/dX = -1/2 for every wall.
inline double wall_power(const WallResult &res, double dXdt)
{
  const double v_in = -0.5 * dXdt;        // (W3) inward wall speed
  return total_wall_force(res) * v_in;    // sum_w F_w v_w
}

// ---------------------------------------------------------------- damping (D2)

// The increment (*) of membrane_damping_kernel.h for a free damped body (ftot = -gamma u):
// dE_d = gamma dt |u|^2 (1 + gamma dt/(2m))
inline double dissipation_increment_free(double gamma, const double u[3], double inertia, double dt)
{
  double uu = 0.0;
  for (int k = 0; k < 3; ++k) uu += u[k] * u[k];
  return gamma * dt * uu * (1.0 + 0.5 * gamma * dt / inertia);
}

// ---------------------------------------------------------------- bending summary

// The summary of two sets of sites from the summaries of each (what the style's reduction
// over the ranks does).
inline void merge(BendingSummary &a, const BendingSummary &o)
{
  a.sum += o.sum;
  a.min = std::min(a.min, o.min);
  a.count += o.count;
  a.below += o.below;
}

// ---------------------------------------------------------------- stock granular contact

/* ----------------------------------------------------------------------
   Mapping to stock LAMMPS pair_style granular / fix wall/gran (normal force
   only; use zero damping and zero friction, e.g.
     pair_style granular
     pair_coeff * * hertz/material E 0.0 nu damping viscoelastic
                    tangential linear_nohistory 0.0 0.0
   Read from LAMMPS 4Feb2025, src/GRANULAR:
     GranularModel::calculate_forces()          (granular_model.cpp)
        delta = radsum - r, dR = delta * Reff, Reff = ri rj/(ri+rj)
        (for fix wall/gran flat walls radj = 0 and Reff = radi)
     GranSubModNormal::calculate_contact_radius() a = sqrt(dR)
     GranSubModNormalHooke::calculate_forces()     F = k delta
     GranSubModNormalHertz::calculate_forces()     F = k a delta
     GranSubModNormalHertzMaterial::coeffs_to_local()
        pair:  k = 4/3 mix_stiffnessE(E, E, nu, nu)
        wall:  k = 4/3 mix_stiffnessE_wall(E, nu)
     GranSubMod::mix_stiffnessE(E1,E2,nu1,nu2) = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2)
     GranSubMod::mix_stiffnessE_wall(E, nu)    = E/(2(1-nu^2))   (gran_sub_mod.cpp)
   so for one material, pair and wall alike, granular's E_eff = E/(2(1-nu^2)) and
   F = 4/3 E_eff sqrt(Reff) delta^{3/2}: our E* is granular's E_eff.
------------------------------------------------------------------------- */

// granular "hooke k damp": F = k delta, equal to ours for k = Y.
constexpr double granular_hooke_k(double Y)
{
  return Y;
}

// granular "hertz k damp": F = k sqrt(delta Reff) delta, equal to ours for k = 4/3 E*.
constexpr double granular_hertz_k(double Estar)
{
  return 4.0 / 3.0 * Estar;    // (C3)
}

// granular "hertz/material E damp nu" (same E, nu on both sides, or a flat
// wall of fix wall/gran): E_eff = E/(2(1-nu^2)) = E*, i.e. E = 2(1-nu^2) E*.
constexpr double granular_hertz_material_E(double Estar, double nu)
{
  return 2.0 * (1.0 - nu * nu) * Estar;
}

}    // namespace membrane_test

#endif
