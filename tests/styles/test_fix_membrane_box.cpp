// SPDX-License-Identifier: GPL-2.0-only
// fix membrane/box: wall forces of a squeezed sphere, virial, work-energy balance
// (with and without damping), packing fraction, pressure control, restart mid-ramp, a ramp
// over chunked runs (run N start S stop E),
// shrink-wrapped boundaries, the wall-speed warning; the spherical shell (shape sphere): one
// sphere's force against the closed forms, work-energy, phi, pressure control, restart (newton on/off, restart, data file: tests/reference; error messages: tests/reliability).
#include "beam_decks.h"
#include "lammps_fixture.h"

#include "lammps.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using membrane_test::LammpsTest;
using membrane_test::rel_diff;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kYw = 1.0e4;
constexpr double kEnergyTolerance = 1e-3;    // the work-energy tolerance
// The trapezoidal W_ext of the decks below closes the balance to <= 4.1e-6 of the squeeze
// work (dt = 1e-4, O(dt^2)); a rectangle rule in F (dW = F^{n+1} v_w dt) leaves 2e-4..6e-4,
// inside kEnergyTolerance, so this tighter bound is what tests the integration rule.
constexpr double kVerletConsistentTolerance = 2e-5;

// 1-based indices of the global vector (doc/fix_membrane_box.rst)
constexpr int kX = 1, kF = 2, kWall0 = 3, kEext = 9, kWext = 10, kPhi = 11, kNcontact = 12,
              kPressure = 13;

std::string num(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string fbox(int n)
{
  return "f_box[" + std::to_string(n) + "]";
}

// An empty box [-h, h]^3 (h = 2 by default) of bpm/sphere atoms, velocity Verlet with
// rotation.
std::string box_deck(double dt = 1e-4, const std::string &boundary = "f f f", double h = 2.0)
{
  return membrane_test::bpm_box(num(-h), num(h), boundary, "") + "timestep " + num(dt) +
      "\n"
      "fix nve all nve/bpm/sphere\n"
      "compute ke all ke\n"
      "compute rke all erotate/sphere\n";
}

std::string sphere(int id, double x, double y, double z, double d, double mass = 1.0)
{
  const std::string a = "set atom " + std::to_string(id);
  return "create_atoms 1 single " + num(x) + " " + num(y) + " " + num(z) + "\n" + a + " diameter " +
      num(d) + "\n" + a + " mass " + num(mass) + "\n";
}

double hertz_force(double r, double delta)
{
  return 4.0 / 3.0 * kYw * std::sqrt(r) * std::pow(delta, 1.5);
}

}    // namespace

/* ---------------------------------------------------------------------- */

TEST_F(LammpsTest, BoxCentredSphereLoadsSixWallsEqually)
{
  const double d = 1.0, r = 0.5, delta = 0.01, X1 = d - 2.0 * delta;
  for (const std::string law : {"hooke", "hertz"}) {
    reopen();
    commands(box_deck() + sphere(1, 0, 0, 0, d));
    command("fix box all membrane/box " + num(kYw) + " size 1.1 " + num(X1) + " wall " + law);
    command("fix_modify box energy yes");
    run(2000);
    const double fw = law == "hooke" ? kYw * delta : hertz_force(r, delta);
    const double ew = law == "hooke" ? 0.5 * kYw * delta * delta
                                     : 8.0 / 15.0 * kYw * std::sqrt(r) * std::pow(delta, 2.5);
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), X1) << law;
    for (int w = 0; w < 6; w++) EXPECT_LT(rel_diff(equal(fbox(kWall0 + w)), fw), 1e-10) << law;
    EXPECT_LT(rel_diff(equal(fbox(kF)), 6.0 * fw), 1e-10) << law;
    EXPECT_LT(rel_diff(equal(fbox(kEext)), 6.0 * ew), 1e-10) << law;
    EXPECT_LT(rel_diff(equal("f_box"), 6.0 * ew), 1e-10) << law;
    EXPECT_LT(rel_diff(equal("pe"), 6.0 * ew / natoms()), 1e-10) << "fix_modify energy " << law;
    EXPECT_EQ(equal(fbox(kNcontact)), 6.0);
    EXPECT_LT(rel_diff(equal(fbox(kPressure)), 6.0 * fw / (6.0 * X1 * X1)), 1e-10);
    // the forces cancel: the sphere has not moved
    const auto x = gather("x", 3);
    for (int k = 0; k < 3; k++) EXPECT_EQ(x[k], 0.0);
  }
}

