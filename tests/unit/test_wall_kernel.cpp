// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_wall_kernel.h (doc/design.rst, "Cube").

#include "membrane_test_kernels.h"
#include "membrane_wall_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

using membrane::ContactLaw;
using membrane::WallResult;

namespace {

constexpr double kRelTol = 1e-12;
constexpr double kFdRelTol = 1e-7;
constexpr double kPi = 3.14159265358979323846;
constexpr double kYw = 1e6;
const ContactLaw kLaws[] = {ContactLaw::hooke, ContactLaw::hertz};

// wall law written out independently (doc/design.rst, "Cube"; hertz with R* = r)
double wall_force_ref(ContactLaw law, double r, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (law == ContactLaw::hooke) return kYw * delta;
  return 4.0 / 3.0 * kYw * std::sqrt(r) * std::pow(delta, 1.5);
}
double wall_energy_ref(ContactLaw law, double r, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (law == ContactLaw::hooke) return 0.5 * kYw * delta * delta;
  return 8.0 / 15.0 * kYw * std::sqrt(r) * std::pow(delta, 2.5);
}

WallResult walls(ContactLaw law, const double c[3], double X, const double x[3], double r)
{
  WallResult res;
  membrane::cube_walls(law, kYw, c, X, x, r, res);
  return res;
}

}    // namespace

TEST(WallKernel, SphereAtCentreLoadsAllSixWalls)
{
  const double c[3] = {1.5, -2.0, 0.25};
  const double r = 0.5, d = 2.0 * r;
  for (ContactLaw law : kLaws) {
    for (double delta : {1e-4, 1e-2, 0.1}) {
      const double X = d - 2.0 * delta;
      const WallResult res = walls(law, c, X, c, r);
      // the centre of the cube is not exactly representable after c -/+ X/2,
      // so compare with the overlaps the geometry gives on each wall
      const double fref = wall_force_ref(law, r, delta);
      const double eref = wall_energy_ref(law, r, delta);
      for (int w = 0; w < 6; ++w) EXPECT_NEAR(res.wall_force[w], fref, 1e-10 * fref) << w;
      EXPECT_NEAR(membrane_test::total_wall_force(res), 6.0 * fref, 1e-10 * 6.0 * fref);
      EXPECT_NEAR(res.energy, 6.0 * eref, 1e-10 * 6.0 * eref);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(res.f[k], 0.0, 1e-10 * fref);
      EXPECT_EQ(res.ncontact, 6);
      EXPECT_FALSE(res.escaped);
    }
  }
}

TEST(WallKernel, SphereAtCentreExactGeometry)
{
  // c = 0 and dyadic numbers: every overlap is exact, so 1e-12 holds
  const double c[3] = {0.0, 0.0, 0.0}, x[3] = {0.0, 0.0, 0.0};
  const double r = 0.5, delta = 0.0625, X = 2.0 * r - 2.0 * delta;
  for (ContactLaw law : kLaws) {
    const WallResult res = walls(law, c, X, x, r);
    const double fref = wall_force_ref(law, r, delta);
    for (int w = 0; w < 6; ++w) EXPECT_NEAR(res.wall_force[w], fref, kRelTol * fref);
    EXPECT_NEAR(membrane_test::total_wall_force(res), 6.0 * fref, kRelTol * 6.0 * fref);
    EXPECT_NEAR(res.energy, 6.0 * wall_energy_ref(law, r, delta),
                kRelTol * 6.0 * wall_energy_ref(law, r, delta));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(res.f[k], 0.0);
  }
  // hooke: each wall Yw delta, energy 6 x 1/2 Yw delta^2
  const WallResult h = walls(ContactLaw::hooke, c, X, x, r);
  EXPECT_NEAR(h.wall_force[0], kYw * delta, kRelTol * kYw * delta);
  EXPECT_NEAR(h.energy, 3.0 * kYw * delta * delta, kRelTol * 3.0 * kYw * delta * delta);
}

