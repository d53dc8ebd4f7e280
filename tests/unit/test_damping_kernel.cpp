// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_damping_kernel.h.
//
// A free sphere (and a damped harmonic oscillator) is integrated here with the
// same sequence as LAMMPS velocity Verlet with fix nve/bpm/sphere:
//   setup:  forces, post_force (damping with v(0); no tally)
//   step:   half-kick v, omega; drift x; forces; post_force (damping with the
//           half-step v, omega; tally dE_d); half-kick v, omega.

#include "membrane_damping_kernel.h"
#include "membrane_test_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

struct Sample {
  double t;       // time
  double v[3];    // full-step velocity v(n)
  double w[3];    // full-step angular velocity omega(n)
  double ke;      // translational + rotational kinetic energy at step n
  double pe;      // spring energy (oscillator only)
  double ed;      // dissipated energy tallied up to step n
};

enum class Tally { corrected, naive };

struct Body {
  double m = 1.0, radius = 0.5;
  double gamma_t = 0.0, gamma_r = 0.0;
  double kspring = 0.0;    // harmonic tether to the origin (0: free body)
  double dt = 1e-3;
  double v0[3] = {0.3, -1.1, 0.7};
  double w0[3] = {2.0, 0.5, -1.3};
  double x0[3] = {0.0, 0.0, 0.0};
  Tally tally = Tally::corrected;
};

double dot(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// runs nsteps steps and returns the samples at steps 0..nsteps
std::vector<Sample> simulate(const Body &s, int nsteps)
{
  const double m = s.m, I = membrane::sphere_inertia(s.m, s.radius), dt = s.dt;
  double x[3], v[3], w[3], f[3], t[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = s.x0[k];
    v[k] = s.v0[k];
    w[k] = s.w0[k];
  }
  auto compute_forces = [&]() {
    for (int k = 0; k < 3; ++k) {
      f[k] = -s.kspring * x[k];
      t[k] = 0.0;
    }
  };
  auto post_force = [&]() {
    if (s.tally == Tally::corrected)    // as fix membrane/damping: translation, then rotation
      return membrane::apply_damping(s.gamma_t, m, dt, v, f) +
          membrane::apply_damping(s.gamma_r, I, dt, w, t);
    // naive tally: force times drift, dE = gamma dt |u|^2
    const double de = s.gamma_t * dt * dot(v, v) + s.gamma_r * dt * dot(w, w);
    double fd[3], td[3];
    membrane::damping_force(s.gamma_t, v, fd);
    membrane::damping_force(s.gamma_r, w, td);
    for (int k = 0; k < 3; ++k) {
      f[k] += fd[k];
      t[k] += td[k];
    }
    return de;
  };
  auto sample = [&](int n, double ed) {
    Sample smp;
    smp.t = n * dt;
    for (int k = 0; k < 3; ++k) {
      smp.v[k] = v[k];
      smp.w[k] = w[k];
    }
    smp.ke = 0.5 * m * dot(v, v) + 0.5 * I * dot(w, w);
    smp.pe = 0.5 * s.kspring * dot(x, x);
    smp.ed = ed;
    return smp;
  };

  std::vector<Sample> out;
  out.reserve(nsteps + 1);
  double ed = 0.0;
  compute_forces();
  (void) post_force();    // setup: damping force with v(0), nothing dissipated yet
  out.push_back(sample(0, ed));
  for (int n = 1; n <= nsteps; ++n) {
    const double dtfm = 0.5 * dt / m, dtfi = 0.5 * dt / I;
    for (int k = 0; k < 3; ++k) {
      v[k] += dtfm * f[k];    // half-kick
      w[k] += dtfi * t[k];
      x[k] += dt * v[k];    // drift
    }
    compute_forces();
    ed += post_force();    // v, w are the half-step values here
    for (int k = 0; k < 3; ++k) {
      v[k] += dtfm * f[k];    // half-kick
      w[k] += dtfi * t[k];
    }
    out.push_back(sample(n, ed));
  }
  return out;
}

double inertia(const Body &s)
{
  return membrane::sphere_inertia(s.m, s.radius);
}

// max over the run of |KE + PE + E_d - E(0)| / E(0)
double max_energy_error(const std::vector<Sample> &run)
{
  const double e0 = run[0].ke + run[0].pe;
  double err = 0.0;
  for (const Sample &smp : run) err = std::max(err, std::fabs(smp.ke + smp.pe + smp.ed - e0) / e0);
  return err;
}

}    // namespace

/* ---------------------------------------------------------------------- */

