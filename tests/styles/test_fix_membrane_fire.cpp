// SPDX-License-Identifier: GPL-2.0-only
// fix membrane/fire: a single beam and a 10-beam cantilever relax to the closed forms of their
// tip deflection and end rotation; a crumpled W = 16 sheet relaxes to a largest force of 1e-6
// of its mean contact force, with the walls held; the run ends at convergence, the run's time
// step comes back after it, and the next run starts (restart in the middle of a relaxation:
// tests/reference/fix_membrane_fire.yaml; errors: tests/reliability).
#include "lammps_fixture.h"

#include "beam_decks.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

using namespace membrane_test;

namespace {

constexpr double kE = 5.0e3;
constexpr double kNu = 1.0 / 3.0;
constexpr double kW = 1.0;
constexpr double kH = 0.5;
constexpr double kIh = kW * kH * kH * kH / 12.0;    // out-of-plane bending
constexpr double kIw = kH * kW * kW * kW / 12.0;    // in-plane bending
// the relaxation's criterion, far below the loads (1e-3 of the force of a deflection of L)
constexpr double kFtol = 1e-10;
// (the round-off floor of the forces is ~2e-12: 2500 x 1e-16 x L). FIRE stops at |f| <= kFtol:
// the residual displacement is kFtol / stiffness of the softest mode, 1e-10 / (3 E I_h / L^3)
// = 2e-10 L^3 here; the corotational cubic beam is exact at the
// nodes for a tip load, so what is left is the geometric nonlinearity of a deflection of
// 1e-3 L, (1e-3)^2
constexpr double kClosedFormTolerance = 1e-5;
constexpr long kMaxSteps = 200000;

// a number for a LAMMPS command, every digit kept (std::to_string keeps 6 decimals)
std::string num(double value)
{
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

class FireTest : public LammpsTest {
 protected:
  // n beams of length 1 along x, clamped at atom 1 (fix freeze), tip force `load`, relaxed
  // by FIRE from rest; the tip displacement and rotation vector
  void cantilever(int n, const std::string &load, double u[3], double theta[3])
  {
    commands(beam_box(-2.0, n + 2.0) + beam_chain(n, 1.0) +
             "bond_style membrane/beam theory euler\n"
             "bond_coeff 1 " +
             num(kE) + " " + num(kNu) + " " + num(kW) + " " + num(kH) +
             "\n"
             "set type 1 diameter 1.0\n"
             "set type 1 mass 1.0\n"
             "group clamp id 1\n"
             "group tip id " +
             std::to_string(n + 1) +
             "\n"
             "fix nve all membrane/nve\n"
             "fix clamp clamp freeze\n"
             "fix load tip addforce " +
             load +
             "\n"
             "fix fire all membrane/fire ftol " +
             num(kFtol) + " ttol " + num(kFtol) +
             "\n"
             "timestep 0.002\n"
             "thermo_style custom step f_fire[1] f_fire[2] f_fire[6] f_fire[7]\nthermo 20000\n");
    run(kMaxSteps);
    EXPECT_EQ(equal("f_fire[6]"), 1.0) << "not converged: residual " << equal("f_fire[1]");
    EXPECT_LE(equal("f_fire[1]"), kFtol);
    steps = equal("f_fire[7]");
    const auto x = gather("x", 3);
    const auto q = gather("quat", 4);
    u[0] = x[3 * n] - n;
    u[1] = x[3 * n + 1];
    u[2] = x[3 * n + 2];
    // small rotation vector from the tip quaternion: 2 (qx, qy, qz) / qw
    for (int k = 0; k < 3; k++) theta[k] = 2.0 * q[4 * n + 1 + k] / q[4 * n];
  }
  double steps = 0.0;
};

class FireCantileverTest : public FireTest, public ::testing::WithParamInterface<int> {};

TEST_P(FireCantileverTest, TipLoadOutOfPlane)
{
  const int n = GetParam();
  const double L = n, P = 1e-3 * 3.0 * kE * kIh / (L * L);    // deflection 1e-3 L
  double u[3], th[3];
  cantilever(n, "0 0 " + num(P), u, th);
  EXPECT_LT(rel_diff(u[2], P * L * L * L / (3 * kE * kIh)), kClosedFormTolerance) << u[2];
  EXPECT_LT(rel_diff(-th[1], P * L * L / (2 * kE * kIh)), kClosedFormTolerance) << th[1];
  EXPECT_LT(std::fabs(u[1]), 1e-6 * u[2]);
  EXPECT_LT(steps, kMaxSteps);
}

TEST_P(FireCantileverTest, TipLoadInPlane)
{
  const int n = GetParam();
  const double L = n, P = 1e-3 * 3.0 * kE * kIw / (L * L);
  double u[3], th[3];
  cantilever(n, "0 " + num(P) + " 0", u, th);
  EXPECT_LT(rel_diff(u[1], P * L * L * L / (3 * kE * kIw)), kClosedFormTolerance) << u[1];
  EXPECT_LT(rel_diff(th[2], P * L * L / (2 * kE * kIw)), kClosedFormTolerance) << th[2];
  EXPECT_LT(std::fabs(u[2]), 1e-6 * u[1]);
}

INSTANTIATE_TEST_SUITE_P(Elements, FireCantileverTest, ::testing::Values(1, 10));

// After a relaxation that ended at convergence: the run's time step is back, and the next run
// (without the fix) runs all its steps
TEST_F(FireTest, RunEndsAtConvergenceAndTheNextRunGoesOn)
{
  double u[3], th[3];
  cantilever(10, "0 0 " + num(1e-3 * 3.0 * kE * kIh / 100.0), u, th);
  EXPECT_DOUBLE_EQ(equal("dt"), 0.002);
  const double stopped_at = equal("step");
  EXPECT_LT(stopped_at, kMaxSteps);
  command("thermo_style custom step");
  command("unfix fire");
  run(100);
  EXPECT_DOUBLE_EQ(equal("step"), stopped_at + 100);
}

// A W = 16 sheet (288 spheres) crumpled by the walls to X = 7 (phi 0.44) at gamma_t 5, then
// the walls held and the sheet relaxed without damping: the largest force and torque reach
// 1e-6 of the mean contact force of the relaxed state, with contacts and a wall force left
TEST_F(FireTest, CrumpledSheetRelaxesToEquilibrium)
{
  commands(R"(units lj
atom_style bpm/sphere
boundary s s s
comm_modify vel yes cutoff 3.5
special_bonds lj 1 1 1 coul 1 1 1
region box block -12 12 -12 12 -12 12
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 36
membrane/sheet 1 1 shape square 16 center 0 0 0 noise 0.05 seed 77
bond_style membrane/beam
bond_coeff * 5e3 0.333333333333333 1 0.5
pair_style membrane/contact
pair_coeff * * hooke 1e7
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
timestep 1e-4
variable Xt equal 20-13*ternary(step<40000,step/40000,1.0)
fix nve all membrane/nve damp 5 0.5
fix cube all membrane/box 1e7 size v_Xt center 0 0 0
compute pl all pair/local force cutoff radius
compute fc all reduce ave c_pl inputs local
thermo_style custom step f_cube[2] f_cube[12] c_fc
)");
  run(40000);
  command("unfix nve");
  command("fix nve all membrane/nve");
  // the criterion from the mean contact force: first that of the end of the crumple (the
  // contacts of the moving sheet push harder), then that of the state so relaxed (a new
  // relaxation from rest), so that the end is measured against its own contacts
  for (int stage = 0; stage < 2; stage++) {
    const double fc = equal("c_fc");
    ASSERT_GT(fc, 0.0);
    command("fix fire all membrane/fire ftol " + num(1e-6 * fc));
    run(400000);
    EXPECT_EQ(equal("f_fire[6]"), 1.0) << "stage " << stage << ": residual " << equal("f_fire[1]");
    if (stage == 0) command("unfix fire");
  }
  const double fc = equal("c_fc");
  EXPECT_LE(equal("f_fire[1]"), 1e-6 * fc);
  EXPECT_LE(equal("f_fire[2]"), 1e-6 * fc);    // ttol = ftol x d
  EXPECT_GT(equal("f_cube[12]"), 0.0);         // contacts with the walls
  EXPECT_GT(equal("f_cube[2]"), 0.0);
}

}    // namespace
