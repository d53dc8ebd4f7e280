// SPDX-License-Identifier: GPL-2.0-only
// fix membrane/damping: exponential decay, KE + E_d conservation, the disc inertia
// (newton on/off, restart, data file: tests/reference; error messages: tests/reliability).
#include "lammps_fixture.h"

#include <cmath>
#include <string>

using membrane_test::LammpsTest;
using membrane_test::rel_diff;

namespace {

constexpr double kMass = 2.0;
constexpr double kDiameter = 1.0;
constexpr double kGammaT = 1.5;
constexpr double kGammaR = 0.05;
constexpr double kDt = 1.0e-4;
constexpr long kSteps = 10000;
constexpr double kV0[3] = {0.3, -0.2, 0.1};
constexpr double kW0[3] = {1.0, 2.0, -0.5};

// One free sphere with velocity and spin, damped, nothing else.
std::string free_sphere_deck(double gamma_t = kGammaT, double gamma_r = kGammaR)
{
  return "units lj\n"
         "atom_style bpm/sphere\n"
         "boundary f f f\n"
         "region box block -10 10 -10 10 -10 10\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 0 0\n"
         "set atom 1 diameter " +
      std::to_string(kDiameter) +
      "\n"
      "set atom 1 mass " +
      std::to_string(kMass) +
      "\n"
      "velocity all set " +
      std::to_string(kV0[0]) + " " + std::to_string(kV0[1]) + " " + std::to_string(kV0[2]) +
      "\n"
      "set atom 1 omega " +
      std::to_string(kW0[0]) + " " + std::to_string(kW0[1]) + " " + std::to_string(kW0[2]) +
      "\n"
      "timestep " +
      std::to_string(kDt) +
      "\n"
      "fix nve all nve/bpm/sphere\n"
      "fix damp all membrane/damping " +
      std::to_string(gamma_t) + " " + std::to_string(gamma_r) +
      "\n"
      "compute ke all ke\n"
      "compute rke all erotate/sphere\n"
      "thermo_style custom step c_ke c_rke f_damp f_damp[1] f_damp[2]\n";
}

double norm3(const double *a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

}    // namespace

TEST_F(LammpsTest, DampingDecaysExponentially)
{
  commands(free_sphere_deck());
  run(kSteps);
  const double t = kSteps * kDt;
  const double inertia = 0.4 * kMass * 0.25 * kDiameter * kDiameter;
  const auto v = gather("v", 3);
  const auto w = gather("omega", 3);
  EXPECT_LT(rel_diff(norm3(v.data()), norm3(kV0) * std::exp(-kGammaT * t / kMass)), 1e-4);
  EXPECT_LT(rel_diff(norm3(w.data()), norm3(kW0) * std::exp(-kGammaR * t / inertia)), 1e-4);
  // direction unchanged
  for (int k = 0; k < 3; k++) EXPECT_NEAR(v[k] / norm3(v.data()), kV0[k] / norm3(kV0), 1e-12);
}

TEST_F(LammpsTest, DampingTallyClosesEnergyBalance)
{
  commands(free_sphere_deck());
  run(0);
  const double ke0 = equal("c_ke + c_rke");
  ASSERT_GT(ke0, 0.0);
  EXPECT_EQ(equal("f_damp"), 0.0);
  for (int chunk = 0; chunk < 5; chunk++) {
    run(kSteps / 5);
    const double ke = equal("c_ke + c_rke");
    const double ed = equal("f_damp");
    EXPECT_LT(ke, ke0);
    EXPECT_LT(rel_diff(ke + ed, ke0), 1e-4) << "chunk " << chunk;
    EXPECT_NEAR(equal("f_damp[1] + f_damp[2]"), ed, 1e-14 * ke0);
    // the parts are the translational and rotational kinetic energy lost
    EXPECT_LT(rel_diff(equal("c_ke") + equal("f_damp[1]"), 0.5 * kMass * norm3(kV0) * norm3(kV0)),
              1e-4);
  }
}

// fix nve/bpm/sphere disc integrates with I = 1/2 m r^2: the rotational tally must use it
// (membrane_checks::inertia_prefactor). With gamma_r dt / I = 0.01 the tally closes the
// rotational balance to about (gamma_r dt / I)^2 / 2 = 5e-5; with the sphere's 2/5 m r^2 it
// would be off by gamma_r dt / 2 (1/I_sphere - 1/I_disc) = 1.25e-3 (issue 17).
TEST_F(LammpsTest, DampingTallyUsesTheDiscInertiaOfTheIntegrator)
{
  constexpr double kGammaDisc = 25.0;
  constexpr double kDiscInertia = 0.5 * kMass * 0.25 * kDiameter * kDiameter;
  // disc needs a 2d simulation: one disc spinning about z in the xy plane
  commands("units lj\ndimension 2\natom_style bpm/sphere\nboundary f f p\n"
           "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
           "create_atoms 1 single 0 0 0\nset atom 1 diameter " +
           std::to_string(kDiameter) + "\nset atom 1 mass " + std::to_string(kMass) +
           "\nvelocity all set 0.3 -0.2 0\nset atom 1 omega 0 0 2\ntimestep " +
           std::to_string(kDt) +
           "\nfix nve all nve/bpm/sphere disc\nfix damp all membrane/damping " +
           std::to_string(kGammaT) + " " + std::to_string(kGammaDisc) + "\n");
  auto erot = [&]() {
    const auto w = gather("omega", 3);
    return 0.5 * kDiscInertia * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  };
  run(0);
  const double erot0 = erot();
  run(200);
  const double erot1 = erot();
  ASSERT_LT(erot1, 0.5 * erot0);    // most of the spin is gone
  EXPECT_LT(rel_diff(erot1 + equal("f_damp[2]"), erot0), 3e-4);
}

TEST_F(LammpsTest, DampingWithoutRotationLeavesSpin)
{
  commands(free_sphere_deck(kGammaT, 0.0));
  run(1000);
  const auto w = gather("omega", 3);
  for (int k = 0; k < 3; k++) EXPECT_DOUBLE_EQ(w[k], kW0[k]);
  EXPECT_EQ(equal("f_damp[2]"), 0.0);
  EXPECT_GT(equal("f_damp[1]"), 0.0);
}

// Point particles (no omega, torque or radius) take translational damping alone (gamma_r > 0
// there is an error: tests/reliability/test_bad_input.py).
TEST_F(LammpsTest, DampingTranslationAloneNeedsNoSpheres)
{
  commands("units lj\n"
           "atom_style atomic\n"
           "region box block -1 1 -1 1 -1 1\n"
           "create_box 1 box\n"
           "mass 1 1.0\n");
  EXPECT_EQ(error_of("fix ok all membrane/damping 1.0 0.0"), "");
}