TEST(DampingKernel, ForceTorqueAndInertia)
{
  const double v[3] = {1.0, -2.0, 3.0}, w[3] = {-0.5, 0.25, 4.0};
  double fd[3], td[3];
  membrane::damping_force(2.5, v, fd);
  membrane::damping_force(0.3, w, td);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(fd[k], -2.5 * v[k]);
    EXPECT_DOUBLE_EQ(td[k], -0.3 * w[k]);
  }
  EXPECT_DOUBLE_EQ(membrane::sphere_inertia(2.0, 0.5), 0.4 * 2.0 * 0.25);
  // apply_damping adds to what is already there, and returns the increment (D2) of the total
  double f[3] = {1.0, 1.0, 1.0}, t[3] = {0.0, -1.0, 0.0};
  const double dE_t = membrane::apply_damping(2.5, 1.0, 1e-3, v, f);
  const double dE_r = membrane::apply_damping(0.3, 0.1, 1e-3, w, t);
  EXPECT_DOUBLE_EQ(dE_t, membrane::dissipation_increment(2.5, v, f, 1.0, 1e-3));
  EXPECT_DOUBLE_EQ(dE_r, membrane::dissipation_increment(0.3, w, t, 0.1, 1e-3));
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(f[k], 1.0 - 2.5 * v[k]);
    EXPECT_DOUBLE_EQ(t[k], (k == 1 ? -1.0 : 0.0) - 0.3 * w[k]);
  }
}

TEST(DampingKernel, FreeBodyIncrementMatchesGeneralForm)
{
  const double u[3] = {0.4, -0.9, 1.7};
  const double gamma = 3.0, m = 2.0, dt = 1e-3;
  double ftot[3];
  membrane::damping_force(gamma, u, ftot);
  const double general = membrane::dissipation_increment(gamma, u, ftot, m, dt);
  const double free = membrane_test::dissipation_increment_free(gamma, u, m, dt);
  const double closed = gamma * dt * dot(u, u) * (1.0 + gamma * dt / (2.0 * m));
  EXPECT_NEAR(general, closed, 1e-14 * closed);
  EXPECT_NEAR(free, closed, 1e-14 * closed);
}

TEST(DampingKernel, VelocityAndSpinDecayExponentially)
{
  // a = gamma dt/m = 1e-3 (and the same for rotation: gamma_r dt/I = 1e-3).
  // The scheme is explicit Euler for the damping: relative error ~ gamma^2 t dt/(2 m^2),
  // so 1e-4 holds up to gamma t/m = 0.15 at a = 1e-3, and up to 1.5 at a = 1e-4.
  for (double a : {1e-3, 1e-4}) {
    Body s;
    s.dt = 1e-3;
    s.gamma_t = a * s.m / s.dt;
    s.gamma_r = a * inertia(s) / s.dt;
    // run to gamma t/m = horizon, where the error n a^2/2 = horizon a/2 is 7.5e-5
    const double horizon = 1.5e-4 / a;
    const int nsteps = static_cast<int>(std::lround(horizon / a));
    ASSERT_GT(nsteps, 100);
    const auto run = simulate(s, nsteps);
    for (const Sample &smp : run) {
      const double decay_v = std::exp(-s.gamma_t * smp.t / s.m);
      const double decay_w = std::exp(-s.gamma_r * smp.t / inertia(s));
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(smp.v[k], s.v0[k] * decay_v, 1e-4 * std::fabs(s.v0[k] * decay_v));
        EXPECT_NEAR(smp.w[k], s.w0[k] * decay_w, 1e-4 * std::fabs(s.w0[k] * decay_w));
      }
    }
    // and it has decayed substantially (e^-0.15, e^-1.5)
    EXPECT_LT(run.back().v[1] / s.v0[1], std::exp(-0.9 * horizon));
  }
}

TEST(DampingKernel, DecayFollowsTheDiscreteLawExactly)
{
  // v(n) = v0 (1 - a/2)^2 (1 - a)^(n-1), n >= 1: documents the scheme (first order)
  Body s;
  s.gamma_t = 1.0;
  s.gamma_r = 0.05;
  const double a = s.gamma_t * s.dt / s.m, ar = s.gamma_r * s.dt / inertia(s);
  const auto run = simulate(s, 3000);
  for (std::size_t n = 1; n < run.size(); ++n) {
    const double gv = (1 - a / 2) * (1 - a / 2) * std::pow(1 - a, static_cast<double>(n) - 1.0);
    const double gw = (1 - ar / 2) * (1 - ar / 2) * std::pow(1 - ar, static_cast<double>(n) - 1.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(run[n].v[k], s.v0[k] * gv, 1e-12 * std::fabs(s.v0[k]));
      EXPECT_NEAR(run[n].w[k], s.w0[k] * gw, 1e-12 * std::fabs(s.w0[k]));
    }
  }
}

