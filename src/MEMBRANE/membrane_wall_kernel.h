/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: the six walls of a cube, or a spherical shell
   (header-only kernel).

   Used by fix membrane/box.  No LAMMPS includes.

   Reference: doc/design.rst, section "Cube" (W1)-(W4).
     (W1) walls at c_k -/+ X/2 on each axis k
     delta_w = r - d, d = distance from the sphere centre to the wall plane
       wall lo: d = x_k - (c_k - X/2)      wall hi: d = (c_k + X/2) - x_k
     hooke  F = Yw delta,  E_ext = 1/2 Yw delta^2 (default)
     hertz  F = 4/3 Yw sqrt(r) delta^{3/2}, E = 8/15 Yw sqrt(r) delta^{5/2}
            (contact_law of membrane_contact_kernel.h with R* = r)
     (W2) total force F = sum of the six normal force magnitudes
     (W3) W_ext = int sum_w F_w v_w dt,  v_w = inward wall speed = -1/2 dX/dt
     (W4) phi = sum_i (pi/6) d_i^3 / X^3
   The spherical shell (shape sphere): diameter D (= X of the cube's modes),
   radius R_s = D/2, centre c.
     (W5) rho = |x - c|, overlap delta = r + rho - R_s, normal force along
          -(x - c)/rho (inward); hooke as (W1); hertz with the concave
          effective radius R* = r R_s / (R_s - r) (two spheres whose
          curvatures have opposite signs: 1/R* = 1/r - 1/R_s; needs R_s > r);
          escaped when rho >= R_s; p = F / (pi D^2)
     (W6) phi = sum_i d_i^3 / D^3; the work (W3) with v_w = -dR_s/dt and, in
          place of F, the force conjugate to R_s, F_R = -dE_ext/dR_s at fixed x
          = sum_i F_R,i:  F_R,i = F_i (hooke),
          F_R,i = F_i + E_i r / (2 R_s (R_s - r)) (hertz: R* depends on R_s)
------------------------------------------------------------------------- */

#ifndef MEMBRANE_WALL_KERNEL_H
#define MEMBRANE_WALL_KERNEL_H

#include "membrane_contact_kernel.h"
#include "membrane_kernel_defs.h"

#include <algorithm>

namespace membrane {

constexpr int kCubeNumWalls = 6;    // order xlo xhi ylo yhi zlo zhi

struct WallResult {
  double f[3];                         // total wall force on the sphere (points into the cube)
  double energy;                       // sum of the wall contact energies E_ext
  double wall_force[kCubeNumWalls];    // force magnitudes, order xlo xhi ylo yhi zlo zhi
  int ncontact;                        // number of walls with overlap > 0
  bool escaped;                        // centre on or outside a wall plane (some d <= 0)
  // shell: -dE/dR_s at fixed x (W6), the force of the shell's work; the cube's is 0 (its work
  // uses F, (W3))
  double shell_conjugate;
};

// (W1) distances from the centre x of a sphere to the two walls of axis k
inline void wall_distances(const double c[3], double X, const double x[3], int k, double &d_lo,
                           double &d_hi)
{
  const double halfX = 0.5 * X;    // (W1) walls at c_k -/+ X/2
  d_lo = x[k] - (c[k] - halfX);    // d = x_k - (c_k - X/2)
  d_hi = (c[k] + halfX) - x[k];    // d = (c_k + X/2) - x_k
}

// (W1) distance from the centre x to the nearest of the six walls, min over the walls of d
// (negative outside the cube): the "bulk" of compute membrane/bending sites bulk D is d >= D
inline double cube_wall_distance(const double c[3], double X, const double x[3])
{
  double nearest = 0.5 * X;
  for (int k = 0; k < 3; ++k) {
    double d_lo, d_hi;
    wall_distances(c, X, x, k, d_lo, d_hi);
    nearest = std::min(nearest, std::min(d_lo, d_hi));
  }
  return nearest;
}

// Whether the sphere is farther than r from all six walls (d > r): then cube_walls() gives
// no force, energy or contact and no escape (delta = r - d < 0), so the caller may skip it.
// Most atoms of a crumpling sheet are such; three comparisons per axis.
inline bool cube_interior(const double c[3], double X, const double x[3], double r)
{
  bool interior = true;
  for (int k = 0; k < 3; ++k) {
    double d_lo, d_hi;
    wall_distances(c, X, x, k, d_lo, d_hi);
    interior = interior && d_lo > r && d_hi > r;
  }
  return interior;
}

// Forces of the six walls of the cube (centre c, side X) on one sphere
// (centre x, radius r).  Yw = wall stiffness (hooke) or modulus (hertz).
inline void cube_walls(ContactLaw law, double Yw, const double c[3], double X, const double x[3],
                       double r, WallResult &res)
{
  res.energy = 0.0;
  res.ncontact = 0;
  res.escaped = false;
  res.shell_conjugate = 0.0;
  for (int k = 0; k < 3; ++k) {
    res.f[k] = 0.0;
    double d_lo, d_hi;
    wall_distances(c, X, x, k, d_lo, d_hi);
    if (d_lo <= 0.0 || d_hi <= 0.0) res.escaped = true;
    // delta_w = r - d; the wall is flat, so R* = r (doc/design.rst, "Cube")
    const ContactResult lo = contact_law(law, Yw, r, r - d_lo);
    const ContactResult hi = contact_law(law, Yw, r, r - d_hi);
    res.wall_force[2 * k] = lo.fmag;
    res.wall_force[2 * k + 1] = hi.fmag;
    res.f[k] = lo.fmag - hi.fmag;    // wall lo pushes +k, wall hi pushes -k (into the cube)
    res.energy += lo.energy + hi.energy;
    if (lo.fmag > 0.0) ++res.ncontact;
    if (hi.fmag > 0.0) ++res.ncontact;
  }
}

// (W4) solid volume fraction phi = sum_i (pi/6) d_i^3 / X^3, given sum_d3 = sum_i d_i^3
// over the spheres (diameters, not radii).
inline double packing_fraction(double sum_d3, double X)
{
  return kPi / 6.0 * sum_d3 / (X * X * X);    // (W4)
}

// Diagonal virial of the wall forces on one sphere, as the stock LAMMPS wall fixes
// tally it (force times the distance from the wall plane to the centre):
//   vir_k = F_lo,k d_lo,k + F_hi,k d_hi,k   (d as in cube_walls)
inline void cube_wall_virial(const double c[3], double X, const double x[3], const WallResult &res,
                             double vir[3])
{
  for (int k = 0; k < 3; ++k) {
    double d_lo, d_hi;
    wall_distances(c, X, x, k, d_lo, d_hi);
    vir[k] = res.wall_force[2 * k] * d_lo + res.wall_force[2 * k + 1] * d_hi;
  }
}

// Mean wall pressure p = F / (6 X^2): total wall force over the six faces.
inline double mean_wall_pressure(double F, double X)
{
  return F / (kCubeNumWalls * X * X);
}

// Work of the walls on the spheres over one velocity-Verlet step in which the
// side goes from X_prev to X_now and the total wall force from F_prev to F_now:
// the trapezoidal rule for int F v_w dt with v_w dt = -1/2 dX (doc/design.rst, "Cube"),
//   dW = 1/2 (F_prev + F_now) * (-1/2) (X_now - X_prev).
// Together with the trapezoidal work of velocity Verlet on the atoms this closes
// the energy balance to O(dt^2); for forces linear in X at fixed x it is exact.
inline double wall_work_increment(double F_prev, double F_now, double X_prev, double X_now)
{
  return 0.5 * (F_prev + F_now) * (-0.5 * (X_now - X_prev));    // (W3)
}

// Side length of a linear ramp from X0 (at step `begin`) to X1 (at step `end`),
// held at X0 before and X1 after; a degenerate ramp (end <= begin) gives X0.
inline double ramp_side(double X0, double X1, double step, double begin, double end)
{
  if (!(end > begin)) return X0;
  double frac = (step - begin) / (end - begin);
  if (frac <= 0.0) return X0;
  if (frac >= 1.0) return X1;    // exactly X1 at and after the end
  return X0 + (X1 - X0) * frac;
}

// Stress control of the side: dX/dt = X (p - P) / (P tau), target P > 0, tau > 0.
// The cube shrinks while the mean wall pressure p is below P and grows while it is
// above; tau is the time in which X changes by a factor e at a pressure error of P
// (at p = 0 the cube shrinks as X0 exp(-t/tau)).
inline double pressure_control_rate(double p, double P, double tau, double X)
{
  return X * (p - P) / (P * tau);
}

/* ----------------------------------------------------------------------
   the spherical shell (W5)-(W6)
------------------------------------------------------------------------- */

// (W5) rho = |x - c| and the overlap delta = r + rho - D/2 of a sphere with the shell
inline double shell_overlap(const double c[3], double D, const double x[3], double r, double &rho)
{
  const double dx[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
  rho = std::sqrt(dot3(dx, dx));
  return r + rho - 0.5 * D;    // (W5) delta = r + rho - R_s
}

// (W5) distance from the centre x to the shell, R_s - rho (negative outside)
inline double shell_wall_distance(const double c[3], double D, const double x[3])
{
  double rho;
  shell_overlap(c, D, x, 0.0, rho);
  return 0.5 * D - rho;
}

// Whether the sphere is clear of the shell (delta < 0): then sphere_wall() gives no force,
// energy, contact or escape (rho < R_s - r < R_s), and the caller may skip it.
inline bool sphere_interior(const double c[3], double D, const double x[3], double r)
{
  double rho;
  return shell_overlap(c, D, x, r, rho) < 0.0;
}

// (W5) R* = r R_s / (R_s - r): a sphere inside a concave shell (curvatures 1/r and -1/R_s);
// R_s > r
inline double shell_effective_radius(double r, double Rs)
{
  return r * Rs / (Rs - r);
}

// The shell (centre c, diameter D) on one sphere (centre x, radius r): the force into the
// shell in res.f, its magnitude in res.wall_force[0] (the other five 0), the energy, the
// contact, the escape (rho >= R_s) and res.shell_conjugate (W6). Hertz needs D > 2 r. At
// rho = 0 (a sphere larger than the shell, at its centre) the direction is undefined: the
// net force is 0 by symmetry, the magnitude is kept.
inline void sphere_wall(ContactLaw law, double Yw, const double c[3], double D, const double x[3],
                        double r, WallResult &res)
{
  double rho;
  const double delta = shell_overlap(c, D, x, r, rho);
  const double Rs = 0.5 * D;
  const double rstar = law == ContactLaw::hertz ? shell_effective_radius(r, Rs) : r;
  const ContactResult cr = contact_law(law, Yw, rstar, delta);
  for (double &fw : res.wall_force) fw = 0.0;
  res.wall_force[0] = cr.fmag;
  res.energy = cr.energy;
  res.ncontact = cr.fmag > 0.0 ? 1 : 0;
  res.escaped = rho >= Rs;
  const double f_over_rho = rho > 0.0 ? cr.fmag / rho : 0.0;
  for (int k = 0; k < 3; ++k) res.f[k] = -f_over_rho * (x[k] - c[k]);    // along -(x - c)/rho
  // (W6) -dE/dR_s = F (from delta) - dE/dR* dR*/dR_s; E ~ sqrt(R*) (hertz), so
  // dE/dR* = E / (2 R*) and dR*/dR_s = -r^2 / (R_s - r)^2: F + E r / (2 R_s (R_s - r))
  res.shell_conjugate = cr.fmag;
  if (law == ContactLaw::hertz && cr.fmag > 0.0)
    res.shell_conjugate += cr.energy * r / (2.0 * Rs * (Rs - r));
}

// Virial of the shell's force on one sphere, as cube_wall_virial tallies a wall's (force
// times the distance from the wall to the centre, along the normal): with the inward normal
// e = -(x - c)/rho and d = R_s - rho, W_kl = F d e_k e_l; order xx yy zz xy xz yz (LAMMPS's).
// At rho = 0 the direction average, F d / 3 on the diagonal.
inline void sphere_wall_virial(const double c[3], double D, const double x[3],
                               const WallResult &res, double vir[6])
{
  const double dx[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
  const double rho = std::sqrt(dot3(dx, dx));
  const double Fd = res.wall_force[0] * (0.5 * D - rho);
  if (!(rho > 0.0)) {
    for (int k = 0; k < 3; ++k) vir[k] = Fd / 3.0;
    for (int k = 3; k < 6; ++k) vir[k] = 0.0;
    return;
  }
  const double e[3] = {dx[0] / rho, dx[1] / rho, dx[2] / rho};    // e_k e_l: the sign cancels
  vir[0] = Fd * e[0] * e[0];
  vir[1] = Fd * e[1] * e[1];
  vir[2] = Fd * e[2] * e[2];
  vir[3] = Fd * e[0] * e[1];
  vir[4] = Fd * e[0] * e[2];
  vir[5] = Fd * e[1] * e[2];
}

// (W5) mean pressure on the shell p = F / (pi D^2), its area
inline double mean_shell_pressure(double F, double D)
{
  return F / (kPi * D * D);
}

// (W6) phi = sum_i d_i^3 / D^3: the spheres' volume over the shell's (pi/6 cancels)
inline double shell_packing_fraction(double sum_d3, double D)
{
  return sum_d3 / (D * D * D);    // (W6)
}

}    // namespace membrane

#endif
