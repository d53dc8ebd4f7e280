// SPDX-License-Identifier: GPL-2.0-only
// bond_style membrane/beam through LAMMPS: cantilevers against closed forms, objectivity,
// exact gradient, balance laws, energy conservation, outputs, tethers, large rotations
// (newton on/off, restart, data file, single(), extract(): tests/reference; error messages:
// tests/reliability/test_bad_input.py).
#include "beam_decks.h"
#include "lammps_fixture.h"

#include "atom.h"
#include "bond.h"
#include "fix_external.h"
#include "force.h"
#include "lammps.h"
#include "library.h"
#include "modify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace membrane_test;

namespace {

constexpr double kE = 5.0e3;
constexpr double kNu = 1.0 / 3.0;
constexpr double kW = 1.0;    // in-plane width
constexpr double kH = 0.5;    // thickness, w != h so that I_h and I_w differ
constexpr double kKappa = 5.0 / 6.0;
constexpr double kArea = kW * kH;
constexpr double kIh = kW * kH * kH * kH / 12.0;    // out-of-plane bending
constexpr double kIw = kH * kW * kW * kW / 12.0;    // in-plane bending
constexpr double kG = kE / (2.0 * (1.0 + kNu));
// Roark: a = max(w,h), b = min(w,h), J = a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))]
const double kJ =
    kW * kH * kH * kH * (1.0 / 3.0 - 0.21 * (kH / kW) * (1.0 - std::pow(kH / kW, 4) / 12.0));
constexpr double kClosedFormTolerance = 5e-3;    // the 0.5%

std::string coeff_line()
{
  return "bond_coeff 1 " + std::to_string(kE) + " " + std::to_string(kNu) + " " +
      std::to_string(kW) + " " + std::to_string(kH) + "\n";
}

std::string beam_style(const std::string &theory)
{
  return "bond_style membrane/beam theory " + theory + "\n" + coeff_line();
}

struct TipLoad {
  std::array<double, 3> force{0, 0, 0};
  std::array<double, 3> torque{0, 0, 0};
};

// fix external callback: adds a constant torque to the tip atom (fix addforce does forces).
struct TipTorque {
  LAMMPS_NS::LAMMPS *lmp;
  LAMMPS_NS::tagint tip;
  std::array<double, 3> torque;
};

void add_tip_torque(void *ptr, LAMMPS_NS::bigint, int nlocal, LAMMPS_NS::tagint *tag, double **,
                    double **fexternal)
{
  auto *data = static_cast<TipTorque *>(ptr);
  double **torque = data->lmp->atom->torque;
  for (int i = 0; i < nlocal; i++) {
    fexternal[i][0] = fexternal[i][1] = fexternal[i][2] = 0.0;
    if (tag[i] == data->tip)
      for (int k = 0; k < 3; k++) torque[i][k] += data->torque[k];
  }
}

class BeamTest : public LammpsTest {
 protected:
  TipTorque tip_torque{};

  // Cantilever of n elements of length L0 along x, clamped at atom 1, loaded at the tip,
  // damped to rest. Returns tip displacement and tip rotation vector.
  void cantilever(int n, double L0, const std::string &theory, const TipLoad &load,
                  std::array<double, 3> &displacement, std::array<double, 3> &rotation)
  {
    const std::string tip = std::to_string(n + 1);
    commands(beam_box(-2.0, n * L0 + 2.0) + beam_chain(n, L0) + beam_style(theory) +
             "set type 1 diameter 1.0\n"
             "set type 1 mass 1.0\n"
             "group clamp id 1\n"
             "group tip id " +
             tip +
             "\n"
             "fix nve all nve/bpm/sphere\n"
             "fix clamp clamp freeze\n"
             "fix load tip addforce " +
             std::to_string(load.force[0]) + " " + std::to_string(load.force[1]) + " " +
             std::to_string(load.force[2]) +
             "\n"
             "fix torque tip external pf/callback 1 1\n"
             "fix damp all membrane/damping 0.7 0.5\n"
             "timestep 0.002\n"
             "thermo_style custom step ke\nthermo_modify norm no\n");
    tip_torque = {lmp, n + 1, load.torque};
    auto *fix = dynamic_cast<LAMMPS_NS::FixExternal *>(lmp->modify->get_fix_by_id("torque"));
    ASSERT_NE(fix, nullptr);
    fix->set_callback(&add_tip_torque, &tip_torque);

    // relax until the tip stops moving
    std::vector<double> last;
    for (int chunk = 0; chunk < 200; chunk++) {
      run(5000);
      auto x = gather("x", 3);
      std::vector<double> now(x.end() - 3, x.end());
      if (!last.empty() &&
          std::fabs(now[0] - last[0]) + std::fabs(now[1] - last[1]) + std::fabs(now[2] - last[2]) <
              1e-12)
        break;
      last = now;
    }
    const auto x = gather("x", 3);
    const auto q = gather("quat", 4);
    displacement = {x[3 * n] - n * L0, x[3 * n + 1], x[3 * n + 2]};
    // small rotation vector from the tip quaternion: 2 (qx, qy, qz) / qw
    for (int k = 0; k < 3; k++) rotation[k] = 2.0 * q[4 * n + 1 + k] / q[4 * n];
  }
};

void expect_close(double value, double expected, const char *what)
{
  EXPECT_LT(rel_diff(value, expected), kClosedFormTolerance)
      << what << ": " << value << " vs closed form " << expected;
}

}    // namespace

// ---------------------------------------------------------------- cantilevers

class CantileverTest : public BeamTest, public ::testing::WithParamInterface<int> {};