TEST_F(LammpsTest, BoxOffCentreSpheresLoadOnlyTheWallsTheyTouch)
{
  // X = 1.56: walls at +-0.78.  Sphere 1 (r 0.5) at x = 0.3 presses xhi by 0.02;
  // sphere 2 (r 0.3) at (-0.2, -0.5, 0.5) presses ylo and zhi by 0.02 each.
  const double X = 1.56, dl = 0.02, fw = kYw * dl;
  commands(box_deck() + sphere(1, 0.3, 0, 0, 1.0) + sphere(2, -0.2, -0.5, 0.5, 0.6));
  command("fix box all membrane/box " + num(kYw) + " rate " + num(X) + " 0.0");
  commands("thermo_style custom step pe press pxx pyy pzz\n"
           "thermo_modify norm no\n");
  run(0);
  const double expected[6] = {0.0, fw, fw, 0.0, 0.0, fw};
  for (int w = 0; w < 6; w++) EXPECT_NEAR(equal(fbox(kWall0 + w)), expected[w], 1e-9 * fw) << w;
  EXPECT_NEAR(equal(fbox(kF)), 3.0 * fw, 1e-9 * fw);
  EXPECT_EQ(equal(fbox(kNcontact)), 3.0);
  const auto f = gather("f", 3);
  const double f_expected[6] = {-fw, 0.0, 0.0, 0.0, fw, -fw};
  for (int n = 0; n < 6; n++) EXPECT_NEAR(f[n], f_expected[n], 1e-9 * fw) << n;
  // no fix_modify: E_ext and the virial are not in pe / press
  EXPECT_EQ(equal("pe"), 0.0);
  EXPECT_EQ(equal("pxx"), 0.0);
  EXPECT_GT(equal("f_box"), 0.0);

  // fix_modify virial yes: stock wall convention, P_kk = sum F_w d_w / V (atoms at rest)
  command("fix_modify box virial yes energy yes");
  run(0);
  const double volume = 64.0;
  EXPECT_NEAR(equal("pxx"), fw * (0.5 - dl) / volume, 1e-9 * fw / volume);
  EXPECT_NEAR(equal("pyy"), fw * (0.3 - dl) / volume, 1e-9 * fw / volume);
  EXPECT_NEAR(equal("pzz"), fw * (0.3 - dl) / volume, 1e-9 * fw / volume);
  EXPECT_NEAR(equal("pe"), 3.0 * 0.5 * kYw * dl * dl, 1e-9 * kYw * dl * dl);
}

/* ----------------------------------------------------------------------
   work-energy balance: two rattling spheres (diameters 1 and 0.8, with
   velocity and spin, passing through each other: no pair style) squeezed by
   a variable side X(t) = 1.1 - 0.13 sin^2(pi step / N) down to 0.97 and
   released; W_ext = delta(KE + KE_rot + E_ext) [+ E_d with damping]
------------------------------------------------------------------------- */

namespace {

std::string rattling_spheres()
{
  return sphere(1, 0.05, -0.03, 0.02, 1.0) + sphere(2, -0.1, 0.08, 0.0, 0.8, 0.7) +
      "velocity all set 0.3 -0.2 0.1\n"
      "set atom 2 vx -0.4\n"
      "set atom 1 omega 1.0 -2.0 0.5\n";
}

constexpr long kSqueezeSteps = 20000;

}    // namespace