TEST(WallKernel, OffCentreSphereLoadsOnlyTouchedWallsWithSign)
{
  const double c[3] = {0.0, 0.0, 0.0};
  const double X = 10.0, r = 0.5;
  for (ContactLaw law : kLaws) {
    // near xhi (overlap 0.1) and ylo (overlap 0.05), z free
    const double x[3] = {5.0 - 0.4, -5.0 + 0.45, 1.0};
    const WallResult res = walls(law, c, X, x, r);
    const double dxhi = r - (c[0] + 0.5 * X - x[0]);
    const double dylo = r - (x[1] - (c[1] - 0.5 * X));
    EXPECT_EQ(res.ncontact, 2);
    EXPECT_EQ(res.wall_force[0], 0.0);    // xlo
    EXPECT_NEAR(res.wall_force[1], wall_force_ref(law, r, dxhi),
                kRelTol * wall_force_ref(law, r, dxhi));    // xhi
    EXPECT_NEAR(res.wall_force[2], wall_force_ref(law, r, dylo),
                kRelTol * wall_force_ref(law, r, dylo));    // ylo
    EXPECT_EQ(res.wall_force[3], 0.0);
    EXPECT_EQ(res.wall_force[4], 0.0);
    EXPECT_EQ(res.wall_force[5], 0.0);
    // into the cube: xhi pushes -x, ylo pushes +y
    EXPECT_LT(res.f[0], 0.0);
    EXPECT_GT(res.f[1], 0.0);
    EXPECT_EQ(res.f[2], 0.0);
    EXPECT_DOUBLE_EQ(res.f[0], -res.wall_force[1]);
    EXPECT_DOUBLE_EQ(res.f[1], res.wall_force[2]);
    EXPECT_NEAR(res.energy, wall_energy_ref(law, r, dxhi) + wall_energy_ref(law, r, dylo),
                kRelTol * res.energy);
    EXPECT_FALSE(res.escaped);

    // a corner: three walls
    const double xc[3] = {-4.7, 4.8, -4.9};
    const WallResult rc = walls(law, c, X, xc, r);
    EXPECT_EQ(rc.ncontact, 3);
    EXPECT_GT(rc.f[0], 0.0);    // xlo pushes +x
    EXPECT_LT(rc.f[1], 0.0);    // yhi pushes -y
    EXPECT_GT(rc.f[2], 0.0);    // zlo pushes +z
    EXPECT_GT(rc.wall_force[0], 0.0);
    EXPECT_GT(rc.wall_force[3], 0.0);
    EXPECT_GT(rc.wall_force[4], 0.0);

    // well inside: nothing
    const double xi[3] = {1.0, -2.0, 3.0};
    const WallResult ri = walls(law, c, X, xi, r);
    EXPECT_EQ(ri.ncontact, 0);
    EXPECT_EQ(ri.energy, 0.0);
    EXPECT_EQ(membrane_test::total_wall_force(ri), 0.0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(ri.f[k], 0.0);

    // exact touch (d == r): no force
    const double xt[3] = {5.0 - 0.5, 0.0, 0.0};
    const WallResult rt = walls(law, c, X, xt, r);
    EXPECT_EQ(rt.ncontact, 0);
    EXPECT_EQ(rt.wall_force[1], 0.0);
  }
}

TEST(WallKernel, ForceIsMinusEnergyGradient)
{
  const double c[3] = {0.2, -0.1, 0.3};
  const double X = 3.0, r = 0.5;
  // touches xlo, yhi and zhi
  const double x0[3] = {c[0] - 1.5 + 0.42, c[1] + 1.5 - 0.37, c[2] + 1.5 - 0.45};
  const double h = 1e-6;
  for (ContactLaw law : kLaws) {
    const WallResult res = walls(law, c, X, x0, r);
    ASSERT_EQ(res.ncontact, 3);
    for (int k = 0; k < 3; ++k) {
      double xp[3] = {x0[0], x0[1], x0[2]}, xm[3] = {x0[0], x0[1], x0[2]};
      xp[k] += h;
      xm[k] -= h;
      const double dEdx =
          (walls(law, c, X, xp, r).energy - walls(law, c, X, xm, r).energy) / (2.0 * h);
      EXPECT_NEAR(-dEdx, res.f[k], kFdRelTol * std::fabs(res.f[k])) << "axis " << k;
    }
  }
}

TEST(WallKernel, EnergyDerivativeInXIsMinusHalfTotalForce)
{
  // dE/dX = -(sum_w F_w)/2, so dE = sum_w F_w v_w dt with v_w = -dX/dt/2 (inward)
  const double c[3] = {0.0, 0.0, 0.0};
  const double r = 0.5;
  const double x[3] = {0.07, -0.03, 0.11};
  for (ContactLaw law : kLaws) {
    const struct {
      double X;
      int ncontact;
    } cases[] = {{0.76, 6}, {0.9, 4}, {1.02, 3}, {1.2, 1}};
    for (const auto &cs : cases) {
      const double X = cs.X;
      const WallResult res = walls(law, c, X, x, r);
      ASSERT_EQ(res.ncontact, cs.ncontact);
      const double h = 1e-6;
      const double dEdX =
          (walls(law, c, X + h, x, r).energy - walls(law, c, X - h, x, r).energy) / (2.0 * h);
      const double F = membrane_test::total_wall_force(res);
      EXPECT_NEAR(dEdX, -0.5 * F, kFdRelTol * 0.5 * F) << "X " << X;
      // wall_power: rate of work of the walls = dE/dt at fixed sphere position
      for (double dXdt : {-0.3, 0.2}) {
        EXPECT_NEAR(membrane_test::wall_power(res, dXdt), dEdX * dXdt,
                    kFdRelTol * std::fabs(dEdX * dXdt));
      }
      // shrinking cube does positive work on a pressed sphere
      EXPECT_GT(membrane_test::wall_power(res, -1.0), 0.0);
      EXPECT_LT(membrane_test::wall_power(res, +1.0), 0.0);
      EXPECT_DOUBLE_EQ(membrane_test::wall_power(res, -2.0), F);
    }
  }
}

TEST(WallKernel, WorkIntegralMatchesEnergyForQuasiStaticCompression)
{
  // fixed sphere, X shrinking linearly: integral of wall_power dt equals the
  // change of E_ext (the walls' work goes into the wall energy)
  const double c[3] = {0.0, 0.0, 0.0};
  const double x[3] = {0.05, 0.0, -0.02};
  const double r = 0.5;
  for (ContactLaw law : kLaws) {
    const double X0 = 1.0, X1 = 0.9;
    const int n = 20000;
    const double T = 1.0, dt = T / n, dXdt = (X1 - X0) / T;
    double W = 0.0;
    for (int i = 0; i < n; ++i) {
      // midpoint rule
      const double Xm = X0 + dXdt * (i + 0.5) * dt;
      W += membrane_test::wall_power(walls(law, c, Xm, x, r), dXdt) * dt;
    }
    const double dE = walls(law, c, X1, x, r).energy - walls(law, c, X0, x, r).energy;
    EXPECT_GT(W, 0.0);
    EXPECT_NEAR(W, dE, 1e-6 * dE);
  }
}

// The fast path of the fix, for a container (cube or shell) of centre c: over a grid through
// it and a little beyond, through every wall region, a sphere interior(x) calls interior gets
// nothing from result(law, x); one that overlaps a wall, touches it or is outside is not
// interior. Both kinds must occur.
template <class Result, class Interior>
void check_interior_touches_nothing(const double c[3], Result result, Interior interior)
{
  int inside = 0, near = 0;
  for (ContactLaw law : kLaws)
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double u = -1.1 + 2.2 * i / 40.0, v = -1.1 + 2.2 * j / 40.0;
        const double x[3] = {c[0] + u, c[1] + v * 0.5, c[2] + v};
        const WallResult res = result(law, x);
        if (interior(x)) {
          ++inside;
          EXPECT_EQ(res.ncontact, 0);
          EXPECT_FALSE(res.escaped);
          EXPECT_EQ(res.energy, 0.0);
          EXPECT_EQ(res.wall_force[0], 0.0);
          for (int k = 0; k < 3; ++k) EXPECT_EQ(res.f[k], 0.0);
        } else {
          ++near;
          EXPECT_TRUE(res.ncontact > 0 || res.escaped) << u << " " << v;
        }
      }
  EXPECT_GT(inside, 0);
  EXPECT_GT(near, 0);
}

