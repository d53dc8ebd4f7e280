// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_contact_kernel.h (doc/design.rst, "Contact").

#include "membrane_contact_kernel.h"
#include "membrane_test_kernels.h"

#include <gtest/gtest.h>

#include <cmath>

using membrane::ContactLaw;
using membrane::ContactResult;

namespace {

constexpr double kRelTol = 1e-12;     // closed forms
constexpr double kFdRelTol = 1e-7;    // central differences

// Closed forms written out independently of the kernel (doc/design.rst, "Contact").
double hooke_force(double Y, double delta)
{
  return Y * delta;
}
double hooke_energy(double Y, double delta)
{
  return 0.5 * Y * delta * delta;
}
double hertz_force(double Es, double Rs, double delta)
{
  return 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(delta, 1.5);
}
double hertz_energy(double Es, double Rs, double delta)
{
  return 8.0 / 15.0 * Es * std::sqrt(Rs) * std::pow(delta, 2.5);
}

struct RadiiCase {
  double ri, rj;
};
const RadiiCase kRadii[] = {{0.5, 0.5}, {0.5, 0.3}, {1.2, 0.45}};
const double kOverlapFraction[] = {1e-6, 1e-3, 0.01, 0.1, 0.3};    // delta / (ri + rj)
const ContactLaw kLaws[] = {ContactLaw::hooke, ContactLaw::hertz};
constexpr double kCoeff = 1e7;    // Y_s of the paper (also used as E*)

// energy of a pair at centre distance r, through the pair helper
double pair_energy(ContactLaw law, double ri, double rj, double r)
{
  double fpair = 0.0, e = 0.0;
  membrane::sphere_contact(law, kCoeff, ri, rj, r * r, fpair, e);
  return e;
}

/* ---------------------------------------------------------------------- */
// granular's normal force re-implemented from the LAMMPS 4Feb2025 source
// (src/GRANULAR), to check the mapping functions:
//   GranularModel::check_contact/calculate_forces (granular_model.cpp):
//     Reff = radi*radj/(radi+radj) (pair) or radi (wall, radj = 0);
//     delta = radsum - r; dR = delta*Reff
//   GranSubModNormal::calculate_contact_radius: a = sqrt(dR)
//   GranSubModNormalHertzMaterial::coeffs_to_local:
//     k = FOURTHIRDS*mix_stiffnessE(E,E,nu,nu)   (pair)
//     k = FOURTHIRDS*mix_stiffnessE_wall(E,nu)   (wall)
//   GranSubModNormalHertz::calculate_forces: F = k*contact_radius*delta
//   GranSubModNormalHooke::calculate_forces:  F = k*delta
//   GranSubMod::mix_stiffnessE / mix_stiffnessE_wall (gran_sub_mod.cpp)

double lmp_mix_stiffnessE(double E1, double E2, double poiss1, double poiss2)
{
  double factor1 = (1 - poiss1 * poiss1) / E1;
  double factor2 = (1 - poiss2 * poiss2) / E2;
  return 1 / (factor1 + factor2);
}
double lmp_mix_stiffnessE_wall(double E, double poiss)
{
  double factor = 2 * (1 - poiss * poiss);
  return E / factor;
}
constexpr double LMP_FOURTHIRDS = 1.33333333333333333333;

double lmp_hertz_material_pair(double E, double nu, double radi, double radj, double delta)
{
  const double Reff = radi * radj / (radi + radj);
  const double k = LMP_FOURTHIRDS * lmp_mix_stiffnessE(E, E, nu, nu);
  const double contact_radius = std::sqrt(delta * Reff);
  return k * contact_radius * delta;
}
double lmp_hertz_material_wall(double E, double nu, double radi, double delta)
{
  const double Reff = radi;    // fix wall/gran: radj = 0 for flat walls
  const double k = LMP_FOURTHIRDS * lmp_mix_stiffnessE_wall(E, nu);
  const double contact_radius = std::sqrt(delta * Reff);
  return k * contact_radius * delta;
}
double lmp_hertz(double k, double Reff, double delta)
{
  return k * std::sqrt(delta * Reff) * delta;
}
double lmp_hooke(double k, double delta)
{
  return k * delta;
}

}    // namespace