TEST_F(LammpsTest, BoxWorkEqualsEnergyChange)
{
  for (const std::string law : {"hooke", "hertz"}) {
    for (const bool damped : {false, true}) {
      reopen();
      commands(box_deck() + rattling_spheres());
      commands("variable side equal \"1.1 - 0.13*sin(PI*step/" + std::to_string(kSqueezeSteps) +
               ")^2\"\n"
               "fix box all membrane/box " +
               num(kYw) + " size v_side wall " + law + "\n");
      if (damped) command("fix damp all membrane/damping 0.5 0.0");
      const std::string energy = "c_ke + c_rke + f_box[9]";
      const std::string dissipated = damped ? " + f_damp" : "";
      run(0);
      const double e0 = equal(energy);
      EXPECT_EQ(equal(fbox(kWext)), 0.0);
      // the scale of the balance is the work of the squeeze (half 0): after the release
      // W_ext returns close to 0 (undamped), so |W| itself is no scale there
      double W_squeeze = 0.0;
      for (int half = 0; half < 2; half++) {
        run(kSqueezeSteps / 2);
        const double W = equal(fbox(kWext));
        const double dE = equal(energy + dissipated) - e0;
        const std::string what = law + (damped ? " damped" : "") + " half " + std::to_string(half);
        if (half == 0) {
          // squeezed to X = 0.97: the walls did work, part of it stored in E_ext
          EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.1 - 0.13);
          EXPECT_GT(equal(fbox(kEext)), 0.0) << what;
          EXPECT_GT(W, 0.0) << what;
          W_squeeze = W;
        } else {
          EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.1);
          EXPECT_EQ(equal(fbox(kEext)), 0.0) << what;    // released
          EXPECT_LT(W, W_squeeze) << what;               // the walls took work back
        }
        EXPECT_LT(std::fabs(W - dE), kEnergyTolerance * W_squeeze)
            << what << " W " << W << " dE " << dE;
        EXPECT_LT(std::fabs(W - dE), kVerletConsistentTolerance * W_squeeze) << what;
        std::printf("[ box ] %s: W_ext %.9g  dE %.9g  |W - dE| / W_squeeze %.3g\n", what.c_str(), W,
                    dE, std::fabs(W - dE) / W_squeeze);
      }
      if (damped) { EXPECT_GT(equal("f_damp"), 0.0); }
    }
  }
}

TEST_F(LammpsTest, BoxWorkEqualsEnergyChangeOnARamp)
{
  commands(box_deck() + rattling_spheres());
  command("fix box all membrane/box " + num(kYw) + " size 1.1 0.97 wall hertz");
  const std::string energy = "c_ke + c_rke + f_box[9]";
  run(0);
  const double e0 = equal(energy);
  run(10000);
  const double W = equal(fbox(kWext));
  EXPECT_GT(W, 0.0);
  EXPECT_LT(std::fabs(W - (equal(energy) - e0)), kEnergyTolerance * W);
  EXPECT_DOUBLE_EQ(equal(fbox(kX)), 0.97);
}

/* ---------------------------------------------------------------------- */

TEST_F(LammpsTest, BoxPackingFractionOverTheGroup)
{
  commands(box_deck() + sphere(1, 0, 0, 0, 1.0) + sphere(2, 0.5, 0.5, 0.5, 0.8) +
           sphere(3, -0.5, 0.3, 0.2, 0.6) + sphere(4, 1.0, 1.0, 1.0, 1.5) +
           "group inside id 1:3\n");
  const double X = 3.0;
  command("fix box inside membrane/box " + num(kYw) + " rate " + num(X) + " 0.0");
  run(0);
  const double sum_d3 = 1.0 + 0.512 + 0.216;    // atom 4 is not in the group
  EXPECT_NEAR(equal(fbox(kPhi)), kPi / 6.0 * sum_d3 / (X * X * X), 1e-14);
  EXPECT_EQ(equal(fbox(kNcontact)), 0.0);
  EXPECT_EQ(equal(fbox(kF)), 0.0);
  EXPECT_EQ(equal("f_box"), 0.0);
}

