// SPDX-License-Identifier: GPL-2.0-only
// fix membrane/nve: with rotate richardson it is fix nve/bpm/sphere + fix membrane/damping bit
// for bit over a crumple; every orientation update conserves a beam system's energy at second
// order with the same error; a free spin follows the closed form; the damping tally closes
// KE + E_d (newton on/off, restart, data file: tests/reference; errors: tests/reliability).
#include "lammps_fixture.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

using membrane_test::LammpsTest;
using membrane_test::rel_diff;

namespace {

constexpr long kCrumpleSteps = 10000;

// a W = 10 sheet crumpled by the walls from X = 11 to 8 over kCrumpleSteps, with contacts,
// random orientations and spins; `integrator` holds the integrating and damping fixes, whose
// E_d is v_ed
std::string crumple_deck(const std::string &integrator)
{
  return R"(units lj
atom_style bpm/sphere
boundary f f f
comm_modify vel yes cutoff 3.5
special_bonds lj 1 1 1 coul 1 1 1
region box block -12 12 -12 12 -12 12
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 36
membrane/sheet 1 1 shape square 10 center 0 0 0 noise 0.05 seed 77
set group all quat/random 8371
velocity all create 0.5 4928459 loop geom
bond_style membrane/beam
bond_coeff * 5e3 0.333333333333333 1 0.5
pair_style membrane/contact
pair_coeff * * hooke 1e7
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
timestep 1e-4
fix cube all membrane/box 1e7 size 11 8 center 0 0 0
)" + integrator +
      "thermo_style custom step pe f_cube[2] f_cube[10]\n";
}

class NveTest : public LammpsTest {
 public:
  // the per-atom state by atom ID
  std::map<std::string, std::vector<double>> state()
  {
    std::map<std::string, std::vector<double>> s;
    for (const auto &[name, count] : std::map<std::string, int>{
             {"x", 3}, {"v", 3}, {"omega", 3}, {"quat", 4}, {"f", 3}, {"torque", 3}})
      s[name] = gather(name, count);
    return s;
  }
  using LammpsTest::command;
  using LammpsTest::commands;
  using LammpsTest::equal;
  using LammpsTest::reopen;
  using LammpsTest::run;
};

// max |E(t) - E(0)| / E(0) over a run of a 3-sphere beam chain spinning about all axes
// (no contacts, no damping), sampled every step
double energy_error(NveTest &t, const std::string &rule, double dt, double time)
{
  t.reopen();
  t.commands(R"(units lj
atom_style bpm/sphere
boundary f f f
comm_modify vel yes
region box block -5 5 -5 5 -5 5
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
create_atoms 1 single 2 0.1 0
create_bonds single/bond 1 1 2
create_bonds single/bond 1 2 3
set group all diameter 1.0
set group all mass 1.0
set atom 1 omega 3 1 -2
set atom 2 omega -1 2 1
set atom 3 omega 1 -2 3
bond_style membrane/beam
bond_coeff * 5e3 0.333333333333333 1 0.5
pair_style zero 2.0
pair_coeff * *
special_bonds lj 1 1 1
compute ke all ke
compute rke all erotate/sphere
variable E equal pe+c_ke+c_rke
thermo_modify norm no
)");
  t.command("timestep " + std::to_string(dt));
  t.command("fix nve all membrane/nve rotate " + rule);
  t.run(0);
  const double e0 = t.equal("v_E");
  double worst = 0.0;
  const long steps = std::lround(time / dt), chunk = 50;
  for (long s = 0; s < steps; s += chunk) {
    t.run(chunk);
    worst = std::max(worst, std::fabs(t.equal("v_E") - e0));
  }
  return worst / e0;
}

}    // namespace

TEST_F(NveTest, RichardsonEqualsStockIntegratorAndDampingBitForBit)
{
  commands(crumple_deck("fix nve all nve/bpm/sphere\n"
                        "fix damp all membrane/damping 5 0.5\n"
                        "variable ed equal f_damp\n"
                        "variable edr equal f_damp[2]\n"));
  run(kCrumpleSteps);
  const auto stock = state();
  const double stock_pe = equal("pe"), stock_w = equal("f_cube[10]"), stock_ed = equal("v_ed"),
               stock_edr = equal("v_edr");
  reopen();
  commands(crumple_deck("fix nve all membrane/nve damp 5 0.5 rotate richardson\n"
                        "variable ed equal f_nve\n"
                        "variable edr equal f_nve[2]\n"));
  run(kCrumpleSteps);
  const auto fused = state();
  for (const auto &[name, values] : stock) {
    ASSERT_EQ(values.size(), fused.at(name).size());
    for (size_t k = 0; k < values.size(); k++)
      ASSERT_EQ(values[k], fused.at(name)[k]) << name << " entry " << k;
  }
  EXPECT_EQ(stock_pe, equal("pe"));
  EXPECT_EQ(stock_w, equal("f_cube[10]"));
  EXPECT_EQ(stock_ed, equal("v_ed"));
  EXPECT_EQ(stock_edr, equal("v_edr"));
  EXPECT_GT(stock_ed, 0.0);    // the damping did something
  EXPECT_GT(stock_w, 0.0);     // and the walls pushed
}