TEST_P(CantileverTest, TipLoadOutOfPlane)
{
  const int n = GetParam();
  const double L = n * 1.0, P = 1e-3 * 3.0 * kE * kIh / (L * L);    // deflection 1e-3 L
  std::array<double, 3> u, th;
  cantilever(n, 1.0, "euler", {{0, 0, P}, {0, 0, 0}}, u, th);
  expect_close(u[2], P * L * L * L / (3 * kE * kIh), "deflection PL^3/(3EI_h)");
  expect_close(-th[1], P * L * L / (2 * kE * kIh), "tip rotation PL^2/(2EI_h)");
  EXPECT_LT(std::fabs(u[1]), 1e-6 * u[2]);
}

TEST_P(CantileverTest, TipLoadInPlane)
{
  const int n = GetParam();
  const double L = n * 1.0, P = 1e-3 * 3.0 * kE * kIw / (L * L);
  std::array<double, 3> u, th;
  cantilever(n, 1.0, "euler", {{0, P, 0}, {0, 0, 0}}, u, th);
  expect_close(u[1], P * L * L * L / (3 * kE * kIw), "deflection PL^3/(3EI_w)");
  expect_close(th[2], P * L * L / (2 * kE * kIw), "tip rotation PL^2/(2EI_w)");
  EXPECT_LT(std::fabs(u[2]), 1e-6 * u[1]);
}

TEST_P(CantileverTest, TimoshenkoAddsShear)
{
  // short elements (L = 2 for the chain) so that the shear term is a few percent
  const int n = GetParam();
  const double L0 = (n == 1) ? 1.0 : 0.2;
  const double L = n * L0, P = 1e-3 * 3.0 * kE * kIh / (L * L);
  std::array<double, 3> u, th;
  cantilever(n, L0, "timoshenko", {{0, 0, P}, {0, 0, 0}}, u, th);
  const double bending = P * L * L * L / (3 * kE * kIh), shear = P * L / (kKappa * kG * kArea);
  expect_close(u[2], bending + shear, "deflection PL^3/(3EI) + PL/(kappa GA)");
  // the shear part is resolved, not hidden in the tolerance
  EXPECT_GT(shear / bending, 4 * kClosedFormTolerance);
}

TEST_P(CantileverTest, TipMoment)
{
  const int n = GetParam();
  const double L = n * 1.0, M = 1e-3 * kE * kIh / L;    // rotation 1e-3
  std::array<double, 3> u, th;
  cantilever(n, 1.0, "euler", {{0, 0, 0}, {0, M, 0}}, u, th);
  expect_close(th[1], M * L / (kE * kIh), "rotation ML/(EI_h)");
  expect_close(-u[2], M * L * L / (2 * kE * kIh), "deflection ML^2/(2EI_h)");
}

TEST_P(CantileverTest, AxialLoad)
{
  const int n = GetParam();
  const double L = n * 1.0, P = 1e-3 * kE * kArea;
  std::array<double, 3> u, th;
  cantilever(n, 1.0, "euler", {{P, 0, 0}, {0, 0, 0}}, u, th);
  expect_close(u[0], P * L / (kE * kArea), "stretch PL/(EA)");
}

TEST_P(CantileverTest, Torque)
{
  const int n = GetParam();
  const double L = n * 1.0, T = 1e-3 * kG * kJ / L;
  std::array<double, 3> u, th;
  cantilever(n, 1.0, "euler", {{0, 0, 0}, {T, 0, 0}}, u, th);
  expect_close(th[0], T * L / (kG * kJ), "twist TL/(GJ)");
}

INSTANTIATE_TEST_SUITE_P(Elements, CantileverTest, ::testing::Values(1, 10));

// ---------------------------------------------------------------- deformed clusters

namespace {

// A small bonded sheet (3x3 sites) with random body orientations. With `reference_first`
// its reference state is the flat sheet (captured by a run 0) and the atoms are displaced
// after it; otherwise the displaced state is the reference.
std::string random_sheet(const std::string &theory, unsigned seed, bool reference_first = true)
{
  const std::string head = beam_box(-6, 6) + beam_sheet(3, 3, 1.0, -1.0) + beam_style(theory) +
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
      "thermo_style custom step pe ebond\nthermo_modify norm no\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::string moves;
  for (int id = 1; id <= 9; id++)
    moves += "displace_atoms id" + std::to_string(id) + " move " + std::to_string(0.08 * u(rng)) +
        " " + std::to_string(0.08 * u(rng)) + " " + std::to_string(0.08 * u(rng)) + "\n";
  std::string groups;
  for (int id = 1; id <= 9; id++)
    groups += "group id" + std::to_string(id) + " id " + std::to_string(id) + "\n";
  const std::string quats = "set group all quat/random " + std::to_string(1000 + seed) + "\n";
  return reference_first ? head + groups + quats + "run 0\n" + moves
                         : head + groups + quats + moves + "run 0\n";
}
std::string deformed_sheet(const std::string &theory, unsigned seed)
{
  return random_sheet(theory, seed, true);
}

}    // namespace