TEST_F(LammpsTest, BoxPressureControlHoldsTarget)
{
  // a damped off-centre hertz sphere: X relaxes until F / (6 X^2) = P
  const double P = 20.0, r = 0.5;
  commands(box_deck() + sphere(1, 0.03, -0.02, 0.01, 2.0 * r) + "velocity all set 0.2 0.1 0\n");
  command("fix box all membrane/box " + num(kYw) + " pressure " + num(P) + " 1.05 0.5 wall hertz");
  command("fix damp all membrane/damping 5.0 0.0");
  run(0);
  EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.05);
  run(5000);
  EXPECT_LT(equal(fbox(kX)), 1.0);    // it shrank into contact
  for (int sample = 0; sample < 5; sample++) {
    run(1000);
    EXPECT_LT(rel_diff(equal(fbox(kPressure)), P), 0.01) << "sample " << sample;
  }
  // the centred sphere in equilibrium: P = 6 F_w(delta) / (6 X^2), X = 2 (r - delta)
  const double X = equal(fbox(kX)), delta = r - 0.5 * X;
  EXPECT_LT(rel_diff(hertz_force(r, delta) / (X * X), P), 0.01);
}

/* ----------------------------------------------------------------------
   restart in the middle of a ramp: the run writes restart files at steps
   1000 and 2000 (restart 1000 file.*); continuing file.1000 with
   `run 2000 upto` gives the identical X(t), W_ext and trajectory
------------------------------------------------------------------------- */

// The restart test of both shapes: a run of 2000 steps ramping the container from X0 to X1
// writes restart files at steps 1000 and 2000; continuing the first with `run N upto` (at
// every stop in `stops`, X(t) on the ramp) ends at the full run's X, W_ext and positions, bit
// for bit.
class BoxRestartTest : public LammpsTest {
 protected:
  void restart_mid_ramp_continues(const std::string &name, double X0, double X1,
                                  const std::string &shape, const std::vector<int> &stops)
  {
    const std::string base = ::testing::TempDir() + name + ".restart.";
    const std::string fix = "fix box all membrane/box " + num(kYw) + " size " + num(X0) + " " +
        num(X1) + " wall hertz" + shape;
    commands(box_deck() + rattling_spheres());
    command(fix);
    command("restart 1000 " + base + "*");
    run(2000);
    const double X_full = equal(fbox(kX));
    const double W_full = equal(fbox(kWext));
    const auto x_full = gather("x", 3);
    EXPECT_DOUBLE_EQ(X_full, X1);
    ASSERT_GT(W_full, 0.0);

    reopen();
    command("read_restart " + base + "1000");
    commands("fix nve all nve/bpm/sphere\n"
             "compute ke all ke\n"
             "compute rke all erotate/sphere\n" +
             fix);
    run(0);
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), X0 + (X1 - X0) * 0.5);    // mid-ramp, not X0
    for (int stop : stops) {
      run(stop, "upto");
      EXPECT_DOUBLE_EQ(equal(fbox(kX)), X0 + (X1 - X0) * (stop / 2000.0)) << stop;
    }
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), X_full);
    EXPECT_DOUBLE_EQ(equal(fbox(kWext)), W_full);
    const auto x = gather("x", 3);
    for (size_t n = 0; n < x.size(); n++) EXPECT_DOUBLE_EQ(x[n], x_full[n]) << n;
    std::remove((base + "1000").c_str());
    std::remove((base + "2000").c_str());
  }
};

TEST_F(BoxRestartTest, BoxRestartMidRampContinuesIdentically)
{
  restart_mid_ramp_continues("membrane_box", 1.1, 0.97, "", {1500, 2000});
}

/* ----------------------------------------------------------------------
   a ramp over a schedule of several runs (doc/fix_membrane_box.rst): with
   run N start S stop E in every run it is one ramp over S..E; plain run N
   runs fix it to the first run's steps, X = X1 from that run's end on (the
   WARNING then: tests/reliability)
------------------------------------------------------------------------- */

TEST_F(LammpsTest, BoxRampOverChunkedRunsFollowsStartStop)
{
  const std::string fix = "fix box all membrane/box " + num(kYw) + " size 1.1 0.97 wall hertz";
  commands(box_deck() + rattling_spheres());
  command(fix);
  for (int chunk = 1; chunk <= 3; chunk++) {
    run(1000, "start 0 stop 3000");
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.1 + (0.97 - 1.1) * chunk / 3.0) << "chunk " << chunk;
  }

  reopen();
  commands(box_deck() + rattling_spheres());
  command(fix);
  run(1000);
  EXPECT_DOUBLE_EQ(equal(fbox(kX)), 0.97);    // the first plain run is the whole ramp
  run(1000);
  EXPECT_DOUBLE_EQ(equal(fbox(kX)), 0.97);
}