// Energy of an undamped spinning beam chain: second order in dt (error x4 at dt/2) and the same
// for every orientation update (it is velocity Verlet's own error; the orientation update's is
// of higher order): measured 9.5e-4 at dt 1e-3, 2.4e-4 at 5e-4, the three within 0.1%
TEST_F(NveTest, EveryOrientationUpdateConservesEnergyAtSecondOrder)
{
  std::map<std::string, double> coarse, fine;
  for (const std::string rule : {"richardson", "cayley", "exact"}) {
    coarse[rule] = energy_error(*this, rule, 1e-3, 2.0);
    fine[rule] = energy_error(*this, rule, 5e-4, 2.0);
    const double order = std::log2(coarse[rule] / fine[rule]);
    EXPECT_NEAR(order, 2.0, 0.15) << rule << " " << coarse[rule] << " " << fine[rule];
  }
  EXPECT_LT(rel_diff(coarse["cayley"], coarse["richardson"]), 0.01);
  EXPECT_LT(rel_diff(coarse["exact"], coarse["richardson"]), 0.01);
}

// A free sphere spinning at constant omega: rotate exact gives the closed form
// q(t) = (cos(|w| t/2), sin(|w| t/2) w/|w|) q(0) through the fix's glue (dt, omega, quat)
TEST_F(NveTest, FreeSpinFollowsTheClosedForm)
{
  commands(R"(units lj
atom_style bpm/sphere
boundary f f f
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0 0 0
set atom 1 diameter 1.0
set atom 1 mass 1.0
set atom 1 omega 2 -1 2
timestep 1e-3
fix nve all membrane/nve rotate exact
)");
  run(10000);
  const auto q = gather("quat", 4);
  const double rate = 3.0, t = 10.0, half = 0.5 * rate * t;
  const double n[3] = {2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0};
  const double expected[4] = {std::cos(half), std::sin(half) * n[0], std::sin(half) * n[1],
                              std::sin(half) * n[2]};    // q(0) = (1, 0, 0, 0)
  for (int k = 0; k < 4; k++) EXPECT_NEAR(q[k], expected[k], 1e-10) << k;
}

// A free sphere damped by the fix: KE + E_d stays KE(0) to the (D2) tally's bound a^2/2
// (a = gamma dt / m), and the translational and rotational parts add up to f_nve
TEST_F(NveTest, DampingTallyClosesTheEnergyBalance)
{
  commands(R"(units lj
atom_style bpm/sphere
boundary f f f
region box block -10 10 -10 10 -10 10
create_box 1 box
create_atoms 1 single 0 0 0
set atom 1 diameter 1.0
set atom 1 mass 2.0
velocity all set 0.3 -0.2 0.1
set atom 1 omega 1.0 2.0 -0.5
timestep 1e-4
fix nve all membrane/nve damp 1.5 0.05
compute ke all ke
compute rke all erotate/sphere
)");
  run(0);
  const double ke0 = equal("c_ke + c_rke");
  run(20000);
  const double ke = equal("c_ke + c_rke"), ed = equal("f_nve");
  EXPECT_GT(ed, 0.5 * ke0);    // most of the energy is gone
  const double a_t = 1.5 * 1e-4 / 2.0, a_r = 0.05 * 1e-4 / (0.4 * 2.0 * 0.25);
  EXPECT_LT(std::fabs(ke + ed - ke0) / ke0, std::max(a_t, a_r) * std::max(a_t, a_r));
  EXPECT_DOUBLE_EQ(equal("f_nve[1] + f_nve[2]"), ed);
}

#if defined(MEMBRANE_WITH_OPENMP)
// membrane/nve/omp: bit for bit on 1 thread, to 1e-12 relative on 2 threads (the tally's sum
// in another order), over 50 steps of the crumple
TEST_F(NveTest, OmpVariantAgrees)
{
  const std::string fused = "fix nve all membrane/nve damp 5 0.5\nvariable ed equal f_nve\n";
  commands(crumple_deck(fused));
  run(50);
  const auto plain = state();
  const double plain_ed = equal("v_ed");
  for (int threads : {1, 2}) {
    reopen();
    commands("package omp " + std::to_string(threads) + "\nsuffix omp\n" + crumple_deck(fused));
    run(50);
    const auto omp = state();
    const double tol = threads == 1 ? 0.0 : 1e-12;
    for (const auto &[name, values] : plain) {    // relative to the array's largest entry
      double diff = 0.0, scale = 0.0;
      for (size_t k = 0; k < values.size(); k++) {
        diff = std::max(diff, std::fabs(values[k] - omp.at(name)[k]));
        scale = std::max(scale, std::fabs(values[k]));
      }
      EXPECT_LE(diff, tol * scale) << threads << " threads, " << name;
    }
    EXPECT_LE(rel_diff(equal("v_ed"), plain_ed), tol) << threads;
  }
}
#endif