class DeformedBeamTest : public BeamTest {
 protected:
  // Deform: move each atom a little, turn each by up to ~0.3 rad about a random axis.
  void deform(unsigned seed)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto x = gather("x", 3);
    auto q = gather("quat", 4);
    for (size_t i = 0; i < x.size(); i++) x[i] += 0.05 * u(rng);
    for (long i = 0; i < natoms(); i++) {
      double axis[3] = {u(rng), u(rng), u(rng)};
      const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      const double angle = 0.3 * u(rng);
      rotate_quat(&q[4 * i], axis[0] / n * angle, axis[1] / n * angle, axis[2] / n * angle);
    }
    scatter("x", x, 3);
    scatter("quat", q, 4);
  }
  void scatter(const std::string &name, std::vector<double> &data, int count)
  {
    lammps_scatter_atoms(lmp, name.c_str(), 1, count, data.data());
  }
  // q -> exp(eps/2) q (space-frame rotation by the vector eps)
  static void rotate_quat(double *q, double ex, double ey, double ez)
  {
    const double angle = std::sqrt(ex * ex + ey * ey + ez * ez);
    double r[4] = {1.0, 0.0, 0.0, 0.0};
    if (angle > 0.0) {
      const double s = std::sin(0.5 * angle) / angle;
      r[0] = std::cos(0.5 * angle);
      r[1] = s * ex;
      r[2] = s * ey;
      r[3] = s * ez;
    }
    const double p[4] = {q[0], q[1], q[2], q[3]};
    q[0] = r[0] * p[0] - r[1] * p[1] - r[2] * p[2] - r[3] * p[3];
    q[1] = r[0] * p[1] + r[1] * p[0] + r[2] * p[3] - r[3] * p[2];
    q[2] = r[0] * p[2] - r[1] * p[3] + r[2] * p[0] + r[3] * p[1];
    q[3] = r[0] * p[3] + r[1] * p[2] - r[2] * p[1] + r[3] * p[0];
  }
  double energy()
  {
    run(0);
    return thermo("ebond");
  }
};

TEST_F(DeformedBeamTest, ForcesAndTorquesAreTheEnergyGradient)
{
  for (const std::string theory : {"euler", "timoshenko"}) {
    reopen();
    commands(deformed_sheet(theory, 7));
    deform(11);
    const double e0 = energy();
    ASSERT_GT(e0, 0.0);
    const auto f = gather("f", 3), t = gather("torque", 3);
    auto x = gather("x", 3), q = gather("quat", 4);
    const double h = 1e-6;
    double err = 0.0, scale = 0.0;
    for (long i = 0; i < natoms(); i++)
      for (int k = 0; k < 3; k++) {
        auto xp = x, xm = x;
        xp[3 * i + k] += h;
        xm[3 * i + k] -= h;
        scatter("x", xp, 3);
        const double ep = energy();
        scatter("x", xm, 3);
        const double em = energy();
        scatter("x", x, 3);
        const double fd = -(ep - em) / (2 * h);
        err = std::max(err, std::fabs(fd - f[3 * i + k]));
        scale = std::max(scale, std::fabs(f[3 * i + k]));

        auto qp = q, qm = q;
        double eps[3] = {0, 0, 0};
        eps[k] = h;
        rotate_quat(&qp[4 * i], eps[0], eps[1], eps[2]);
        rotate_quat(&qm[4 * i], -eps[0], -eps[1], -eps[2]);
        scatter("quat", qp, 4);
        const double tp = energy();
        scatter("quat", qm, 4);
        const double tm = energy();
        scatter("quat", q, 4);
        const double td = -(tp - tm) / (2 * h);
        err = std::max(err, std::fabs(td - t[3 * i + k]));
        scale = std::max(scale, std::fabs(t[3 * i + k]));
      }
    EXPECT_LT(err / scale, 1e-6) << theory;
  }
}

TEST_F(DeformedBeamTest, BalanceOfMomentumAndAngularMomentum)
{
  commands(deformed_sheet("euler", 3));
  deform(5);
  energy();
  const auto x = gather("x", 3), f = gather("f", 3), t = gather("torque", 3);
  double F[3] = {0, 0, 0}, L[3] = {0, 0, 0}, scale = 0.0;
  for (long i = 0; i < natoms(); i++) {
    const double *xi = &x[3 * i], *fi = &f[3 * i];
    const double c[3] = {xi[1] * fi[2] - xi[2] * fi[1], xi[2] * fi[0] - xi[0] * fi[2],
                         xi[0] * fi[1] - xi[1] * fi[0]};
    for (int k = 0; k < 3; k++) {
      F[k] += fi[k];
      L[k] += t[3 * i + k] + c[k];
      scale = std::max({scale, std::fabs(fi[k]), std::fabs(t[3 * i + k])});
    }
  }
  ASSERT_GT(scale, 0.0);
  for (int k = 0; k < 3; k++) {
    EXPECT_LT(std::fabs(F[k]), 1e-12 * scale);
    EXPECT_LT(std::fabs(L[k]), 1e-12 * scale);
  }
}

