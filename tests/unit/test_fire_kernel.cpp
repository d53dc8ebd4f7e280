// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_fire_kernel.h: the FIRE 2.0 rules (R2)-(R4) step by step, and a
// relaxation of a stiff and a soft harmonic mode with velocity Verlet (the order of fix
// membrane/fire: half kick, drift, force, half kick, then the rules).
#include "membrane_fire_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using membrane::FireAction;
using membrane::FireParams;
using membrane::FireState;
using membrane::FireSums;

FireParams params(double dt)
{
  FireParams p;
  p.dt_max = 10.0 * dt;
  p.dt_min = 0.02 * dt;
  return p;
}

FireSums sums(double power, double vv = 4.0, double ff = 1.0, double ww = 9.0, double tt = 4.0)
{
  FireSums s;
  s.power = power;
  s.vv = vv;
  s.ff = ff;
  s.ww = ww;
  s.tt = tt;
  return s;
}

}    // namespace

// (R2): mixing with 1 - alpha and alpha |v|/|f| (translation and rotation apart); dt and
// alpha unchanged for the first N_delay steps
TEST(FireKernel, MixingAndTheDelay)
{
  const FireParams p = params(1.0);
  FireState s;
  s.dt = 1.0;
  for (long n = 1; n <= p.delay; n++) {
    const FireAction a = membrane::fire_step(s, p, sums(1.0));
    EXPECT_TRUE(a.mix);
    EXPECT_FALSE(a.stop);
    EXPECT_DOUBLE_EQ(a.v_keep, 1.0 - p.alpha0);
    EXPECT_DOUBLE_EQ(a.v_push, p.alpha0 * 2.0);    // sqrt(4 / 1)
    EXPECT_DOUBLE_EQ(a.w_push, p.alpha0 * 1.5);    // sqrt(9 / 4)
    EXPECT_DOUBLE_EQ(s.dt, 1.0);
    EXPECT_DOUBLE_EQ(s.alpha, p.alpha0);
  }
  membrane::fire_step(s, p, sums(1.0));    // step N_delay + 1
  EXPECT_DOUBLE_EQ(s.dt, p.f_inc);
  EXPECT_DOUBLE_EQ(s.alpha, p.alpha0 * p.f_alpha);
  for (int n = 0; n < 100; n++) membrane::fire_step(s, p, sums(1.0));
  EXPECT_DOUBLE_EQ(s.dt, p.dt_max);    // bounded
}

// (R3): within the initial delay P <= 0 stops the atoms but keeps dt; later it halves dt,
// resets alpha, and the half step back uses the new dt; N_max in a row: stuck
TEST(FireKernel, NegativePowerStopsAndShrinks)
{
  FireParams p = params(1.0);
  FireState s;
  s.dt = 1.0;
  FireAction a = membrane::fire_step(s, p, sums(-1.0));
  EXPECT_TRUE(a.stop);
  EXPECT_FALSE(a.mix);
  EXPECT_DOUBLE_EQ(s.dt, 1.0);    // initial delay
  EXPECT_DOUBLE_EQ(a.dt_back, 0.5);
  for (int n = 0; n < 40; n++) membrane::fire_step(s, p, sums(1.0));
  const double dt_before = s.dt;
  a = membrane::fire_step(s, p, sums(0.0));    // P = 0 counts as P <= 0
  EXPECT_TRUE(a.stop);
  EXPECT_DOUBLE_EQ(s.dt, dt_before * p.f_dec);
  EXPECT_DOUBLE_EQ(s.alpha, p.alpha0);
  EXPECT_DOUBLE_EQ(a.dt_back, 0.5 * s.dt);
  EXPECT_EQ(s.restarts, 2);
  // dt stops at dt_min
  for (int n = 0; n < 100; n++) membrane::fire_step(s, p, sums(-1.0));
  EXPECT_GE(s.dt, p.dt_min);
  EXPECT_LT(s.dt * p.f_dec, p.dt_min);
  // stuck after more than max_negative in a row
  p.max_negative = 5;
  FireState t;
  t.dt = 1.0;
  for (int n = 0; n < 5; n++) EXPECT_FALSE(membrane::fire_step(t, p, sums(-1.0)).stuck);
  EXPECT_TRUE(membrane::fire_step(t, p, sums(-1.0)).stuck);
  membrane::fire_step(t, p, sums(1.0));
  EXPECT_EQ(t.negative_in_row, 0);
  // no half step back when switched off
  p.half_step_back = false;
  EXPECT_DOUBLE_EQ(membrane::fire_step(t, p, sums(-1.0)).dt_back, 0.0);
}

// no push along a vanishing force
TEST(FireKernel, ZeroForceNoPush)
{
  FireState s;
  s.dt = 1.0;
  const FireAction a = membrane::fire_step(s, params(1.0), sums(1.0, 4.0, 0.0, 9.0, 0.0));
  EXPECT_DOUBLE_EQ(a.v_push, 0.0);
  EXPECT_DOUBLE_EQ(a.w_push, 0.0);
}

// Two uncoupled modes, stiffness 1e4 and 1 (unit masses), from x = (1, 1): FIRE with velocity
// Verlet from dt = 0.005 (omega dt = 0.5 for the stiff mode) with dt_max = 0.015 (1.5: stable,
// as fix membrane/fire bounds dt by the contact guard) reaches |f| < 1e-8 in fewer steps than
// the soft mode's critically damped decay at dt would take (e-folding 1 time unit = 200
// steps: 3700 steps to 1e-8)
TEST(FireKernel, RelaxesTwoHarmonicModes)
{
  const double k[2] = {1e4, 1.0};
  double x[2] = {1.0, 1.0}, v[2] = {0.0, 0.0}, f[2];
  const double dt0 = 0.005;
  FireParams p = params(dt0);
  p.dt_max = 3.0 * dt0;
  FireState s;
  s.dt = dt0;
  auto forces = [&]() {
    for (int i = 0; i < 2; i++) f[i] = -k[i] * x[i];
  };
  forces();
  int steps = 0;
  const int limit = 100000;
  for (; steps < limit; steps++) {
    const double h = 0.5 * s.dt;
    for (int i = 0; i < 2; i++) {
      v[i] += h * f[i];
      x[i] += s.dt * v[i];
    }
    forces();
    for (int i = 0; i < 2; i++) v[i] += h * f[i];
    const double fmax = std::max(std::fabs(f[0]), std::fabs(f[1]));
    if (membrane::fire_converged(fmax, 0.0, 1e-8, 0.0)) break;
    FireSums sm;
    for (int i = 0; i < 2; i++) {
      sm.power += f[i] * v[i];
      sm.vv += v[i] * v[i];
      sm.ff += f[i] * f[i];
    }
    const FireAction a = membrane::fire_step(s, p, sm);
    for (int i = 0; i < 2; i++) {
      if (a.mix) v[i] = a.v_keep * v[i] + a.v_push * f[i];
      if (a.stop) {
        x[i] -= a.dt_back * v[i];
        v[i] = 0.0;
      }
    }
    if (a.stop) forces();
  }
  EXPECT_LT(steps, 3700);
  EXPECT_LT(std::fabs(x[0]), 1e-11);
  EXPECT_LT(std::fabs(x[1]), 1e-7);
}
