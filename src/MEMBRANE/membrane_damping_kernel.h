/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: viscous damping and its dissipated energy (header-only).

   Used by fix membrane/damping.  No LAMMPS includes.

   Reference: doc/design.rst, "Damping" (D1), (D2) (force -gamma v on each
   sphere) and "Measures of the paper" (E_d, energy balance (E1)
   W_ext = E_b + E_s + E_ext + E_d + E_m).

   (D1) Force   f_d = -gamma_t v           torque  t_d = -gamma_r omega

   When it is called.  The fix runs at post_force of LAMMPS velocity Verlet
   (half-kick, drift, forces, post_force, half-kick), so it sees the half-step
   velocity u = v(n+1/2) and omega(n+1/2), and its force enters f_{n+1}.

   Dissipated-energy tally (per atom, per step; no per-atom history).
   Velocity Verlet satisfies exactly
     KE(n+1) - KE(n) = dt/2 (f_n + f_{n+1}).u + dt^2/(8m) (|f_{n+1}|^2 - |f_n|^2)
   (the last term telescopes, O(dt^2) overall).  The damping part of the first
   term, with f_d,n = -gamma u' and u' = v(n-1/2), is
     -gamma dt/2 (u' + u).u = -gamma dt |u|^2 + gamma dt/4 (|u|^2 - |u'|^2)
                              + gamma dt/4 |u - u'|^2 .
   The middle term telescopes to gamma dt/4 |u|^2, a boundary term of relative
   size gamma dt/(2m): the plain tally dE_d = gamma dt |u|^2 (force times the
   drift dt u) is therefore only first order (KE + E_d drifts to
   -gamma dt/(2m) KE_0).  Since u - u' = dt f_n/m, the middle term equals
   gamma dt^2/(2m) u.f_{n+1} + O(dt^3), which is computable at post_force.
   The tally used here, (D2), is
     dE_d = -dt f_d.u + dt^2/(2m) f_d.f
          =  gamma dt |u|^2 - gamma dt^2/(2m) u.f                           (*)
   with f the total force on the atom at step n+1, f_d included.  Its error is
   O(dt^3) per step, O(dt^2) over a run.  For a free damped body (f = f_d)
     dE_d = gamma dt |u|^2 (1 + gamma dt/(2m))  >= 0,
   and KE(n) + E_d(n) - KE(0) = KE(0) [ -a^2/4 + q^{2n} ((1 + a^2/(4q))^2 - 1 + a^2/4) ]
   exactly for n >= 1, a = gamma dt/m, q = 1 - a: a relative error of at most
   about a^2/2 (first step), tending to -a^2/4.  Rotation is the same with m ->
   I (LAMMPS spheres: I = 2/5 m r^2, fix nve/bpm/sphere), u -> omega(n+1/2),
   f -> torque, gamma -> gamma_r.
   Caveats: (1) forces added to f after the tally (fixes later in the list)
   are missing from the correction term, which brings back a first-order
   error for their share; (2) do not tally in setup(): no step has been taken.

   Accuracy of the decay itself (not of the tally): velocity Verlet with the
   force taken from v(n+1/2) is explicit Euler for the damping, v(n+1)/v(n) =
   1 - a instead of exp(-a), so a free body follows
     v(n) = v0 (1 - a/2)^2 (1 - a)^{n-1}  (n >= 1),
   a relative error of about gamma^2 t dt/(2 m^2) against v0 exp(-gamma t/m):
   first order in dt, the same as stock fix viscous.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_DAMPING_KERNEL_H
#define MEMBRANE_DAMPING_KERNEL_H

#include "membrane_kernel_defs.h"

namespace membrane {

// I = c m r^2: c = 2/5 for a solid sphere (the default), 1/2 for fix nve/bpm/sphere disc
inline double sphere_inertia(double mass, double radius, double c = kSolidSphereInertia)
{
  return c * mass * radius * radius;
}

// (D1) f_d = -gamma u: the force -gamma_t v, or the torque -gamma_r omega
inline void damping_force(double gamma, const double u[3], double fd[3])
{
  for (int k = 0; k < 3; ++k) fd[k] = -gamma * u[k];
}

// (D2) dissipated-energy increment (*) for one degree-of-freedom set:
// translation (gamma_t, u = v(n+1/2), ftot = total force incl. f_d, inertia = m)
// or rotation (gamma_r, u = omega(n+1/2), ftot = total torque incl. t_d, inertia = I).
inline double dissipation_increment(double gamma, const double u[3], const double ftot[3],
                                    double inertia, double dt)
{
  double uu = 0.0, uf = 0.0;
  for (int k = 0; k < 3; ++k) {
    uu += u[k] * u[k];
    uf += u[k] * ftot[k];
  }
  return gamma * dt * (uu - 0.5 * dt * uf / inertia);    // (*) gamma dt |u|^2 - gamma dt^2/(2m) u.f
}

// What fix membrane/damping does per atom at post_force, once for translation
// (gamma_t, m, v, f) and once for rotation (gamma_r, I, omega, torque): adds (D1) to f,
// which holds the force (or torque) accumulated so far, and returns the increment (D2)
// computed with the updated total.
inline double apply_damping(double gamma, double inertia, double dt, const double u[3], double f[3])
{
  double fd[3];
  damping_force(gamma, u, fd);
  for (int k = 0; k < 3; ++k) f[k] += fd[k];
  return dissipation_increment(gamma, u, f, inertia, dt);
}

}    // namespace membrane

#endif