TEST_F(DeformedBeamTest, RigidRotationKeepsEnergyAndRotatesForces)
{
  const std::vector<std::array<double, 4>> rotations = {
      {1, 0, 0, 179}, {0, 1, 0, 90}, {0, 0, 1, 135}, {1, 2, 3, 170}, {-2, 1, 0.5, 60}};
  for (const auto &rot : rotations) {
    reopen();
    commands(deformed_sheet("euler", 17));
    deform(19);
    const double e0 = energy();
    const auto f0 = gather("f", 3), t0 = gather("torque", 3);
    command("displace_atoms all rotate 0.3 -0.2 0.1 " + std::to_string(rot[0]) + " " +
            std::to_string(rot[1]) + " " + std::to_string(rot[2]) + " " + std::to_string(rot[3]));
    const double e1 = energy();
    const auto f1 = gather("f", 3), t1 = gather("torque", 3);
    EXPECT_LT(rel_diff(e1, e0), 1e-10) << "rotation by " << rot[3];

    // rotation matrix of the same rotation (Rodrigues)
    const double n = std::sqrt(rot[0] * rot[0] + rot[1] * rot[1] + rot[2] * rot[2]);
    const double a[3] = {rot[0] / n, rot[1] / n, rot[2] / n}, th = rot[3] * M_PI / 180.0;
    const double c = std::cos(th), s = std::sin(th);
    double R[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) R[i][j] = (i == j ? c : 0.0) + (1 - c) * a[i] * a[j];
    R[0][1] -= s * a[2];
    R[0][2] += s * a[1];
    R[1][0] += s * a[2];
    R[1][2] -= s * a[0];
    R[2][0] -= s * a[1];
    R[2][1] += s * a[0];
    double err = 0.0, scale = 0.0;
    for (long i = 0; i < natoms(); i++)
      for (int k = 0; k < 3; k++) {
        double rf = 0.0, rt = 0.0;
        for (int m = 0; m < 3; m++) {
          rf += R[k][m] * f0[3 * i + m];
          rt += R[k][m] * t0[3 * i + m];
        }
        err = std::max({err, std::fabs(rf - f1[3 * i + k]), std::fabs(rt - t1[3 * i + k])});
        scale = std::max({scale, std::fabs(f0[3 * i + k]), std::fabs(t0[3 * i + k])});
      }
    EXPECT_LT(err / scale, 1e-10) << "rotation by " << rot[3];
  }
}

TEST_F(DeformedBeamTest, UndeformedRotatedSheetIsStressFree)
{
  commands(random_sheet("timoshenko", 23, false));    // reference: the perturbed state
  command("displace_atoms all rotate 0 0 0 1 1 1 150");
  EXPECT_LT(std::fabs(energy()), 1e-20);
  const auto f = gather("f", 3), t = gather("torque", 3);
  for (size_t i = 0; i < f.size(); i++) {
    EXPECT_LT(std::fabs(f[i]), 1e-9);
    EXPECT_LT(std::fabs(t[i]), 1e-9);
  }
}

// ---------------------------------------------------------------- dynamics

namespace {

std::string vibrating_sheet(const std::string &newton, const std::string &extra = "",
                            double dt = 1e-3, const std::string &style = "euler")
{
  return "newton " + newton + "\n" + beam_box(-8, 8) + beam_sheet(4, 4, 1.0, -1.5) +
      beam_style(style) +
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
      "velocity all create 0.02 4928459 loop geom\n"
      "set group all omega 0.3 -0.2 0.5\n"
      "fix nve all nve/bpm/sphere\n"
      "compute rke all erotate/sphere\n"
      "variable etot equal ke+c_rke+ebond\n"
      "thermo_style custom step ke c_rke ebond v_etot press\nthermo_modify norm no\n"
      "timestep " +
      std::to_string(dt) + "\n" + extra;
}

}    // namespace

TEST_F(BeamTest, NveConservesEnergy)
{
  // velocity Verlet's energy error is O(dt^2) (measured: 4.6e-3 at dt = 1e-3, 2.9e-4 at
  // 2.5e-4, 4.6e-5 at 1e-4 over t = 20); the issue asks 1e-4 over 1e5 steps
  commands(vibrating_sheet("on off", "", 1e-4));
  run(0);
  const double e0 = equal("v_etot");
  double max_ebond = 0.0, max_drift = 0.0;
  for (int chunk = 0; chunk < 20; chunk++) {
    run(5000);
    max_ebond = std::max(max_ebond, equal("ebond"));
    max_drift = std::max(max_drift, std::fabs(equal("v_etot") - e0));
  }
  EXPECT_GT(max_ebond, 0.05 * e0);    // energy does flow through the beams
  EXPECT_LT(max_drift / e0, 1e-4);
}

// ---------------------------------------------------------------- every k (impulse r-RESPA)

TEST_F(BeamTest, EveryKActsAtEveryKthStepWithKTimesTheForce)
{
  constexpr int k = 3;
  const std::string every = "euler every " + std::to_string(k);
  // references at rest (run 0), then a deformed state, the same in every run below
  const std::string deform = "run 0\n"
                             "displace_atoms all random 0.05 0.05 0.1 734987\n"
                             "set group all quat/random 8371\n"
                             "compute bl all bond/local engpot\n"
                             "compute sum all reduce sum c_bl inputs local\n"
                             "thermo_style custom step ebond c_sum press\n"
                             "thermo_modify norm no\n";
  commands(vibrating_sheet("on off", deform));
  run(0);
  const double ebond1 = equal("ebond"), press1 = equal("press");
  const auto f1 = gather("f", 3), t1 = gather("torque", 3);
  reopen();
  commands(vibrating_sheet("on off", deform, 1e-3, every));
  run(0);    // step 0: an impulse, k times the force and torque of every step
  const auto fk = gather("f", 3), tk = gather("torque", 3);
  double fmax = 0.0, tmax = 0.0;
  for (size_t i = 0; i < f1.size(); i++) {
    fmax = std::max(fmax, std::fabs(f1[i]));
    tmax = std::max(tmax, std::fabs(t1[i]));
  }
  ASSERT_GT(fmax, 1.0);
  ASSERT_GT(tmax, 1.0);
  for (size_t i = 0; i < f1.size(); i++) {    // k (a + b) against k a + k b: round-off only
    EXPECT_NEAR(fk[i], k * f1[i], 1e-14 * k * fmax);
    EXPECT_NEAR(tk[i], k * t1[i], 1e-14 * k * tmax);
  }
  // energy and virial are the beams' own, not k times them
  EXPECT_EQ(equal("ebond"), ebond1);
  EXPECT_EQ(equal("press"), press1);

  for (int step = 1; step <= 2 * k; step++) {
    run(1);
    const auto f = gather("f", 3), t = gather("torque", 3);
    double largest = 0.0;
    for (size_t i = 0; i < f.size(); i++)
      largest = std::max({largest, std::fabs(f[i]), std::fabs(t[i])});
    if (step % k == 0)
      EXPECT_GT(largest, 1.0) << "step " << step;
    else
      EXPECT_EQ(largest, 0.0) << "step " << step;    // no beam force between the impulses
    // the energy asked for at every step is exact: the sum of single() over the bonds
    EXPECT_GT(equal("c_sum"), 0.0);
    EXPECT_LT(rel_diff(equal("ebond"), equal("c_sum")), 1e-12) << "step " << step;
  }
}