/* ----------------------------------------------------------------------
   guards
------------------------------------------------------------------------- */

// A domain that contains the cube is fine whatever the boundary (a cube outside a fixed
// boundary is an error: tests/reliability/test_bad_input.py).
TEST_F(LammpsTest, BoxCubeInsideAPeriodicBoxIsAccepted)
{
  commands("units lj\natom_style bpm/sphere\nboundary p p p\n"
           "region box block -2 2 -2 2 -2 2\ncreate_box 1 box\n" +
           sphere(1, 0, 0, 0, 1.0) + "fix nve all nve/bpm/sphere\n");
  EXPECT_EQ(error_of("fix box all membrane/box 1e4 rate 3.9 0.0\nrun 0"), "");
}

TEST_F(LammpsTest, BoxShrinkWrappedBoundaryNeedsNoContainingBox)
{
  // boundary s (or m) follows the atoms, which the walls keep inside the cube: a cube larger
  // than the box is fine there (along a fixed dimension it is an error, and after a run the
  // center keyword is required: tests/reliability/test_bad_input.py)
  commands(box_deck(1e-4, "s s s", 1.0) + sphere(1, 0, 0, 0, 1.0));
  EXPECT_EQ(error_of("fix box all membrane/box 1e4 size 4.5 1.0\nrun 10"), "");
  // after a run, with the centre given
  reopen();
  commands(box_deck(1e-4, "s s s", 1.0) + sphere(1, 0.3, 0, 0, 1.0) + sphere(2, -0.1, 0, 0, 0.2));
  run(0);
  EXPECT_EQ(error_of("fix box all membrane/box 1e4 size 4.5 1.0 center 0 0 0\nrun 0"), "");
}

TEST_F(LammpsTest, BoxShrinkWrappedBoundaryGivesTheSameRun)
{
  // the squeeze of the work-energy test in a fixed box that holds the cube and in a
  // shrink-wrapped one smaller than the cube: the walls see the same atoms, so the runs agree
  auto squeeze = [this](const std::string &boundary, double h) {
    reopen();
    commands(box_deck(1e-4, boundary, h) + rattling_spheres());
    commands("variable side equal \"1.1 - 0.13*sin(PI*step/" + std::to_string(kSqueezeSteps) +
             ")^2\"\n"
             "fix box all membrane/box " +
             num(kYw) + " size v_side wall hertz center 0 0 0\n");
    run(kSqueezeSteps / 2);
    return std::make_pair(
        gather("x", 3),
        std::array<double, 3>{equal(fbox(kWext)), equal(fbox(kEext)), equal(fbox(kNcontact))});
  };
  const auto fixed = squeeze("f f f", 2.0);
  const auto shrunk = squeeze("s s s", 0.6);
  EXPECT_LT(equal("lx"), 1.0);        // the shrink-wrapped box is smaller than the cube
  EXPECT_GT(fixed.second[0], 0.0);    // the walls did work
  for (int n = 0; n < 3; n++) EXPECT_LT(rel_diff(shrunk.second[n], fixed.second[n]), 1e-12) << n;
  for (size_t i = 0; i < fixed.first.size(); i++)
    EXPECT_NEAR(shrunk.first[i], fixed.first[i], 1e-12) << i;
}

/* ----------------------------------------------------------------------
   shape sphere: the spherical shell of diameter D = X (doc/design.rst (W5)-(W6))
------------------------------------------------------------------------- */

namespace {

// R* of a sphere in a concave shell: 1/R* = 1/r - 1/R_s (curvatures of opposite sign)
double concave_rstar(double r, double Rs)
{
  return 1.0 / (1.0 / r - 1.0 / Rs);
}

}    // namespace