// cube_interior() is the fast path of the fix: a sphere it calls interior gets nothing from
// cube_walls(); one that overlaps a wall, touches it or is outside is not interior.
TEST(WallKernel, InteriorSpheresTouchNoWall)
{
  const double c[3] = {0.3, -0.2, 0.1};
  const double X = 2.0, r = 0.25;
  check_interior_touches_nothing(
      c,
      [&](ContactLaw law, const double *x) {
        return walls(law, c, X, x, r);
      },
      [&](const double *x) {
        return membrane::cube_interior(c, X, x, r);
      });
  // touching a wall exactly (d = r): no force, but not interior either
  const double touch[3] = {c[0] + 0.5 * X - r, c[1], c[2]};
  EXPECT_FALSE(membrane::cube_interior(c, X, touch, r));
}

// cube_wall_distance / shell_wall_distance (compute membrane/bending sites bulk D): the
// nearest wall's distance in closed form, and the same geometry as the contacts: a sphere of
// radius r is clear of every wall exactly when the distance exceeds r
TEST(WallKernel, WallDistanceIsTheContactsGeometry)
{
  const double c[3] = {0.3, -0.2, 0.1};
  const double X = 2.0;
  EXPECT_DOUBLE_EQ(membrane::cube_wall_distance(c, X, c), 1.0);
  EXPECT_DOUBLE_EQ(membrane::shell_wall_distance(c, X, c), 1.0);
  const double near_y[3] = {c[0] + 0.2, c[1] - 0.7, c[2] + 0.1};    // 0.3 from the ylo wall
  EXPECT_NEAR(membrane::cube_wall_distance(c, X, near_y), 0.3, 1e-15);
  const double out_z[3] = {c[0], c[1], c[2] + 1.25};    // 0.25 beyond zhi
  EXPECT_NEAR(membrane::cube_wall_distance(c, X, out_z), -0.25, 1e-15);
  EXPECT_NEAR(membrane::shell_wall_distance(c, X, out_z), -0.25, 1e-15);
  const double diag[3] = {c[0] + 0.3, c[1] + 0.4, c[2]};    // rho = 0.5
  EXPECT_NEAR(membrane::shell_wall_distance(c, X, diag), 0.5, 1e-15);
  int checked = 0;
  for (int a = -6; a <= 6; a++)
    for (int b = -6; b <= 6; b++)
      for (int k = -6; k <= 6; k++) {
        const double x[3] = {c[0] + 0.17 * a, c[1] + 0.16 * b, c[2] + 0.15 * k};
        for (double r : {0.05, 0.25, 0.6}) {
          EXPECT_EQ(membrane::cube_interior(c, X, x, r), membrane::cube_wall_distance(c, X, x) > r);
          EXPECT_EQ(membrane::sphere_interior(c, X, x, r),
                    membrane::shell_wall_distance(c, X, x) > r);
          checked++;
        }
      }
  EXPECT_EQ(checked, 13 * 13 * 13 * 3);
}