TEST_F(BeamTest, EveryKConvergesAtSecondOrderInKDt)
{
  // impulse r-RESPA is second order in the outer step k dt: the energy error and the distance
  // from the every-1 trajectory grow as k^2 (a force scaled wrongly, or an impulse at the
  // wrong step, gives a first-order or O(1) error instead)
  const double dt = 1e-4;
  auto trajectory = [&](int k, double &drift) {
    reopen();
    commands(vibrating_sheet("on off", "", dt, "euler every " + std::to_string(k)));
    run(0);
    const double e0 = equal("v_etot");
    drift = 0.0;
    for (int chunk = 0; chunk < 20; chunk++) {
      run(2400);    // a multiple of every k: the energies are read at impulse steps
      drift = std::max(drift, std::fabs(equal("v_etot") - e0) / e0);
    }
    return gather("x", 3);
  };
  double d1 = 0.0, d2 = 0.0, d4 = 0.0;
  const auto x1 = trajectory(1, d1);
  const auto x2 = trajectory(2, d2);
  const auto x4 = trajectory(4, d4);
  double e2 = 0.0, e4 = 0.0;
  for (size_t i = 0; i < x1.size(); i++) {
    e2 = std::max(e2, std::fabs(x2[i] - x1[i]));
    e4 = std::max(e4, std::fabs(x4[i] - x1[i]));
  }
  ASSERT_GT(e2, 0.0);
  EXPECT_GT(e4 / e2, 3.0);    // 4 for exact second order
  EXPECT_LT(e4 / e2, 5.5);
  // measured: position error 2.2e-5 (k = 2) and 1.0e-4 (k = 4); energy error 4.0e-5, 1.6e-4
  // and 6.5e-4 at k = 1, 2, 4 (Verlet's own dt^2 error times k^2)
  EXPECT_GT(d2 / d1, 3.0);
  EXPECT_LT(d2 / d1, 5.5);
  EXPECT_GT(d4 / d2, 3.0);
  EXPECT_LT(d4 / d2, 5.5);
}

TEST_F(BeamTest, EveryKSurvivesRestart)
{
  // every k is a setting of the style, kept in restart files (run 5: step 5 is between the
  // impulses of every 5 only if it was restored; with every 1 the beams act there)
  const std::string restart = ::testing::TempDir() + "membrane_beam_every.restart";
  commands(vibrating_sheet("on off", "", 1e-3, "euler every 5"));
  run(4);
  command("write_restart " + restart);
  reopen();
  commands("read_restart " + restart + "\ncomm_modify vel yes\nfix nve all nve/bpm/sphere\n");
  run(1);    // step 5: an impulse
  double largest = 0.0;
  for (double v : gather("f", 3)) largest = std::max(largest, std::fabs(v));
  EXPECT_GT(largest, 0.0);
  run(1);    // step 6: none
  largest = 0.0;
  for (double v : gather("f", 3)) largest = std::max(largest, std::fabs(v));
  EXPECT_EQ(largest, 0.0);
}

TEST_F(BeamTest, NewBondCoeffTakesEffectAtTheNextRun)
{
  // the style keeps each bond's stiffness between steps: a new bond_coeff (E doubled,
  // every stiffness doubles) must reach the next run's energy and forces
  commands(vibrating_sheet("on off"));
  run(200);
  const double e1 = equal("ebond");
  const auto f1 = gather("f", 3);
  ASSERT_GT(e1, 0.0);
  commands("bond_coeff 1 " + std::to_string(2.0 * kE) + " " + std::to_string(kNu) + " " +
           std::to_string(kW) + " " + std::to_string(kH) + "\n");
  run(0);
  EXPECT_LT(rel_diff(equal("ebond"), 2.0 * e1), 1e-12);
  const auto f2 = gather("f", 3);
  for (size_t i = 0; i < f1.size(); i++)
    EXPECT_NEAR(f2[i], 2.0 * f1[i], 1e-10 * std::max(1.0, std::fabs(f1[i])));
}

class NewBondTest : public BeamTest, public ::testing::WithParamInterface<const char *> {};

TEST_P(NewBondTest, StartsAtRestInItsGeometryOfCreation)
{
  // a bond created between runs (create_bonds; also fix bond/create in a run: any new entry of
  // a rebuilt bond list) takes its reference (rest length, end frames) from the geometry it is
  // created in: it adds no energy, force or torque there. Without its reference (rest length
  // 0) its first evaluation is non-finite.
  commands(vibrating_sheet("on off", "", 1e-3, GetParam()));
  run(201);    // step 201: an impulse of every 3 (the beams act, with 3 times their force)
  const double e1 = equal("ebond");
  const auto f1 = gather("f", 3), t1 = gather("torque", 3);
  ASSERT_GT(e1, 0.0);
  commands("create_bonds single/bond 1 1 3\n");    // two sites of the first row, d = 2 apart
  ASSERT_EQ(thermo("bonds"), 34.0);
  run(0);
  EXPECT_LT(rel_diff(equal("ebond"), e1), 1e-12);
  const auto f2 = gather("f", 3), t2 = gather("torque", 3);
  for (size_t i = 0; i < f1.size(); i++) {
    EXPECT_NEAR(f2[i], f1[i], 1e-12 * std::max(1.0, std::fabs(f1[i])));
    EXPECT_NEAR(t2[i], t1[i], 1e-12 * std::max(1.0, std::fabs(t1[i])));
  }
  run(7);    // and it acts from there on, at the impulses of every k too
  EXPECT_TRUE(std::isfinite(equal("ebond")));
}