TEST_F(LammpsTest, BoxShellHoldsOneSphereAtAGivenRho)
{
  // sphere r = 0.45 at rho = 1.2 along n = (2, -3, 6)/7 in a shell D = 3.2: delta = 0.05
  const double r = 0.45, D = 3.2, rho = 1.2, delta = r + rho - 0.5 * D;
  const double n[3] = {2.0 / 7.0, -3.0 / 7.0, 6.0 / 7.0};
  for (const std::string law : {"hooke", "hertz"}) {
    reopen();
    commands(box_deck() + sphere(1, rho * n[0], rho * n[1], rho * n[2], 2.0 * r));
    command("fix box all membrane/box " + num(kYw) + " rate " + num(D) + " 0.0 wall " + law +
            " shape sphere center 0 0 0");
    commands("thermo_style custom step pe pxx pyy pzz pxy pxz pyz\nthermo_modify norm no\n"
             "fix_modify box energy yes virial yes\n");
    run(0);
    const double rstar = concave_rstar(r, 0.5 * D);
    const double F = law == "hooke" ? kYw * delta
                                    : 4.0 / 3.0 * kYw * std::sqrt(rstar) * std::pow(delta, 1.5);
    const double E = law == "hooke" ? 0.5 * kYw * delta * delta
                                    : 8.0 / 15.0 * kYw * std::sqrt(rstar) * std::pow(delta, 2.5);
    // the overlap is that of the rounded positions: 1e-12 relative covers it
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), D);
    EXPECT_LT(rel_diff(equal(fbox(kF)), F), 1e-12) << law;
    EXPECT_LT(rel_diff(equal(fbox(kWall0)), F), 1e-12) << law;    // [3]: the shell
    for (int w = 1; w < 6; w++) EXPECT_EQ(equal(fbox(kWall0 + w)), 0.0) << law << " " << w;
    EXPECT_LT(rel_diff(equal(fbox(kEext)), E), 1e-12) << law;
    EXPECT_LT(rel_diff(equal("f_box"), E), 1e-12) << law;
    EXPECT_LT(rel_diff(equal("pe"), E), 1e-12) << law;
    EXPECT_EQ(equal(fbox(kNcontact)), 1.0);
    EXPECT_LT(rel_diff(equal(fbox(kPressure)), F / (kPi * D * D)), 1e-12) << law;
    const double d3 = 8.0 * r * r * r;
    EXPECT_LT(rel_diff(equal(fbox(kPhi)), d3 / (D * D * D)), 1e-14);
    // radially inward
    const auto f = gather("f", 3);
    for (int k = 0; k < 3; k++) EXPECT_NEAR(f[k], -F * n[k], 1e-12 * F) << law << " " << k;
    // virial: F d n_k n_l / V, d = R_s - rho the distance from the shell to the centre
    const double volume = 64.0, dw = 0.5 * D - rho;
    const char *comp[6] = {"pxx", "pyy", "pzz", "pxy", "pxz", "pyz"};
    const int kk[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    for (int m = 0; m < 6; m++)
      EXPECT_NEAR(equal(comp[m]), F * dw * n[kk[m][0]] * n[kk[m][1]] / volume,
                  1e-12 * F * dw / volume)
          << law << " " << comp[m];
  }
}

TEST_F(LammpsTest, BoxShellPackingFractionOverTheGroup)
{
  commands(box_deck() + sphere(1, 0, 0, 0, 1.0) + sphere(2, 0.5, 0.5, 0.5, 0.8) +
           sphere(3, -0.5, 0.3, 0.2, 0.6) + sphere(4, 1.0, 1.0, 1.0, 1.5) +
           "group inside id 1:3\n");
  const double D = 3.0;
  command("fix box inside membrane/box " + num(kYw) + " rate " + num(D) +
          " 0.0 shape sphere center 0 0 0");
  run(0);
  const double sum_d3 = 1.0 + 0.512 + 0.216;    // atom 4 is not in the group
  // the spheres' volume over the shell's
  const double volume = kPi / 6.0 * sum_d3, shell = kPi / 6.0 * D * D * D;
  EXPECT_NEAR(equal(fbox(kPhi)), volume / shell, 1e-14);
  EXPECT_EQ(equal(fbox(kNcontact)), 0.0);
  EXPECT_EQ(equal(fbox(kF)), 0.0);
}