TEST(WallKernel, EscapedFlag)
{
  const double c[3] = {0.0, 0.0, 0.0};
  const double X = 2.0, r = 0.5;
  for (ContactLaw law : kLaws) {
    const double inside[3] = {0.99, 0.0, 0.0};
    EXPECT_FALSE(walls(law, c, X, inside, r).escaped);
    const double on_plane[3] = {0.0, -1.0, 0.0};    // d = 0 on ylo
    const WallResult on = walls(law, c, X, on_plane, r);
    EXPECT_TRUE(on.escaped);
    EXPECT_GT(on.f[1], 0.0);                      // still pushed back in
    const double outside[3] = {0.0, 0.0, 1.2};    // beyond zhi
    const WallResult out = walls(law, c, X, outside, r);
    EXPECT_TRUE(out.escaped);
    EXPECT_LT(out.f[2], 0.0);
  }
}

TEST(WallKernel, HertzUsesContactLawWithRstarEqualR)
{
  const double c[3] = {0.0, 0.0, 0.0};
  const double X = 2.0, r = 0.45, delta = 0.03;
  const double x[3] = {1.0 - r + delta, 0.0, 0.0};    // xhi overlap delta
  const WallResult res = walls(ContactLaw::hertz, c, X, x, r);
  const double dgeo = r - (c[0] + 0.5 * X - x[0]);
  const membrane::ContactResult cr = membrane::contact_law(ContactLaw::hertz, kYw, r, dgeo);
  EXPECT_EQ(res.wall_force[1], cr.fmag);
  EXPECT_EQ(res.energy, cr.energy);
}

TEST(WallKernel, PackingFraction)
{
  // one sphere of diameter 1 in a unit cube: pi/6
  EXPECT_NEAR(membrane::packing_fraction(1.0, 1.0), kPi / 6.0, 1e-15);
  // fcc: 4 spheres of diameter a/sqrt(2) in a cube of side a: pi/(3 sqrt 2)
  const double a = 2.7, dfcc = a / std::sqrt(2.0);
  EXPECT_NEAR(membrane::packing_fraction(4.0 * dfcc * dfcc * dfcc, a), kPi / (3.0 * std::sqrt(2.0)),
              kRelTol);
  // a mixed set: diameters 1, 0.8, 1.2 in X = 3
  const double ds[3] = {1.0, 0.8, 1.2};
  double sum_d3 = 0.0, vol = 0.0;
  for (double d : ds) {
    sum_d3 += d * d * d;
    vol += 4.0 / 3.0 * kPi * std::pow(0.5 * d, 3);
  }
  EXPECT_NEAR(membrane::packing_fraction(sum_d3, 3.0), vol / 27.0, kRelTol * vol / 27.0);
}