INSTANTIATE_TEST_SUITE_P(EveryK, NewBondTest, ::testing::Values("euler", "euler every 3"));

TEST_F(BeamTest, LocalAndPerAtomOutputs)
{
  commands(vibrating_sheet("on off",
                           "compute bl all bond/local engpot force b1 b2 b3 b4 b5 b6\n"
                           "compute pe all pe/atom bond\n"
                           "compute sum_atom all reduce sum c_pe\n"
                           "thermo_style custom step ebond c_sum_atom\nthermo_modify norm no\n"));
  run(300);
  const double ebond = equal("ebond");
  ASSERT_GT(ebond, 0.0);
  EXPECT_LT(rel_diff(equal("c_sum_atom"), ebond), 1e-12);
  // every bond is listed once: 4x4 triangular patch has 33 bonds
  auto *bl =
      static_cast<double **>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  const int nrows =
      *static_cast<int *>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
  EXPECT_EQ(nrows, 33);
  // the extra outputs are the deformation measures: the energy they imply is the bond energy
  // when stretch/twist/bending are combined with the section stiffnesses (spot-check: some nonzero)
  double any_stretch = 0.0, any_bend = 0.0;
  for (int i = 0; i < nrows; i++) {
    any_stretch = std::max(any_stretch, std::fabs(bl[i][2]));
    any_bend = std::max({any_bend, std::fabs(bl[i][4]), std::fabs(bl[i][6])});
  }
  EXPECT_GT(any_stretch, 0.0);
  EXPECT_GT(any_bend, 0.0);
}

TEST_F(BeamTest, PerAtomStressSumsToVirial)
{
  commands(vibrating_sheet("on off",
                           "compute s all stress/atom NULL bond\n"
                           "compute ssum all reduce sum c_s[1] c_s[2] c_s[3] c_s[4]\n"
                           "compute pv all pressure NULL bond\n"
                           "thermo_style custom step c_pv c_pv[1] c_pv[4] c_ssum[1]\n"
                           "thermo_modify norm no\n"));
  run(300);
  const double volume = equal("vol");
  // sum of per-atom stresses = - (bond virial) = - P_bond V, component by component
  EXPECT_GT(std::fabs(equal("c_pv[1]")), 0.0);
  EXPECT_LT(rel_diff(-equal("c_ssum[1]") / volume, equal("c_pv[1]")), 1e-10);
  EXPECT_LT(rel_diff(-equal("c_ssum[4]") / volume, equal("c_pv[4]")), 1e-10);
  EXPECT_LT(rel_diff(-(equal("c_ssum[1]") + equal("c_ssum[2]") + equal("c_ssum[3]")) / (3 * volume),
                     equal("c_pv")),
            1e-10);
}

TEST_F(BeamTest, SingleBondMeasuresAndEnergy)
{
  // one bond stretched by s along x: energy 1/2 EA/L0 s^2, measure b1 = s, others 0
  const double s = 1e-3;
  commands(beam_box(-3, 3) + beam_chain(1, 1.0) + beam_style("euler") +
           "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
           "compute bl all bond/local engpot force b1 b2 b3 b4 b5 b6\n"
           "thermo_style custom step ebond\nthermo_modify norm no\n"
           "run 0\n"
           "group end id 2\n"
           "displace_atoms end move " +
           std::to_string(s) + " 0 0\n");
  run(0);
  const double expected = 0.5 * kE * kArea * s * s;
  EXPECT_LT(rel_diff(equal("ebond"), expected), 1e-8);
  auto *bl =
      static_cast<double **>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  EXPECT_LT(rel_diff(bl[0][0], expected), 1e-8);
  EXPECT_LT(rel_diff(bl[0][1], -kE * kArea * s), 1e-8);    // tension: LAMMPS sign < 0
  EXPECT_LT(rel_diff(bl[0][2], s), 1e-8);
  for (int k = 3; k < 8; k++) EXPECT_LT(std::fabs(bl[0][k]), 1e-12);
}

// ---------------------------------------------------------------- large rotations

namespace {

constexpr double kPi = 3.14159265358979323846;

// The beam the issue measured the sine measures on: E = 1e4, nu = 0.3, w = 0.8, h = 0.4.
constexpr double kE1 = 1.0e4, kNu1 = 0.3, kW1 = 0.8, kH1 = 0.4;

}    // namespace