// atoms held (no integrator): W_ext of a shrinking shell is the energy it stores, E_ext
TEST_F(LammpsTest, BoxShellWorkEqualsEnergyWithAtomsHeld)
{
  for (const std::string law : {"hooke", "hertz"}) {
    reopen();
    commands(membrane_test::bpm_box("-2", "2", "f f f", "") + "timestep 1e-4\n" +
             sphere(1, 0.3, 0.4, 0.8, 1.0) + sphere(2, -0.8, -0.4, -0.6, 0.6) +
             sphere(3, 0.1, -1.0, 0.2, 0.8));
    // rho + r = 1.443, 1.377, 1.425: shell diameter 2.9 to 2.7, contacts from 2.886 on
    command("fix box all membrane/box " + num(kYw) + " size 2.9 2.7 wall " + law +
            " shape sphere center 0 0 0");
    run(0);
    EXPECT_EQ(equal(fbox(kEext)), 0.0);
    run(2000);
    EXPECT_DOUBLE_EQ(equal(fbox(kX)), 2.7);
    const double W = equal(fbox(kWext)), E = equal(fbox(kEext));
    EXPECT_EQ(equal(fbox(kNcontact)), 3.0);
    ASSERT_GT(E, 0.0);
    std::printf("[ box ] shell %s held: W_ext %.12g  E_ext %.12g  |W - E| / E %.3g\n", law.c_str(),
                W, E, std::fabs(W - E) / E);
    // the trapezoid in D with 2000 steps: exact for hooke (F linear in D) up to the steps
    // where a contact starts; O(dD^2) for hertz
    EXPECT_LT(std::fabs(W - E), 1e-6 * E) << law;
  }
}

TEST_F(LammpsTest, BoxShellWorkEqualsEnergyChange)
{
  // the rattling spheres (rho + r <= 0.562) in a shell D(t) = 1.2 - 0.15 sin^2(pi t/T),
  // squeezed to D = 1.05 and released, as the cube's BoxWorkEqualsEnergyChange, at half its
  // time step: the hooke spheres bounce in the shell (a contact starts and ends many times),
  // and velocity Verlet's own error of the balance was measured 2.7e-5, 4.0e-6, 4.8e-7 of
  // W_squeeze at dt = 1e-4, 5e-5, 2.5e-5 (O(dt^2) or faster: the rule is consistent); at
  // 5e-5 the bound kVerletConsistentTolerance tells the trapezoid from a rectangle rule
  const double dt = 5e-5;
  const long steps = 2 * kSqueezeSteps;    // the same T
  for (const std::string law : {"hooke", "hertz"}) {
    reopen();
    commands(box_deck(dt) + rattling_spheres());
    commands("variable side equal \"1.2 - 0.15*sin(PI*step/" + std::to_string(steps) +
             ")^2\"\n"
             "fix box all membrane/box " +
             num(kYw) + " size v_side wall " + law + " shape sphere\n");
    const std::string energy = "c_ke + c_rke + f_box[9]";
    run(0);
    const double e0 = equal(energy);
    double W_squeeze = 0.0;
    for (int half = 0; half < 2; half++) {
      run(steps / 2);
      const double W = equal(fbox(kWext)), dE = equal(energy) - e0;
      const std::string what = "shell " + law + " half " + std::to_string(half);
      if (half == 0) {
        EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.05);
        EXPECT_GT(W, 0.0) << what;
        W_squeeze = W;
      } else {
        EXPECT_DOUBLE_EQ(equal(fbox(kX)), 1.2);
        EXPECT_LT(W, W_squeeze) << what;    // the shell took work back
      }
      std::printf("[ box ] %s: W_ext %.9g  dE %.9g  E_ext %.6g  |W - dE| / W_squeeze %.3g\n",
                  what.c_str(), W, dE, equal(fbox(kEext)), std::fabs(W - dE) / W_squeeze);
      EXPECT_LT(std::fabs(W - dE), kEnergyTolerance * W_squeeze) << what;
      EXPECT_LT(std::fabs(W - dE), kVerletConsistentTolerance * W_squeeze) << what;
    }
  }
}