TEST(WallKernel, MeanWallPressure)
{
  // one sphere at the centre, hooke: F = 6 Yw delta on a cube of side X
  const double c[3] = {0.0, 0.0, 0.0};
  const double r = 0.5, delta = 0.01, X = 2.0 * (r - delta);
  const WallResult res = walls(ContactLaw::hooke, c, X, c, r);
  const double F = membrane_test::total_wall_force(res);
  EXPECT_NEAR(membrane::mean_wall_pressure(F, X), 6.0 * kYw * delta / (6.0 * X * X),
              kRelTol * kYw * delta / (X * X));
  EXPECT_DOUBLE_EQ(membrane::mean_wall_pressure(12.0, 0.5), 12.0 / 1.5);
}

TEST(WallKernel, WorkIncrementIsTrapezoidalAndExactForLinearForce)
{
  // constant force: equals wall_power * dt
  const double c[3] = {0.0, 0.0, 0.0};
  const double r = 0.5;
  const WallResult res = walls(ContactLaw::hooke, c, 0.98, c, r);
  const double F = membrane_test::total_wall_force(res), dt = 1e-3, dXdt = -0.2;
  EXPECT_NEAR(membrane::wall_work_increment(F, F, 0.98, 0.98 + dXdt * dt),
              membrane_test::wall_power(res, dXdt) * dt, kRelTol * F * dt);
  // hooke sphere held at the centre: F linear in X, so the sum of increments
  // equals the change of E_ext exactly (any step size, shrink and release)
  const double path[] = {1.0, 0.99, 0.97, 0.96, 0.965, 0.98, 0.975};
  double W = 0.0;
  for (std::size_t i = 1; i < sizeof(path) / sizeof(path[0]); ++i) {
    const double Fp =
        membrane_test::total_wall_force(walls(ContactLaw::hooke, c, path[i - 1], c, r));
    const double Fn = membrane_test::total_wall_force(walls(ContactLaw::hooke, c, path[i], c, r));
    W += membrane::wall_work_increment(Fp, Fn, path[i - 1], path[i]);
  }
  const double dE = walls(ContactLaw::hooke, c, 0.975, c, r).energy -
      walls(ContactLaw::hooke, c, 1.0, c, r).energy;
  EXPECT_GT(dE, 0.0);
  EXPECT_NEAR(W, dE, kRelTol * dE);
  // sign: expanding against a pressed sphere takes work out
  EXPECT_LT(membrane::wall_work_increment(F, F, 0.98, 0.985), 0.0);
  EXPECT_EQ(membrane::wall_work_increment(F, F, 0.98, 0.98), 0.0);
}