// One beam, both positions held, end 2 turned by 1..170 degrees about the chord (x) and
// each section axis (y: thickness h bending, z: width w bending): the energy rises
// monotonically, the moment about the axis restores at every angle, and below 5 degrees
// both match the linear beam (GJ/L0, 4 EI/L0) within 2 % -- with the sine measures of
// earlier versions the moment peaked at 45 degrees and reversed past 90.
TEST_F(BeamTest, EndRotatedToOneSeventyDegreesIsMonotoneAndRestoring)
{
  const double G = kE1 / (2.0 * (1.0 + kNu1));
  const double J = kW1 * kH1 * kH1 * kH1 *
      (1.0 / 3.0 - 0.21 * (kH1 / kW1) * (1.0 - std::pow(kH1 / kW1, 4) / 12.0));
  const double stiff[3] = {G * J, 4.0 * kE1 * kW1 * std::pow(kH1, 3) / 12.0,
                           4.0 * kE1 * kH1 * std::pow(kW1, 3) / 12.0};
  const char *axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int axis = 0; axis < 3; axis++) {
    reopen();
    commands(beam_box(-3, 3) + beam_chain(1, 1.0) + "bond_style membrane/beam\nbond_coeff 1 " +
             std::to_string(kE1) + " " + std::to_string(kNu1) + " " + std::to_string(kW1) + " " +
             std::to_string(kH1) +
             "\nset type 1 diameter 1.0\nset type 1 mass 1.0\n"
             "thermo_style custom step ebond\nthermo_modify norm no\nrun 0\n");
    double last = 0.0;
    for (int deg = 1; deg <= 170; deg++) {
      command("set atom 2 quat " + std::string(axes[axis]) + " " + std::to_string(deg));
      run(0);
      const double e = equal("ebond");
      const double moment = gather("torque", 3)[3 + axis];
      const double a = deg * kPi / 180.0;
      EXPECT_GT(e, last) << "axis " << axis << " at " << deg << " degrees";
      EXPECT_LT(moment, 0.0) << "axis " << axis << " at " << deg << " degrees";
      if (deg <= 5) {
        EXPECT_LT(rel_diff(e, 0.5 * stiff[axis] * a * a), 0.02) << "axis " << axis;
        EXPECT_LT(rel_diff(-moment, stiff[axis] * a), 0.02) << "axis " << axis;
      }
      last = e;
    }
  }
}

// A W = 8 patch of the paper's sheet (E = 5e3, nu = 1/3, w = h = 1) folded along one lattice
// row, positions held and orientations relaxed (damped rotations, forces zeroed): the fold
// energy rises monotonically with the fold angle up to 150 degrees (the sine measures gave
// it a maximum near 110 degrees, a negative fold stiffness beyond).
TEST_F(BeamTest, FoldOfALatticeRowIsMonotoneToOneFiftyDegrees)
{
  const double dy = std::sqrt(3.0) / 2.0, y_fold = 3.0 * dy - 3.0;    // row 3 of beam_sheet
  double last = 0.0;
  for (int fold = 10; fold <= 150; fold += 10) {
    reopen();
    commands(beam_box(-9, 9) + beam_sheet(8, 7, 1.0, -3.0) +
             "bond_style membrane/beam\nbond_coeff 1 5.0e3 0.333333333333333 1.0 1.0\n"
             "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
             "thermo_style custom step ebond\nthermo_modify norm no\nrun 0\n"
             "region upper block INF INF " +
             std::to_string(y_fold + 0.1) +
             " INF INF INF\n"
             "group upper region upper\n"
             "displace_atoms upper rotate 0 " +
             std::to_string(y_fold) + " 0 1 0 0 " + std::to_string(fold) +
             "\n"
             "fix nve all nve/bpm/sphere\n"
             "fix hold all setforce 0 0 0\n"
             "fix damp all membrane/damping 0 30\n"
             "timestep 1e-3\n");
    run(4000);
    const double e = equal("ebond");
    const auto t = gather("torque", 3);
    double tmax = 0.0;
    for (double v : t) tmax = std::max(tmax, std::fabs(v));
    // relaxed: the torques are round-off of the elastic moments (~1e4 x 1 rad)
    EXPECT_LT(tmax, 1e-6) << "fold " << fold;
    EXPECT_GT(e, last) << "fold " << fold << " degrees";
    last = e;
  }
}

// fix adapt on the beam's E (Bond::reinit -> init_style rebuilds the sections): doubling E
// doubles every stiffness, so the energy of a deformed state doubles.
TEST_F(BeamTest, FixAdaptChangesTheModulus)
{
  commands(vibrating_sheet("on off"));
  run(200);
  const double e1 = equal("ebond");
  ASSERT_GT(e1, 0.0);
  commands("variable E2 equal " + std::to_string(2.0 * kE) +
           "\n"
           "fix adapt all adapt 1 bond membrane/beam E 1 v_E2 reset no\n");
  run(0);
  EXPECT_LT(rel_diff(equal("ebond"), 2.0 * e1), 1e-12);
}

// ---------------------------------------------------------------- tethers