/* ---------------------------------------------------------------------- */

TEST(ContactKernel, EffectiveRadius)
{
  EXPECT_DOUBLE_EQ(membrane::effective_radius(0.5, 0.5), 0.25);
  EXPECT_NEAR(membrane::effective_radius(0.5, 0.3), 0.15 / 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(membrane::effective_radius(0.3, 0.5), membrane::effective_radius(0.5, 0.3));
}

TEST(ContactKernel, ClosedFormsEqualAndUnequalRadii)
{
  for (const auto &rc : kRadii) {
    const double rs = membrane::effective_radius(rc.ri, rc.rj);
    for (double frac : kOverlapFraction) {
      const double delta = frac * (rc.ri + rc.rj);
      const ContactResult h = membrane::contact_law(ContactLaw::hooke, kCoeff, rs, delta);
      EXPECT_NEAR(h.fmag, hooke_force(kCoeff, delta), kRelTol * hooke_force(kCoeff, delta));
      EXPECT_NEAR(h.energy, hooke_energy(kCoeff, delta), kRelTol * hooke_energy(kCoeff, delta));
      const ContactResult z = membrane::contact_law(ContactLaw::hertz, kCoeff, rs, delta);
      const double fz = hertz_force(kCoeff, rs, delta), ez = hertz_energy(kCoeff, rs, delta);
      EXPECT_NEAR(z.fmag, fz, kRelTol * fz);
      EXPECT_NEAR(z.energy, ez, kRelTol * ez);

      // the same through the pair helper; the closed forms are evaluated at the
      // overlap the helper sees, radsum - sqrt(rsq) (r*r then sqrt is not exact)
      for (ContactLaw law : kLaws) {
        const double r = rc.ri + rc.rj - delta;
        const double rsq = r * r;
        const double dgeo = rc.ri + rc.rj - std::sqrt(rsq);
        double fpair = -1.0, e = -1.0;
        ASSERT_TRUE(membrane::sphere_contact(law, kCoeff, rc.ri, rc.rj, rsq, fpair, e));
        const double fref = (law == ContactLaw::hooke) ? hooke_force(kCoeff, dgeo)
                                                       : hertz_force(kCoeff, rs, dgeo);
        const double eref = (law == ContactLaw::hooke) ? hooke_energy(kCoeff, dgeo)
                                                       : hertz_energy(kCoeff, rs, dgeo);
        EXPECT_NEAR(fpair * std::sqrt(rsq), fref, kRelTol * fref);
        EXPECT_NEAR(e, eref, kRelTol * eref);
      }
    }
  }
}

TEST(ContactKernel, ZeroWithoutOverlapAndAtTouch)
{
  for (ContactLaw law : kLaws) {
    for (double delta : {0.0, -1e-12, -0.1, -5.0}) {
      const ContactResult res = membrane::contact_law(law, kCoeff, 0.25, delta);
      EXPECT_EQ(res.fmag, 0.0);
      EXPECT_EQ(res.energy, 0.0);
    }
    for (const auto &rc : kRadii) {
      const double radsum = rc.ri + rc.rj;
      for (double r : {radsum, radsum * (1.0 + 1e-12), 1.5 * radsum, 10.0 * radsum}) {
        double fpair = -1.0, e = -1.0;
        EXPECT_FALSE(membrane::sphere_contact(law, kCoeff, rc.ri, rc.rj, r * r, fpair, e));
        EXPECT_EQ(fpair, 0.0);
        EXPECT_EQ(e, 0.0);
      }
      // exact touch given as rsq = radsum^2
      double fpair = -1.0, e = -1.0;
      EXPECT_FALSE(membrane::sphere_contact(law, kCoeff, rc.ri, rc.rj, radsum * radsum, fpair, e));
      EXPECT_EQ(fpair, 0.0);
      EXPECT_EQ(e, 0.0);
    }
  }
}

TEST(ContactKernel, ForceIsMinusEnergyDerivative)
{
  // F = -dE/dr by central differences, in r (the centre distance)
  for (ContactLaw law : kLaws) {
    for (const auto &rc : kRadii) {
      for (double frac : {0.01, 0.05, 0.1, 0.3}) {
        const double radsum = rc.ri + rc.rj;
        const double r = radsum * (1.0 - frac);
        const double h = 1e-5 * radsum * frac;
        const double dEdr =
            (pair_energy(law, rc.ri, rc.rj, r + h) - pair_energy(law, rc.ri, rc.rj, r - h)) /
            (2.0 * h);
        double fpair = 0.0, e = 0.0;
        ASSERT_TRUE(membrane::sphere_contact(law, kCoeff, rc.ri, rc.rj, r * r, fpair, e));
        const double F = fpair * r;
        EXPECT_NEAR(-dEdr, F, kFdRelTol * F) << "frac " << frac;
      }
    }
  }
}

TEST(ContactKernel, FpairSignIsRepulsiveAlongXiMinusXj)
{
  const double xi[3] = {0.3, -0.2, 0.1};
  const double xj[3] = {0.9, 0.4, -0.35};
  const double ri = 0.6, rj = 0.55;
  double del[3], rsq = 0.0;
  for (int k = 0; k < 3; ++k) {
    del[k] = xi[k] - xj[k];
    rsq += del[k] * del[k];
  }
  ASSERT_LT(rsq, (ri + rj) * (ri + rj));
  for (ContactLaw law : kLaws) {
    double fpair = 0.0, e = 0.0;
    ASSERT_TRUE(membrane::sphere_contact(law, kCoeff, ri, rj, rsq, fpair, e));
    EXPECT_GT(fpair, 0.0);
    EXPECT_GT(e, 0.0);
    // force on i = del * fpair: pushes i away from j, i.e. increases |x_i - x_j|
    double fi[3], fi_dot_del = 0.0, fmag2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      fi[k] = del[k] * fpair;
      fi_dot_del += fi[k] * del[k];
      fmag2 += fi[k] * fi[k];
    }
    EXPECT_GT(fi_dot_del, 0.0);
    // and its magnitude is the law's force
    const double r = std::sqrt(rsq);
    const ContactResult res =
        membrane::contact_law(law, kCoeff, membrane::effective_radius(ri, rj), ri + rj - r);
    EXPECT_NEAR(std::sqrt(fmag2), res.fmag, kRelTol * res.fmag);
    // the force on i is -grad_i E: moving i along del lowers the energy
    const double h = 1e-7;
    double xp[3], xm[3];
    for (int k = 0; k < 3; ++k) {
      xp[k] = xi[k] + h * del[k] / r;
      xm[k] = xi[k] - h * del[k] / r;
    }
    auto energy_at = [&](const double *x) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += (x[k] - xj[k]) * (x[k] - xj[k]);
      double fp = 0.0, en = 0.0;
      membrane::sphere_contact(law, kCoeff, ri, rj, s, fp, en);
      return en;
    };
    const double dEds = (energy_at(xp) - energy_at(xm)) / (2.0 * h);
    EXPECT_NEAR(-dEds, fi_dot_del / r, 1e-6 * res.fmag);
  }
}

