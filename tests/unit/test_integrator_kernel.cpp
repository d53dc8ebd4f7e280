// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_integrator_kernel.h: the three orientation updates (I3) against the
// closed form of a free rigid rotation (a sphere spins about a fixed axis at constant omega).
#include "membrane_integrator_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using membrane::OrientationUpdate;

constexpr double kQ0[4] = {0.5, 0.5, -0.5, 0.5};    // a unit quaternion off every axis

// the unit quaternion of the rotation by `angle` about the unit vector n, applied to q0
void closed_form(const double n[3], double angle, const double q0[4], double q[4])
{
  const double R[4] = {std::cos(0.5 * angle), std::sin(0.5 * angle) * n[0],
                       std::sin(0.5 * angle) * n[1], std::sin(0.5 * angle) * n[2]};
  membrane::quat_product(R, q0, q);
}

// the rotation angle that takes b to a (both unit): 2 acos |a . b|, robust near 0
double angle_between(const double a[4], const double b[4])
{
  double diff = 0.0, sum = 0.0;
  for (int k = 0; k < 4; k++) {
    diff += (a[k] - b[k]) * (a[k] - b[k]);
    sum += (a[k] + b[k]) * (a[k] + b[k]);
  }
  return 4.0 * std::atan2(std::sqrt(std::min(diff, sum)), std::sqrt(std::max(diff, sum)));
}

struct Spin {
  double n[3];    // axis
  double rate;    // |omega|
};

const Spin kSpin{{2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0}, 3.0};

// q after `steps` updates of time step dt at the constant omega of kSpin
void spin(OrientationUpdate rule, double dt, int steps, double q[4])
{
  const double w[3] = {kSpin.rate * kSpin.n[0], kSpin.rate * kSpin.n[1], kSpin.rate * kSpin.n[2]};
  for (int k = 0; k < 4; k++) q[k] = kQ0[k];
  for (int s = 0; s < steps; s++) membrane::rotate(rule, q, w, dt);
}

double error_after(OrientationUpdate rule, double dt, int steps)
{
  double q[4], exact[4];
  spin(rule, dt, steps, q);
  closed_form(kSpin.n, kSpin.rate * dt * steps, kQ0, exact);
  return angle_between(q, exact);
}

}    // namespace

// exact: the closed form to round-off after 1e4 steps of theta = 0.03
TEST(IntegratorKernel, ExactUpdateIsTheClosedForm)
{
  EXPECT_LT(error_after(OrientationUpdate::exact, 0.01, 10000), 1e-10);
}

// cayley: each step is the rotation by 4 atan(theta/4) about omega, exactly
TEST(IntegratorKernel, CayleyStepIsARotationByFourArctanQuarterTheta)
{
  const double dt = 0.01, theta = kSpin.rate * dt;
  const int steps = 1000;
  double q[4], expected[4];
  spin(OrientationUpdate::cayley, dt, steps, q);
  closed_form(kSpin.n, steps * 4.0 * std::atan(0.25 * theta), kQ0, expected);
  EXPECT_LT(angle_between(q, expected), 1e-12);
  // and so it lags the closed form by theta^3/48 per step (to O(theta^5))
  EXPECT_NEAR(error_after(OrientationUpdate::cayley, dt, steps), steps * std::pow(theta, 3) / 48.0,
              1e-3 * steps * std::pow(theta, 3) / 48.0);
}

// the three are second order (local error theta^3); cayley's angle error is half of
// richardson's (theta^3/48 against theta^3/24 per step: see the kernel's comment)
TEST(IntegratorKernel, CayleyIsAtLeastAsAccurateAsRichardson)
{
  const int steps = 2000;
  for (double dt : {0.02, 0.01, 0.005}) {
    const double theta = kSpin.rate * dt;
    const double richardson = error_after(OrientationUpdate::richardson, dt, steps);
    const double cayley = error_after(OrientationUpdate::cayley, dt, steps);
    EXPECT_NEAR(richardson, steps * std::pow(theta, 3) / 24.0, 0.05 * richardson) << dt;
    EXPECT_LT(cayley, 0.55 * richardson) << dt;
  }
}

// no normalisation in cayley and exact: |q| stays 1 to round-off over 1e6 steps
TEST(IntegratorKernel, UpdatesKeepUnitNorm)
{
  for (auto rule :
       {OrientationUpdate::cayley, OrientationUpdate::exact, OrientationUpdate::richardson}) {
    double q[4];
    spin(rule, 1e-3, 1000000, q);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    EXPECT_NEAR(norm, 1.0, 1e-12) << static_cast<int>(rule);
  }
}

// no spin, no change (exact guards the division by |omega|)
TEST(IntegratorKernel, ZeroSpinLeavesTheOrientation)
{
  const double w[3] = {0.0, 0.0, 0.0};
  for (auto rule :
       {OrientationUpdate::cayley, OrientationUpdate::exact, OrientationUpdate::richardson}) {
    double q[4] = {kQ0[0], kQ0[1], kQ0[2], kQ0[3]};
    membrane::rotate(rule, q, w, 0.1);
    for (int k = 0; k < 4; k++) EXPECT_DOUBLE_EQ(q[k], kQ0[k]);
  }
}

// a step back by -dt undoes a step by dt (fix membrane/fire's half step back)
TEST(IntegratorKernel, BackwardStepUndoesForwardStep)
{
  const double w[3] = {1.0, -2.0, 0.5};
  for (auto rule : {OrientationUpdate::cayley, OrientationUpdate::exact}) {
    double q[4] = {kQ0[0], kQ0[1], kQ0[2], kQ0[3]};
    membrane::rotate(rule, q, w, 0.05);
    membrane::rotate(rule, q, w, -0.05);
    for (int k = 0; k < 4; k++) EXPECT_NEAR(q[k], kQ0[k], 1e-15);
  }
}