// bond_coeff ... tether Lmax: the tethered axial law of (B5) through LAMMPS, the stretched
// state through a restart, its data-file line and extract("Lmax") (the errors when a bond
// reaches Lmax or Lmax <= L0: tests/reliability/test_bad_input.py).
TEST_F(BeamTest, TetherEnergyRestartAndDataFile)
{
  const double Lmax = 1.5, s = 0.3, R = Lmax - 1.0;
  const std::string chain = beam_box(-3, 3) + beam_chain(1, 1.0) +
      "bond_style membrane/beam\nbond_coeff 1 " + std::to_string(kE) + " " + std::to_string(kNu) +
      " " + std::to_string(kW) + " " + std::to_string(kH) + " tether " + std::to_string(Lmax) +
      "\nset type 1 diameter 1.0\nset type 1 mass 1.0\n"
      "thermo_style custom step ebond\nthermo_modify norm no\nrun 0\ngroup end id 2\n";
  commands(chain + "displace_atoms end move " + std::to_string(s) + " 0 0\n");
  run(0);
  const double EA = kE * kArea;
  const double g = 1.0 / (1.0 - s * s / (R * R));
  EXPECT_LT(rel_diff(equal("ebond"), 0.5 * EA * s * s * g), 1e-12);
  // the tensile force on atom 1: EA s/(1 - s^2/R^2)^2 along +x
  EXPECT_LT(rel_diff(gather("f", 3)[0], EA * s * g * g), 1e-12);

  // restart: the tether and the stretched state come back, with the same energy
  const double e_tethered = equal("ebond");
  const std::string restart = ::testing::TempDir() + "membrane_beam_tether.restart";
  command("write_restart " + restart);
  reopen();
  commands("read_restart " + restart +
           "\ncomm_modify vel yes\nthermo_style custom step ebond\nthermo_modify norm no\n");
  run(0);
  EXPECT_LT(rel_diff(equal("ebond"), e_tethered), 1e-14);

  const std::string data = ::testing::TempDir() + "membrane_beam_tether.data";
  command("write_data " + data);
  EXPECT_NE(file_text(data).find(" tether 1.5"), std::string::npos);
  reopen();
  commands("atom_style bpm/sphere\nbond_style membrane/beam\nread_data " + data +
           "\ncomm_modify vel yes\n");
  int dim = 0;
  auto *tether = static_cast<double *>(lmp->force->bond->extract("Lmax", dim));
  ASSERT_NE(tether, nullptr);
  EXPECT_EQ(tether[1], Lmax);
}

// ---------------------------------------------------------------- strain reports

// compute membrane/strain against the beams' own numbers (bond/local b7 = strain, dist):
// max, mean, fraction above the threshold and the count longer than sqrt(3) d; single()'s
// strain extra equals (L - L0)/L0 (newton on and off: tests/reference/compute_membrane_strain.yaml).
TEST_F(BeamTest, StrainComputeMatchesTheBondList)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.45, 0.45);
  std::string moves, groups;
  for (int id = 1; id <= 16; id++) {
    groups += "group g" + std::to_string(id) + " id " + std::to_string(id) + "\n";
    moves += "displace_atoms g" + std::to_string(id) + " move " + std::to_string(u(rng)) + " " +
        std::to_string(u(rng)) + " " + std::to_string(u(rng)) + "\n";
  }
  commands(beam_box(-8, 8) + beam_sheet(4, 4, 1.0, -1.5) + beam_style("euler") +
           "set type 1 diameter 1.0\nset type 1 mass 1.0\n" + groups +
           "thermo_style custom step ebond\nthermo_modify norm no\nrun 0\n" + moves +
           "change_box all x scale 1.5 y scale 1.5 remap\n"
           "compute st all membrane/strain threshold 0.6\n"
           "compute bl all bond/local dist b7\n"
           "thermo_style custom step ebond c_st[1] c_st[2] c_st[3] c_st[4]\n");
  run(0);
  auto **bl =
      static_cast<double **>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  const int n =
      *static_cast<int *>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
  ASSERT_EQ(n, 33);
  double mx = -1e300, sum = 0.0;
  int above = 0, longer = 0;
  for (int i = 0; i < n; i++) {
    const double dist = bl[i][0], strain = bl[i][1];
    // rest lengths are 1 (lattice spacing) to round-off
    EXPECT_NEAR(strain, dist - 1.0, 1e-5);
    mx = std::max(mx, strain);
    sum += strain;
    above += strain > 0.6;
    longer += dist > std::sqrt(3.0);
  }
  ASSERT_GT(above, 0);
  ASSERT_LT(above, n);
  ASSERT_GT(longer, 0);
  EXPECT_NEAR(equal("c_st[1]"), mx, 1e-12);
  EXPECT_NEAR(equal("c_st[2]"), sum / n, 1e-12);
  EXPECT_NEAR(equal("c_st[3]"), static_cast<double>(above) / n, 1e-12);
  EXPECT_EQ(equal("c_st[4]"), longer);
}

// The twist's winding is kept per bond (fix BOND_HISTORY) from step to step and through a
// restart: one end of a beam turned about the chord in 5 degree steps to 340 degrees stores
// GJ/(2 L0) phi^2 of the whole angle; read back from a restart file written at 300 degrees,
// the next evaluation still sees 300 degrees, not the principal value -60.
TEST_F(BeamTest, TwistWindingSurvivesStepsAndRestarts)
{
  const double nu = std::stod(std::to_string(kNu));    // as coeff_line() passes it
  const double G = kE / (2.0 * (1.0 + nu));
  const std::string deck = beam_box(-3, 3) + beam_chain(1, 1.0) + beam_style("euler") +
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
      "thermo_style custom step ebond\nthermo_modify norm no\nrun 0\n";
  const std::string restart = ::testing::TempDir() + "membrane_beam_twist.restart";
  commands(deck);
  double last = 0.0;
  for (int deg = 5; deg <= 340; deg += 5) {
    command("set atom 2 quat 1 0 0 " + std::to_string(deg));
    run(0);
    const double a = deg * kPi / 180.0;
    EXPECT_LT(rel_diff(equal("ebond"), 0.5 * G * kJ * a * a), 1e-9) << deg << " degrees";
    EXPECT_GT(equal("ebond"), last) << deg;
    last = equal("ebond");
    if (deg == 300) command("write_restart " + restart);
  }
  reopen();
  commands("read_restart " + restart +
           "\ncomm_modify vel yes\nthermo_style custom step ebond\nthermo_modify norm no\n");
  run(0);
  const double a300 = 300.0 * kPi / 180.0;
  EXPECT_LT(rel_diff(equal("ebond"), 0.5 * G * kJ * a300 * a300), 1e-9);
}