TEST_F(LammpsTest, BoxShellPressureControlHoldsTarget)
{
  // two damped spheres in contact (pair hooke), along a diameter of a hertz shell: D relaxes
  // until F / (pi D^2) = P; then each sphere is in balance, shell force = pair force
  const double P = 20.0, r = 0.5, kpair = 1e4;
  commands(box_deck() + sphere(1, 0.5, 0.02, 0.0, 2.0 * r) + sphere(2, -0.5, -0.01, 0.0, 2.0 * r) +
           "velocity all set 0.2 0.1 0\n"
           "pair_style membrane/contact\npair_coeff * * hooke " +
           num(kpair) + "\n");
  command("fix box all membrane/box " + num(kYw) + " pressure " + num(P) +
          " 2.2 0.5 wall hertz shape sphere center 0 0 0");
  // damped faster than the cube's one sphere: the pair's centre of mass rattles in the shell
  // at omega ~ 65 (5.0 leaves 8 % of it after the 10000 steps)
  command("fix damp all membrane/damping 50.0 0.0");
  run(0);
  EXPECT_DOUBLE_EQ(equal(fbox(kX)), 2.2);
  run(5000);
  EXPECT_LT(equal(fbox(kX)), 2.0);    // it shrank into contact
  for (int sample = 0; sample < 5; sample++) {
    run(1000);
    EXPECT_LT(rel_diff(equal(fbox(kPressure)), P), 0.01) << "sample " << sample;
  }
  // the balance from the positions alone: the concave hertz force on each sphere equals the
  // pair force, and P pi D^2 is their sum
  const double D = equal(fbox(kX));
  const auto x = gather("x", 3);
  double rho[2], sep2 = 0.0;
  for (int i = 0; i < 2; i++)
    rho[i] =
        std::sqrt(x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1] + x[3 * i + 2] * x[3 * i + 2]);
  for (int k = 0; k < 3; k++) sep2 += (x[k] - x[3 + k]) * (x[k] - x[3 + k]);
  const double fpair = kpair * (2.0 * r - std::sqrt(sep2));
  double Fsum = 0.0;
  for (int i = 0; i < 2; i++) {
    const double delta = r + rho[i] - 0.5 * D;
    const double Fw = 4.0 / 3.0 * kYw * std::sqrt(concave_rstar(r, 0.5 * D)) * std::pow(delta, 1.5);
    EXPECT_LT(rel_diff(Fw, fpair), 0.01) << i;

    Fsum += Fw;
  }
  EXPECT_LT(rel_diff(Fsum / (kPi * D * D), P), 0.01);
  std::printf("[ box ] shell pressure: D %.6g  p %.6g  P %.6g  F_pair %.6g F %.9g\n", D,
              equal(fbox(kPressure)), P, fpair, equal(fbox(kF)));
}

TEST_F(BoxRestartTest, BoxShellRestartMidRampContinuesIdentically)
{
  restart_mid_ramp_continues("membrane_shell", 1.2, 1.1, " shape sphere", {2000});
}

// shape cube is the default: the same run, bit for bit
TEST_F(LammpsTest, BoxShapeCubeIsTheDefault)
{
  auto squeeze = [this](const std::string &keyword) {
    reopen();
    commands(box_deck() + rattling_spheres());
    command("fix box all membrane/box " + num(kYw) + " size 1.1 0.97 wall hertz" + keyword);
    run(1000);
    auto x = gather("x", 3);
    for (int n : {kF, kEext, kWext, kPhi, kPressure}) x.push_back(equal(fbox(n)));
    return x;
  };
  const auto plain = squeeze("");
  const auto cube = squeeze(" shape cube");
  ASSERT_GT(plain[plain.size() - 3], 0.0);    // W_ext: the walls worked
  for (size_t n = 0; n < plain.size(); n++) EXPECT_EQ(cube[n], plain[n]) << n;
}