TEST(DampingKernel, KineticPlusDissipatedIsConserved)
{
  // translation and rotation together, a = 1e-3 for both, 8 decay times
  Body s;
  s.gamma_t = 1e-3 * s.m / s.dt;
  s.gamma_r = 1e-3 * inertia(s) / s.dt;
  const auto run = simulate(s, 8000);
  const double ke0 = run[0].ke;
  double prev = 0.0;
  for (const Sample &smp : run) {
    EXPECT_NEAR(smp.ke + smp.ed, ke0, 1e-4 * ke0) << "t " << smp.t;
    EXPECT_GE(smp.ed, 0.0);
    EXPECT_GE(smp.ed, prev);    // monotone
    prev = smp.ed;
  }
  EXPECT_LT(run.back().ke, 1e-6 * ke0);    // it has all gone into E_d
  EXPECT_NEAR(run.back().ed, ke0, 1e-4 * ke0);
}

TEST(DampingKernel, EnergyErrorMatchesTheDocumentedFormula)
{
  // KE(n) + E_d(n) - KE(0) = KE(0) [-a^2/4 + q^{2n} ((1 + a^2/(4q))^2 - 1 + a^2/4)],
  // a = gamma dt/m, q = 1 - a, n >= 1 (translation only)
  Body s;
  s.gamma_t = 20.0;    // a = 0.02 makes the O(a^2) error well above roundoff
  s.gamma_r = 0.0;
  s.w0[0] = s.w0[1] = s.w0[2] = 0.0;
  const double a = s.gamma_t * s.dt / s.m, q = 1.0 - a;
  const auto run = simulate(s, 500);
  const double ke0 = run[0].ke;
  const double c = (1 + a * a / (4 * q)) * (1 + a * a / (4 * q)) - 1 + a * a / 4;
  for (std::size_t n = 1; n < run.size(); ++n) {
    const double predicted = -a * a / 4 + std::pow(q, 2.0 * static_cast<double>(n)) * c;
    EXPECT_NEAR((run[n].ke + run[n].ed - ke0) / ke0, predicted, 1e-3 * a * a) << n;
  }
}

TEST(DampingKernel, SecondOrderConvergence)
{
  // halving dt reduces the max KE + E_d error over a fixed time by ~4
  double prev_err = 0.0;
  for (double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
    Body s;
    s.dt = dt;
    s.gamma_t = 2.0;
    s.gamma_r = 2.0 * inertia(s);
    const auto run = simulate(s, static_cast<int>(std::lround(2.0 / dt)));    // 4 decay times
    const double err = max_energy_error(run);
    if (prev_err > 0.0) { EXPECT_GT(prev_err / err, 3.0) << "dt " << dt; }
    prev_err = err;
  }
}

TEST(DampingKernel, PlainForceTimesDriftTallyIsOnlyFirstOrder)
{
  // why the correction term is there: dE_d = gamma dt |u|^2 leaves KE + E_d short
  // by ~ gamma dt/(2m) KE(0), i.e. 5e-4 at a = 1e-3, and halving dt halves it
  double prev_err = 0.0;
  for (double dt : {2e-3, 1e-3}) {
    Body s;
    s.dt = dt;
    s.gamma_t = 1.0;
    s.gamma_r = inertia(s);
    s.tally = Tally::naive;
    const auto run = simulate(s, static_cast<int>(std::lround(8.0 / dt)));
    const double err = max_energy_error(run);
    const double a = s.gamma_t * dt / s.m;
    EXPECT_NEAR(err, 0.5 * a, 0.05 * 0.5 * a);
    if (prev_err > 0.0) { EXPECT_NEAR(prev_err / err, 2.0, 0.1); }
    prev_err = err;
  }
}

TEST(DampingKernel, DampedOscillatorWithOtherForces)
{
  // spring + damping: KE + PE + E_d conserved to O(dt^2) with the general tally,
  // which uses the total force (spring included) present at post_force
  double prev_err = 0.0;
  for (double dt : {4e-3, 2e-3, 1e-3}) {
    Body s;
    s.dt = dt;
    s.kspring = 100.0;    // omega_0 = 10, period 0.63
    s.gamma_t = 0.5;      // underdamped, decay time 2
    s.gamma_r = 0.5 * inertia(s);
    s.x0[0] = 0.1;
    s.x0[1] = -0.05;
    const auto run = simulate(s, static_cast<int>(std::lround(6.0 / dt)));
    const double err = max_energy_error(run);
    EXPECT_LT(err, 1e-3);
    if (prev_err > 0.0) { EXPECT_GT(prev_err / err, 3.0) << "dt " << dt; }
    prev_err = err;
    double prev = 0.0;
    for (const Sample &smp : run) {
      EXPECT_GE(smp.ed, prev);
      prev = smp.ed;
    }
  }
}
