/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: FIRE 2.0 relaxation rules for translating and rotating
   spheres (header-only).

   Used by fix membrane/fire. No LAMMPS includes.

   Reference: doc/design.rst, "Relaxation" (R1)-(R4); J. Guenole, W. G. Noehring, A. Vaid,
   F. Houlle, Z. Xie, A. Prakash, E. Bitzek, "Assessment and optimization of the fast inertial
   relaxation engine (FIRE) for energy minimization in atomistic simulations and its
   implementation in LAMMPS", Comput. Mater. Sci. 175, 109584 (2020), Algorithm 2 and
   Table 1 (the defaults below), as LAMMPS's min_style fire implements it (src/min_fire.cpp).

   Every step, after the integrator's second half kick (v, omega, f, t at the same step):
   (R1) power        P = sum_i f_i . v_i + t_i . omega_i
   (R2) P > 0: mixing v <- (1 - alpha) v + alpha |v| f/|f|, and omega <- (1 - alpha) omega +
        alpha |omega| t/|t| (norms over all atoms, translation and rotation apart: they have
        different units); after more than N_delay steps with P > 0: dt <- min(dt f_inc,
        dt_max), alpha <- alpha f_alpha
   (R3) P <= 0: unless within the first N_delay steps (initial delay): dt <- dt f_dec if that
        stays >= dt_min, alpha <- alpha_0; half step back x <- x - dt/2 v (and the
        orientations by -dt/2 omega); v = omega = 0; more than N_max such steps in a row:
        stop (the relaxation is stuck)
   (R4) converged: max_i |f_i| <= f_tol and max_i |t_i| <= t_tol
   The mixing acts on the full-step velocities before the next step's half kick (Bitzek et
   al. 2006's order: MD step, then P and mixing); min_style fire mixes after the half kick.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_FIRE_KERNEL_H
#define MEMBRANE_FIRE_KERNEL_H

#include "membrane_kernel_defs.h"

#include <algorithm>
#include <cmath>

namespace membrane {

// Guenole et al. 2020, Table 1 (LAMMPS min_modify defaults); dt bounds as multiples of the
// run's time step
struct FireParams {
  double alpha0 = 0.25;    // alpha_start
  double f_alpha = 0.99;
  double f_inc = 1.1;
  double f_dec = 0.5;
  long delay = 20;             // N_delay
  long max_negative = 2000;    // N_P<0 max (0: no limit)
  bool initial_delay = true;
  bool half_step_back = true;
  double dt_max = 0.0;    // absolute bounds, set by the caller
  double dt_min = 0.0;
};

// What a relaxation carries from step to step (the restart data of fix membrane/fire)
struct FireState {
  double dt = 0.0;
  double alpha = 0.25;
  long steps = 0;            // steps taken in this relaxation
  long last_negative = 0;    // step of the last P <= 0 (0: the start)
  long negative_in_row = 0;
  long restarts = 0;    // P <= 0 events (velocities set to zero)
};

// The global sums of one step (translation and rotation apart)
struct FireSums {
  double power = 0.0;           // (R1)
  double vv = 0.0, ff = 0.0;    // sum |v|^2, sum |f|^2
  double ww = 0.0, tt = 0.0;    // sum |omega|^2, sum |t|^2
};

// What the caller does to every atom after fire_step
struct FireAction {
  bool mix = false;    // (R2): v <- v_keep v + v_push f, omega <- w_keep omega + w_push t
  double v_keep = 1.0, v_push = 0.0;
  double w_keep = 1.0, w_push = 0.0;
  bool stop = false;    // (R3): half step back by dt_back, then v = omega = 0
  double dt_back = 0.0;
  bool stuck = false;    // (R3): more than max_negative P <= 0 steps in a row
};

// |u| / |g| * alpha, the push of (R2); none for a vanishing force
inline double fire_push(double alpha, double uu, double gg)
{
  return gg > 0.0 ? alpha * std::sqrt(uu / gg) : 0.0;
}

// One step of the FIRE 2.0 rules (R2), (R3): updates the state, returns the action
inline FireAction fire_step(FireState &s, const FireParams &p, const FireSums &sums)
{
  FireAction act;
  s.steps++;
  if (sums.power > 0.0) {    // (R2)
    s.negative_in_row = 0;
    act.mix = true;
    act.v_keep = act.w_keep = 1.0 - s.alpha;
    act.v_push = fire_push(s.alpha, sums.vv, sums.ff);
    act.w_push = fire_push(s.alpha, sums.ww, sums.tt);
    if (s.steps - s.last_negative > p.delay) {
      s.dt = std::min(s.dt * p.f_inc, p.dt_max);
      s.alpha *= p.f_alpha;
    }
    return act;
  }
  s.last_negative = s.steps;    // (R3)
  const bool delayed = p.initial_delay && s.steps < p.delay;
  if (!delayed) {
    s.alpha = p.alpha0;
    if (s.dt * p.f_dec >= p.dt_min) s.dt *= p.f_dec;
  }
  s.negative_in_row++;
  s.restarts++;
  act.stuck = p.max_negative > 0 && s.negative_in_row > p.max_negative;
  act.stop = true;
  act.dt_back = p.half_step_back ? 0.5 * s.dt : 0.0;
  return act;
}

// (R4)
inline bool fire_converged(double fmax, double tmax, double ftol, double ttol)
{
  return fmax <= ftol && tmax <= ttol;
}

}    // namespace membrane

#endif