TEST(ContactKernel, CoincidentCentresHaveNoDirection)
{
  double fpair = -1.0, e = -1.0;
  EXPECT_TRUE(membrane::sphere_contact(ContactLaw::hooke, kCoeff, 0.5, 0.5, 0.0, fpair, e));
  EXPECT_EQ(fpair, 0.0);
  EXPECT_NEAR(e, hooke_energy(kCoeff, 1.0), kRelTol * hooke_energy(kCoeff, 1.0));
}

/* ---------------------------------------------------------------------- */
// Mapping to stock pair_style granular / fix wall/gran.

TEST(ContactKernel, GranularHertzMaterialMappingPair)
{
  for (double nu : {0.0, 0.25, 1.0 / 3.0, 0.45}) {
    for (double Estar : {5e3, 1e7}) {
      const double E = membrane_test::granular_hertz_material_E(Estar, nu);
      EXPECT_NEAR(lmp_mix_stiffnessE(E, E, nu, nu), Estar, kRelTol * Estar);
      for (const auto &rc : kRadii) {
        const double rs = membrane::effective_radius(rc.ri, rc.rj);
        for (double frac : kOverlapFraction) {
          const double delta = frac * (rc.ri + rc.rj);
          const double ours = membrane::contact_law(ContactLaw::hertz, Estar, rs, delta).fmag;
          const double lmp = lmp_hertz_material_pair(E, nu, rc.ri, rc.rj, delta);
          EXPECT_NEAR(ours, lmp, kRelTol * lmp);
        }
      }
    }
  }
}