TEST(WallKernel, RampSide)
{
  EXPECT_EQ(membrane::ramp_side(2.0, 1.0, 0.0, 0.0, 100.0), 2.0);
  EXPECT_EQ(membrane::ramp_side(2.0, 1.0, 100.0, 0.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(membrane::ramp_side(2.0, 1.0, 25.0, 0.0, 100.0), 1.75);
  EXPECT_DOUBLE_EQ(membrane::ramp_side(2.0, 1.0, 1075.0, 1000.0, 1100.0), 1.25);
  EXPECT_EQ(membrane::ramp_side(2.0, 1.0, -5.0, 0.0, 100.0), 2.0);     // before: X0
  EXPECT_EQ(membrane::ramp_side(2.0, 1.0, 500.0, 0.0, 100.0), 1.0);    // after: X1
  EXPECT_EQ(membrane::ramp_side(2.0, 1.0, 5.0, 10.0, 10.0), 2.0);      // degenerate
}

TEST(WallKernel, PressureControlRate)
{
  const double P = 4.0, tau = 0.5, X = 3.0;
  EXPECT_EQ(membrane::pressure_control_rate(P, P, tau, X), 0.0);
  EXPECT_DOUBLE_EQ(membrane::pressure_control_rate(0.0, P, tau, X), -X / tau);       // shrink
  EXPECT_DOUBLE_EQ(membrane::pressure_control_rate(2.0 * P, P, tau, X), X / tau);    // grow
  EXPECT_GT(membrane::pressure_control_rate(1.1 * P, P, tau, X), 0.0);
  EXPECT_LT(membrane::pressure_control_rate(0.9 * P, P, tau, X), 0.0);
}

TEST(WallKernel, WallVirialIsForceTimesDistance)
{
  // sphere pressed against xlo and zhi only: vir_k = F_w d_w, d = r - delta
  const double c[3] = {0.0, 0.0, 0.0};
  const double X = 2.0, r = 0.5, dx = 0.02, dz = 0.03;
  const double x[3] = {-1.0 + r - dx, 0.1, 1.0 - r + dz};
  const WallResult res = walls(ContactLaw::hooke, c, X, x, r);
  double vir[3];
  membrane::cube_wall_virial(c, X, x, res, vir);
  EXPECT_NEAR(vir[0], kYw * dx * (r - dx), kRelTol * kYw);
  EXPECT_EQ(vir[1], 0.0);
  EXPECT_NEAR(vir[2], kYw * dz * (r - dz), kRelTol * kYw);
  // equals sum_k (x_k - x_wall) f_k over the walls
  EXPECT_NEAR(vir[0], (x[0] - (-1.0)) * res.f[0], kRelTol * kYw);
  EXPECT_NEAR(vir[2], (x[2] - 1.0) * res.f[2], kRelTol * kYw);
}

/* ----------------------------------------------------------------------
   the spherical shell (W5)-(W6)
------------------------------------------------------------------------- */

namespace {

WallResult shell(ContactLaw law, const double c[3], double D, const double x[3], double r)
{
  WallResult res;
  membrane::sphere_wall(law, kYw, c, D, x, r, res);
  return res;
}

// R* of a sphere inside a concave shell, from the curvatures 1/R* = 1/r + 1/R_2 with the
// shell's curvature negative, 1/R_2 = -1/R_s (Johnson, Contact Mechanics, sec. 4.2)
double concave_rstar_ref(double r, double Rs)
{
  return 1.0 / (1.0 / r - 1.0 / Rs);
}

double shell_force_ref(ContactLaw law, double r, double Rs, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (law == ContactLaw::hooke) return kYw * delta;
  return 4.0 / 3.0 * kYw * std::sqrt(concave_rstar_ref(r, Rs)) * std::pow(delta, 1.5);
}

double shell_energy_ref(ContactLaw law, double r, double Rs, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (law == ContactLaw::hooke) return 0.5 * kYw * delta * delta;
  return 8.0 / 15.0 * kYw * std::sqrt(concave_rstar_ref(r, Rs)) * std::pow(delta, 2.5);
}

}    // namespace

TEST(WallKernel, ShellForceAndEnergyOfOneSphereMatchTheClosedForms)
{
  const double c[3] = {0.4, -0.3, 1.1};
  const double D = 5.0, Rs = 0.5 * D, r = 0.45;
  const double n[3] = {2.0 / 7.0, -3.0 / 7.0, 6.0 / 7.0};    // a unit vector
  for (ContactLaw law : kLaws) {
    for (double delta : {1e-4, 1e-2, 0.08}) {
      const double rho = Rs - r + delta;
      const double x[3] = {c[0] + rho * n[0], c[1] + rho * n[1], c[2] + rho * n[2]};
      const WallResult res = shell(law, c, D, x, r);
      // the overlap the geometry gives, after the rounding of x
      double rho_geo;
      const double dgeo = membrane::shell_overlap(c, D, x, r, rho_geo);
      ASSERT_NEAR(dgeo, delta, 1e-13);
      const double fref = shell_force_ref(law, r, Rs, dgeo);
      EXPECT_NEAR(res.wall_force[0], fref, 1e-12 * fref) << delta;
      for (int w = 1; w < 6; ++w) EXPECT_EQ(res.wall_force[w], 0.0);
      EXPECT_NEAR(res.energy, shell_energy_ref(law, r, Rs, dgeo),
                  1e-12 * shell_energy_ref(law, r, Rs, dgeo));
      EXPECT_EQ(res.ncontact, 1);
      EXPECT_FALSE(res.escaped);
      // radial, inward: f = -F n
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(res.f[k], -fref * n[k], 1e-12 * fref) << k;
      // the pressure on the shell and the force of the work (W6)
      EXPECT_NEAR(membrane::mean_shell_pressure(res.wall_force[0], D),
                  res.wall_force[0] / (kPi * D * D), 1e-15 * res.wall_force[0]);
      if (law == ContactLaw::hooke) { EXPECT_EQ(res.shell_conjugate, res.wall_force[0]); }
      if (law == ContactLaw::hertz) { EXPECT_GT(res.shell_conjugate, res.wall_force[0]); }
    }
  }
}

TEST(WallKernel, ShellHertzUsesTheConcaveEffectiveRadius)
{
  const double r = 0.5;
  for (double Rs : {0.75, 2.0, 20.0, 2000.0}) {
    EXPECT_NEAR(membrane::shell_effective_radius(r, Rs), concave_rstar_ref(r, Rs),
                kRelTol * concave_rstar_ref(r, Rs));
    EXPECT_GT(membrane::shell_effective_radius(r, Rs), r);    // more conformal than a plane
  }
  // a large shell is a flat wall: R* -> r (the cube's)
  EXPECT_NEAR(membrane::shell_effective_radius(r, 1e9), r, 1e-9);
  // the force is contact_law with that R*
  const double c[3] = {0.0, 0.0, 0.0};
  const double D = 3.0, x[3] = {0.0, 1.0 + 0.02, 0.0};    // rho = 1.02, delta = 0.02
  const WallResult res = shell(ContactLaw::hertz, c, D, x, r);
  double rho;
  const double delta = membrane::shell_overlap(c, D, x, r, rho);
  const membrane::ContactResult cr =
      membrane::contact_law(ContactLaw::hertz, kYw, concave_rstar_ref(r, 0.5 * D), delta);
  EXPECT_NEAR(res.wall_force[0], cr.fmag, kRelTol * cr.fmag);
  EXPECT_NEAR(res.energy, cr.energy, kRelTol * cr.energy);
  // and not the flat wall's R* = r
  const membrane::ContactResult flat = membrane::contact_law(ContactLaw::hertz, kYw, r, delta);
  EXPECT_GT(res.wall_force[0], 1.1 * flat.fmag);
}

TEST(WallKernel, ShellForceIsMinusEnergyGradient)
{
  const double c[3] = {0.2, -0.1, 0.3};
  const double D = 4.0, r = 0.5;
  const double x0[3] = {c[0] + 0.9, c[1] - 0.8, c[2] + 0.95};    // rho 1.54, delta 0.04
  const double h = 1e-6;
  for (ContactLaw law : kLaws) {
    const WallResult res = shell(law, c, D, x0, r);
    ASSERT_EQ(res.ncontact, 1);
    for (int k = 0; k < 3; ++k) {
      double xp[3] = {x0[0], x0[1], x0[2]}, xm[3] = {x0[0], x0[1], x0[2]};
      xp[k] += h;
      xm[k] -= h;
      const double dEdx =
          (shell(law, c, D, xp, r).energy - shell(law, c, D, xm, r).energy) / (2.0 * h);
      EXPECT_NEAR(-dEdx, res.f[k], kFdRelTol * std::fabs(res.f[k])) << "axis " << k;
    }
    // (W6) the force of the work: -dE/dR_s at fixed x, R_s = D/2
    const double dEdRs =
        (shell(law, c, D + 2.0 * h, x0, r).energy - shell(law, c, D - 2.0 * h, x0, r).energy) /
        (2.0 * h);
    EXPECT_NEAR(-dEdRs, res.shell_conjugate, kFdRelTol * res.shell_conjugate);
  }
}

TEST(WallKernel, ShellInteriorAgreesWithZeroForce)
{
  const double c[3] = {0.3, -0.2, 0.1};
  const double D = 2.0, r = 0.25;
  check_interior_touches_nothing(
      c,
      [&](ContactLaw law, const double *x) {
        return shell(law, c, D, x, r);
      },
      [&](const double *x) {
        return membrane::sphere_interior(c, D, x, r);
      });
  // touching the shell exactly (rho + r = R_s): no force, but not interior either
  const double touch[3] = {c[0], c[1] + 0.5 * D - r, c[2]};
  EXPECT_FALSE(membrane::sphere_interior(c, D, touch, r));
  EXPECT_EQ(shell(ContactLaw::hooke, c, D, touch, r).ncontact, 0);
}

TEST(WallKernel, ShellEscapedFlag)
{
  const double c[3] = {0.0, 0.0, 0.0};
  const double D = 2.0, r = 0.5;
  for (ContactLaw law : kLaws) {
    const double inside[3] = {0.0, 0.99, 0.0};
    EXPECT_FALSE(shell(law, c, D, inside, r).escaped);
    const double on_shell[3] = {0.6, 0.0, 0.8};    // rho = 1 = R_s
    const WallResult on = shell(law, c, D, on_shell, r);
    EXPECT_TRUE(on.escaped);
    EXPECT_LT(on.f[0], 0.0);    // still pushed back in
    EXPECT_LT(on.f[2], 0.0);
    const double outside[3] = {0.0, 0.0, -1.2};
    const WallResult out = shell(law, c, D, outside, r);
    EXPECT_TRUE(out.escaped);
    EXPECT_GT(out.f[2], 0.0);
  }
}

TEST(WallKernel, ShellPackingFraction)
{
  // one sphere filling the shell (d = D = 2): phi = 1; eight of half the diameter: phi = 1
  EXPECT_EQ(membrane::shell_packing_fraction(2.0 * 2.0 * 2.0, 2.0), 1.0);
  EXPECT_EQ(membrane::shell_packing_fraction(8.0 * (1.0 * 1.0 * 1.0), 2.0), 1.0);
  // diameters 1, 0.8, 1.2 in D = 3: their volume over the shell's
  const double ds[3] = {1.0, 0.8, 1.2};
  double sum_d3 = 0.0, vol = 0.0;
  for (double d : ds) {
    sum_d3 += d * d * d;
    vol += 4.0 / 3.0 * kPi * std::pow(0.5 * d, 3);
  }
  const double shell_vol = 4.0 / 3.0 * kPi * std::pow(1.5, 3);
  EXPECT_NEAR(membrane::shell_packing_fraction(sum_d3, 3.0), vol / shell_vol,
              kRelTol * vol / shell_vol);
}

TEST(WallKernel, ShellVirialIsForceTimesDistanceAlongTheNormal)
{
  const double c[3] = {0.1, 0.2, -0.3};
  const double D = 3.0, r = 0.5;
  const double n[3] = {2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0};
  const double rho = 1.0 + 0.03;    // delta 0.03
  const double x[3] = {c[0] + rho * n[0], c[1] + rho * n[1], c[2] + rho * n[2]};
  for (ContactLaw law : kLaws) {
    const WallResult res = shell(law, c, D, x, r);
    double vir[6];
    membrane::sphere_wall_virial(c, D, x, res, vir);
    // W = (x - x_wall) (x) f, x - x_wall = -d n, f = -F n, d = R_s - rho
    const double F = res.wall_force[0], d = 0.5 * D - rho;
    const int kk[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    for (int m = 0; m < 6; ++m) {
      const double ref = (-d * n[kk[m][0]]) * res.f[kk[m][1]];
      EXPECT_NEAR(vir[m], ref, 1e-12 * F * d) << m;
      EXPECT_NEAR(vir[m], F * d * n[kk[m][0]] * n[kk[m][1]], 1e-12 * F * d) << m;
    }
    // the trace is F d, as the cube's wall tally of one contact
    EXPECT_NEAR(vir[0] + vir[1] + vir[2], F * d, 1e-12 * F * d);
  }
}

TEST(WallKernel, ShellWorkIntegralMatchesEnergyForQuasiStaticCompression)
{
  // a fixed sphere, the shell shrinking: the trapezoid of F_R v_w over the steps (W3, W6)
  // gives the energy; with F in place of F_R the hertz shell misses dE/dR* dR*/dR_s
  const double c[3] = {0.0, 0.0, 0.0}, r = 0.5;
  const double x[3] = {0.3, 0.4, 1.2};    // rho = 1.3
  const double D0 = 3.6, D1 = 3.5;        // delta from 0 to 0.05
  const int steps = 2000;
  for (ContactLaw law : kLaws) {
    double W = 0.0, Wf = 0.0;
    WallResult prev = shell(law, c, D0, x, r);
    for (int s = 1; s <= steps; ++s) {
      const double Dp = D0 + (D1 - D0) * (s - 1) / steps, Dn = D0 + (D1 - D0) * s / steps;
      const WallResult now = shell(law, c, Dn, x, r);
      W += membrane::wall_work_increment(prev.shell_conjugate, now.shell_conjugate, Dp, Dn);
      Wf += membrane::wall_work_increment(prev.wall_force[0], now.wall_force[0], Dp, Dn);
      prev = now;
    }
    const double E = prev.energy;
    EXPECT_NEAR(W, E, 1e-6 * E);
    if (law == ContactLaw::hertz) { EXPECT_GT(std::fabs(Wf - E), 1e-4 * E); }
  }
}

TEST(WallKernel, ShellOnASphereAtItsCentreGivesNoNetForce)
{
  // a sphere larger than the shell, at its centre (rho = 0): the direction is undefined, the
  // net force 0 by symmetry, the magnitude F(delta = r - R_s) kept; the virial is the
  // direction average, F d / 3 on the diagonal (d = R_s)
  const double c[3] = {0.5, -0.5, 0.25};
  const double D = 0.9, r = 0.5;
  const WallResult res = shell(ContactLaw::hooke, c, D, c, r);
  EXPECT_NEAR(res.wall_force[0], kYw * (r - 0.5 * D), 1e-12 * kYw);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(res.f[k], 0.0);
  EXPECT_EQ(res.ncontact, 1);
  EXPECT_FALSE(res.escaped);
  double vir[6];
  membrane::sphere_wall_virial(c, D, c, res, vir);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(vir[k], res.wall_force[0] * 0.5 * D / 3.0);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(vir[k], 0.0);
}