TEST(ContactKernel, GranularHertzMaterialMappingWall)
{
  // fix wall/gran hertz/material against a flat wall: Reff = r, same E mapping
  for (double nu : {0.0, 1.0 / 3.0, 0.45}) {
    const double Yw = 2e6;
    const double E = membrane_test::granular_hertz_material_E(Yw, nu);
    for (double r : {0.5, 0.3}) {
      for (double frac : {1e-3, 0.05, 0.2}) {
        const double delta = frac * r;
        const double ours = membrane::contact_law(ContactLaw::hertz, Yw, r, delta).fmag;
        const double lmp = lmp_hertz_material_wall(E, nu, r, delta);
        EXPECT_NEAR(ours, lmp, kRelTol * lmp);
      }
    }
  }
}

TEST(ContactKernel, GranularHertzAndHookeMapping)
{
  const double Estar = 1e7;
  const double k_hertz = membrane_test::granular_hertz_k(Estar);
  const double k_hooke = membrane_test::granular_hooke_k(Estar);
  for (const auto &rc : kRadii) {
    const double rs = membrane::effective_radius(rc.ri, rc.rj);
    for (double frac : kOverlapFraction) {
      const double delta = frac * (rc.ri + rc.rj);
      const double hz = membrane::contact_law(ContactLaw::hertz, Estar, rs, delta).fmag;
      EXPECT_NEAR(hz, lmp_hertz(k_hertz, rs, delta), kRelTol * hz);
      const double hk = membrane::contact_law(ContactLaw::hooke, Estar, rs, delta).fmag;
      EXPECT_NEAR(hk, lmp_hooke(k_hooke, delta), kRelTol * hk);
    }
  }
  // constexpr usable in constant expressions
  static_assert(membrane_test::granular_hooke_k(3.0) == 3.0, "hooke k");
  static_assert(membrane_test::granular_hertz_material_E(1.0, 0.0) == 2.0, "E = 2(1-nu^2)E*");
}

// (C4) the stiffness dF/d(delta) that the time-step check uses is the derivative of the force
// (central differences), for both laws and unequal radii
TEST(ContactKernel, StiffnessIsTheForceDerivative)
{
  constexpr double kCoeff = 3.0e6, kRstar = 0.3, kH = 1.0e-7;
  for (const ContactLaw law : {ContactLaw::hooke, ContactLaw::hertz}) {
    for (const double delta : {1.0e-3, 0.05, 0.4}) {
      const double fp = membrane::contact_law(law, kCoeff, kRstar, delta + kH).fmag;
      const double fm = membrane::contact_law(law, kCoeff, kRstar, delta - kH).fmag;
      const double k = membrane::contact_stiffness(law, kCoeff, kRstar, delta);
      EXPECT_NEAR(k, (fp - fm) / (2.0 * kH), 1e-6 * k) << "delta " << delta;
    }
  }
  EXPECT_DOUBLE_EQ(membrane::contact_stiffness(ContactLaw::hertz, kCoeff, kRstar, 0.0), 0.0);
  // the stiffest contact of the bad-input deck: two spheres of radius 0.5 at overlap 0.5
  EXPECT_NEAR(membrane::contact_stiffness(ContactLaw::hertz, 1.0e7, 0.25, 0.5),
              2.0e7 * std::sqrt(0.125), 1e-6);
}
