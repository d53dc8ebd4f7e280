// SPDX-License-Identifier: GPL-2.0-only
// pair_style membrane/contact: closed forms, stock pair granular, energy derivatives,
// compute pair/local and pe/atom, special bonds, the overlap guard (newton on/off, restart,
// data file, single(), extract(): tests/reference; error messages: tests/reliability).
#include "lammps_fixture.h"

#include "force.h"
#include "library.h"
#include "pair.h"

#include "membrane_contact_kernel.h"
#include "membrane_test_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using membrane_test::LammpsTest;
using membrane_test::rel_diff;

namespace {

constexpr double kY = 1.0e4;                // hooke stiffness
constexpr double kEstar = 3.0e3;            // hertz E*
constexpr double kNu = 0.3;                 // Poisson ratio for granular hertz/material
constexpr double kClosedFormTol = 1e-12;    // issue: closed forms to 1e-12 relative
constexpr double kOverlaps[] = {1e-4, 1e-3, 0.02, 0.15};
constexpr double kRadiiPairs[][2] = {{0.5, 0.5}, {0.5, 0.8}, {0.3, 1.1}};
// unit direction of the line of centres, not along an axis
constexpr double kDir[3] = {1.0 / 3.0, 2.0 / 3.0, -2.0 / 3.0};

std::string num(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

struct Law {
  const char *name;
  double coeff;
};
constexpr Law kLaws[] = {{"hooke", kY}, {"hertz", kEstar}};

// Closed forms of the issue, written out independently of the kernel.
double closed_force(const Law &law, double ri, double rj, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (std::string(law.name) == "hooke") return law.coeff * delta;
  const double rstar = ri * rj / (ri + rj);
  return 4.0 / 3.0 * law.coeff * std::sqrt(rstar) * std::pow(delta, 1.5);
}

double closed_energy(const Law &law, double ri, double rj, double delta)
{
  if (delta <= 0.0) return 0.0;
  if (std::string(law.name) == "hooke") return 0.5 * law.coeff * delta * delta;
  const double rstar = ri * rj / (ri + rj);
  return 8.0 / 15.0 * law.coeff * std::sqrt(rstar) * std::pow(delta, 2.5);
}

std::string box_deck(const std::string &atom_style = "sphere", int ntypes = 1,
                     const std::string &boundary = "f f f", double half = 10.0)
{
  return "units lj\n"
         "atom_style " +
      atom_style + "\nboundary " + boundary + "\nregion box block " + num(-half) + " " + num(half) +
      " " + num(-half) + " " + num(half) + " " + num(-half) + " " + num(half) + "\ncreate_box " +
      std::to_string(ntypes) + " box\n";
}

// Two spheres of radii ri, rj whose centres are ri + rj - delta apart along kDir.
std::string two_spheres(double ri, double rj, double delta)
{
  const double r = ri + rj - delta;
  return box_deck() + "create_atoms 1 single 0 0 0\n" + "create_atoms 1 single " +
      num(r * kDir[0]) + " " + num(r * kDir[1]) + " " + num(r * kDir[2]) + "\n" +
      "set atom 1 diameter " + num(2 * ri) + "\nset atom 2 diameter " + num(2 * rj) + "\n";
}

const std::string kEnergyComputes = "compute epair all pair membrane/contact\n"
                                    "thermo_style custom step pe c_epair\n";

double distance(const std::vector<double> &x, int a, int b)
{
  const double dx = x[3 * a] - x[3 * b], dy = x[3 * a + 1] - x[3 * b + 1],
               dz = x[3 * a + 2] - x[3 * b + 2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// A dense random packing in a periodic box of side `side`: two types, radii spread
// over [rmin, rmax] (type 2 the larger ones), positions uniform.
std::string random_packing(int n, double side, double rmin, double rmax, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> pos(0.0, side), frac(0.0, 1.0);
  std::string deck = "units lj\natom_style sphere\nboundary p p p\nregion box block 0 " +
      num(side) + " 0 " + num(side) + " 0 " + num(side) + "\ncreate_box 2 box\n";
  std::string sets;
  for (int i = 1; i <= n; i++) {
    const int type = i % 3 == 0 ? 2 : 1;
    const double r = type == 2 ? rmin + (rmax - rmin) * (0.5 + 0.5 * frac(gen))
                               : rmin + (rmax - rmin) * 0.5 * frac(gen);
    deck += "create_atoms " + std::to_string(type) + " single " + num(pos(gen)) + " " +
        num(pos(gen)) + " " + num(pos(gen)) + "\n";
    sets += "set atom " + std::to_string(i) + " diameter " + num(2 * r) + "\n";
  }
  return deck + sets;
}

const std::string kMixedCoeffs = "pair_style membrane/contact check/overlap no\n"
                                 "pair_coeff 1 1 hooke " +
    num(kY) + "\npair_coeff 2 2 hertz " + num(kEstar) + "\npair_coeff 1 2 hertz " +
    num(0.5 * kEstar) + "\n";

// law of a type pair in kMixedCoeffs
Law mixed_law(int ti, int tj)
{
  if (ti == 1 && tj == 1) return {"hooke", kY};
  if (ti == 2 && tj == 2) return {"hertz", kEstar};
  return {"hertz", 0.5 * kEstar};
}

struct Contact {
  double dist, energy, force;
};

// Every contact of a periodic configuration by brute force over all pairs (minimum image).
std::vector<Contact> brute_force_contacts(const std::vector<double> &x,
                                          const std::vector<double> &rad,
                                          const std::vector<int> &type, double side)
{
  std::vector<Contact> out;
  const int n = static_cast<int>(rad.size());
  for (int a = 0; a < n; a++)
    for (int b = a + 1; b < n; b++) {
      double rsq = 0.0;
      for (int k = 0; k < 3; k++) {
        double d = x[3 * a + k] - x[3 * b + k];
        d -= side * std::round(d / side);
        rsq += d * d;
      }
      const double r = std::sqrt(rsq), delta = rad[a] + rad[b] - r;
      if (delta <= 0.0) continue;
      const Law law = mixed_law(std::min(type[a], type[b]), std::max(type[a], type[b]));
      out.push_back(
          {r, closed_energy(law, rad[a], rad[b], delta), closed_force(law, rad[a], rad[b], delta)});
    }
  return out;
}

constexpr int kPackN = 400;
constexpr double kPackSide = 7.0;    // phi ~ 0.5 with the radii below: many contacts
constexpr double kPackRmin = 0.3;
constexpr double kPackRmax = 0.9;
constexpr unsigned kPackSeed = 20250204;

}    // namespace

/* ---------------------------------------------------------------------- */

TEST_F(LammpsTest, ContactTwoSpheresMatchClosedForms)
{
  for (const auto &law : kLaws)
    for (const auto &radii : kRadiiPairs)
      for (const double delta0 : kOverlaps) {
        const double ri = radii[0], rj = radii[1];
        reopen();
        commands(two_spheres(ri, rj, delta0) + "pair_style membrane/contact\n" + "pair_coeff 1 1 " +
                 law.name + " " + num(law.coeff) + "\n" + kEnergyComputes);
        run(0);
        const auto x = gather("x", 3);
        const auto f = gather("f", 3);
        const auto t = gather("torque", 3);
        const double r = distance(x, 0, 1);
        const double delta = ri + rj - r;    // from the positions LAMMPS holds
        ASSERT_GT(delta, 0.0);
        const double fmag = closed_force(law, ri, rj, delta);
        const std::string what =
            std::string(law.name) + " ri=" + num(ri) + " rj=" + num(rj) + " delta=" + num(delta);
        EXPECT_LT(rel_diff(equal("c_epair"), closed_energy(law, ri, rj, delta)), kClosedFormTol)
            << what;
        for (int k = 0; k < 3; k++) {
          // repulsive: atom 1 (at the origin) is pushed along -(x2 - x1)/r
          const double n = (x[3 + k] - x[k]) / r;
          EXPECT_LT(rel_diff(f[k], -fmag * n), kClosedFormTol) << what << " k=" << k;
          EXPECT_EQ(f[3 + k], -f[k]) << what;    // equal and opposite
          EXPECT_EQ(t[k], 0.0);
          EXPECT_EQ(t[3 + k], 0.0);
        }
      }
}

TEST_F(LammpsTest, ContactZeroWithoutOverlap)
{
  for (const auto &law : kLaws)
    for (const double gap : {0.0, 1e-9, 0.01, 0.2}) {    // exact touch and separated
      reopen();
      commands(two_spheres(0.5, 0.7, -gap) + "pair_style membrane/contact\n" + "pair_coeff 1 1 " +
               law.name + " " + num(law.coeff) + "\n" + kEnergyComputes);
      run(0);
      const auto f = gather("f", 3);
      for (int k = 0; k < 6; k++) EXPECT_EQ(f[k], 0.0) << law.name << " gap " << gap;
      EXPECT_EQ(equal("c_epair"), 0.0);
    }
}

TEST_F(LammpsTest, ContactMatchesStockPairGranular)
{
  // mapping: hooke Y <-> granular hooke k = Y; hertz E* <-> granular hertz k = 4/3 E*
  // and hertz/material E = 2 (1 - nu^2) E* (one material); zero damping and friction.
  const std::string tangential = " tangential linear_nohistory 0.0 0.0 damping viscoelastic\n";
  struct Mapping {
    Law law;
    std::string granular;
  };
  const Mapping mappings[] = {
      {{"hooke", kY}, "hooke " + num(membrane_test::granular_hooke_k(kY)) + " 0.0"},
      {{"hertz", kEstar}, "hertz " + num(membrane_test::granular_hertz_k(kEstar)) + " 0.0"},
      {{"hertz", kEstar},
       "hertz/material " + num(membrane_test::granular_hertz_material_E(kEstar, kNu)) + " 0.0 " +
           num(kNu)},
  };
  for (const auto &m : mappings)
    for (const auto &radii : kRadiiPairs)
      for (const double delta : kOverlaps) {
        const std::string what =
            m.granular + " ri=" + num(radii[0]) + " rj=" + num(radii[1]) + " delta=" + num(delta);
        reopen();
        commands(two_spheres(radii[0], radii[1], delta) + "pair_style membrane/contact\n" +
                 "pair_coeff 1 1 " + m.law.name + " " + num(m.law.coeff) + "\n");
        run(0);
        const auto ours = gather("f", 3);
        reopen();
        commands(two_spheres(radii[0], radii[1], delta) +
                 "comm_modify vel yes\npair_style granular\npair_coeff * * " + m.granular +
                 tangential);
        run(0);
        const auto stock = gather("f", 3);
        ASSERT_NE(stock[0], 0.0) << what;
        for (int k = 0; k < 6; k++)
          EXPECT_LT(rel_diff(ours[k], stock[k]), kClosedFormTol) << what << " k=" << k;
      }
}

TEST_F(LammpsTest, ContactForcesAreEnergyGradient)
{
  // a small cluster of overlapping spheres of three radii, both laws, mixed pairs
  constexpr double kH = 1e-6;
  constexpr double kFdTol = 1e-6;    // central differences, O(h^2) + round-off E eps / h
  const std::string deck = box_deck("sphere", 2) +
      "create_atoms 1 single 0 0 0\n"
      "create_atoms 2 single 0.95 0.1 0.05\n"
      "create_atoms 1 single 0.3 0.8 -0.2\n"
      "create_atoms 2 single 0.6 0.5 0.9\n"
      "set atom 1 diameter 1.0\nset atom 2 diameter 1.3\n"
      "set atom 3 diameter 0.8\nset atom 4 diameter 1.6\n" +
      kMixedCoeffs + kEnergyComputes;
  commands(deck);
  run(0);
  const auto f = gather("f", 3);
  const auto x = gather("x", 3);
  ASSERT_GT(equal("c_epair"), 0.0);
  for (int i = 0; i < 4; i++)
    for (int k = 0; k < 3; k++) {
      double e[2];
      const std::string set = "set atom " + std::to_string(i + 1) + " " + "xyz"[k] + " ";
      for (int s = 0; s < 2; s++) {
        command(set + num(x[3 * i + k] + (s == 0 ? kH : -kH)));
        run(0);
        e[s] = equal("c_epair");
      }
      command(set + num(x[3 * i + k]));
      const double fd = -(e[0] - e[1]) / (2 * kH);
      ASSERT_GT(std::fabs(f[3 * i + k]), 1.0) << "atom " << i + 1 << " dim " << k;
      EXPECT_LT(rel_diff(fd, f[3 * i + k]), kFdTol)
          << "atom " << i + 1 << " dim " << k << ": fd " << fd << " f " << f[3 * i + k];
    }
}

TEST_F(LammpsTest, ContactDensePackingMatchesBruteForce)
{
  // newton on/off, restart and data files of the style: tests/reference/pair_membrane_contact.yaml
  commands(random_packing(kPackN, kPackSide, kPackRmin, kPackRmax, kPackSeed) + kMixedCoeffs +
           kEnergyComputes);
  run(0);
  const auto f = gather("f", 3);
  const double e = equal("c_epair");
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < kPackN; i++)
    for (int k = 0; k < 3; k++) sum[k] += f[3 * i + k];
  for (int k = 0; k < 3; k++) EXPECT_NEAR(sum[k], 0.0, 1e-9 * kY);
  const auto x = gather("x", 3);
  const auto rad = gather("radius", 1);
  std::vector<int> type(kPackN);
  lammps_gather_atoms(lmp, "type", 0, 1, type.data());
  const auto contacts = brute_force_contacts(x, rad, type, kPackSide);
  double ebf = 0.0;
  for (const auto &c : contacts) ebf += c.energy;
  ASSERT_GT(contacts.size(), static_cast<size_t>(kPackN));    // dense: > 2 per atom
  EXPECT_LT(rel_diff(e, ebf), 1e-12);                         // no contact missed
}

TEST_F(LammpsTest, ContactPairLocalListsEveryContactOnce)
{
  commands(random_packing(kPackN, kPackSide, kPackRmin, kPackRmax, kPackSeed) + kMixedCoeffs +
           kEnergyComputes + "compute pl all pair/local dist eng force cutoff radius\n");
  run(0);
  const auto x = gather("x", 3);
  const auto rad = gather("radius", 1);
  std::vector<int> type(kPackN);
  lammps_gather_atoms(lmp, "type", 0, 1, type.data());
  auto expected = brute_force_contacts(x, rad, type, kPackSide);

  auto *rows =
      static_cast<int *>(lammps_extract_compute(lmp, "pl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
  auto **data =
      static_cast<double **>(lammps_extract_compute(lmp, "pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  ASSERT_NE(rows, nullptr);
  ASSERT_EQ(static_cast<size_t>(*rows), expected.size());
  std::vector<Contact> listed;
  double esum = 0.0;
  for (int m = 0; m < *rows; m++) {
    listed.push_back({data[m][0], data[m][1], data[m][2]});
    esum += data[m][1];
  }
  auto by_dist = [](const Contact &a, const Contact &b) {
    return a.dist < b.dist;
  };
  std::sort(listed.begin(), listed.end(), by_dist);
  std::sort(expected.begin(), expected.end(), by_dist);
  for (size_t m = 0; m < listed.size(); m++) {
    EXPECT_LT(rel_diff(listed[m].dist, expected[m].dist), 1e-14) << m;
    EXPECT_LT(rel_diff(listed[m].energy, expected[m].energy), 1e-10) << m;
    EXPECT_LT(rel_diff(listed[m].force, expected[m].force), 1e-10) << m;
  }
  EXPECT_LT(rel_diff(esum, equal("c_epair")), 1e-12);
}

TEST_F(LammpsTest, ContactPerAtomEnergyAndVirialSumToGlobal)
{
  for (const std::string newton : {"on", "off"}) {
    reopen();
    commands("newton " + newton + "\n" +
             random_packing(kPackN, kPackSide, kPackRmin, kPackRmax, kPackSeed) + kMixedCoeffs +
             kEnergyComputes +
             "compute pea all pe/atom pair\n"
             "compute sa all stress/atom NULL pair\n"
             "compute pr all pressure NULL pair\n"
             "compute sums all reduce sum c_pea c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]\n"
             "thermo_style custom step c_epair c_sums[*] c_pr[*]\n");
    run(0);
    const double e = equal("c_epair");
    ASSERT_GT(e, 0.0);
    EXPECT_LT(rel_diff(equal("c_sums[1]"), e), 1e-12) << newton;
    const double volume = kPackSide * kPackSide * kPackSide;
    for (int k = 1; k <= 6; k++) {
      // sum of per-atom stress*volume = -(global pair virial) = -P_k V
      const double p = equal("c_pr[" + std::to_string(k) + "]");
      EXPECT_LT(rel_diff(-equal("c_sums[" + std::to_string(k + 1) + "]") / volume, p), 1e-10)
          << newton << " component " << k;
    }
  }
}

TEST_F(LammpsTest, ContactSpecialBondsScaleOrExclude)
{
  constexpr double kRi = 0.5, kRj = 0.6, kDelta = 0.05;
  const double r = kRi + kRj - kDelta;
  const Law law{"hooke", kY};
  for (const double factor : {0.0, 0.25, 1.0}) {
    reopen();
    commands("units lj\natom_style bpm/sphere\nboundary f f f\n"
             "region box block -5 5 -5 5 -5 5\n"
             "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1\n"
             "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " +
             num(r) +
             " 0 0\n"
             "set atom 1 diameter " +
             num(2 * kRi) + "\nset atom 2 diameter " + num(2 * kRj) +
             "\n"
             "bond_style zero\nbond_coeff 1\n"
             "create_bonds single/bond 1 1 2\n"
             "special_bonds lj " +
             num(factor) + " 1.0 1.0\n" + "pair_style membrane/contact\npair_coeff 1 1 hooke " +
             num(kY) + "\n" + kEnergyComputes);
    run(0);
    const auto f = gather("f", 3);
    const double delta = kRi + kRj - distance(gather("x", 3), 0, 1);
    if (factor == 0.0) {
      EXPECT_EQ(f[0], 0.0);
      EXPECT_EQ(equal("c_epair"), 0.0);
    } else {
      EXPECT_LT(rel_diff(f[0], -factor * closed_force(law, kRi, kRj, delta)), kClosedFormTol);
      EXPECT_LT(rel_diff(equal("c_epair"), factor * closed_energy(law, kRi, kRj, delta)),
                kClosedFormTol);
    }
  }
}

// Legal coefficients that a check could wrongly reject: a zero stiffness, a mixed pair set by
// hand (the error messages of pair_coeff are in tests/reliability/test_bad_input.py).
TEST_F(LammpsTest, ContactZeroStiffnessAndMixedPairsAreAccepted)
{
  commands(two_spheres(0.5, 0.5, 0.01) + "pair_style membrane/contact\n");
  EXPECT_EQ(error_of("pair_coeff 1 1 hooke 0.0\nrun 0"), "");
  reopen();
  commands(box_deck("sphere", 2) +
           "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.9 0 0\n"
           "pair_style membrane/contact\npair_coeff 1 1 hooke 1.0\npair_coeff 2 2 hertz 1.0\n");
  EXPECT_EQ(error_of("pair_coeff 1 2 hooke 1.0\nrun 0"), "");
}

// ---------------------------------------------------------------- instability guards

namespace {

// Two unit spheres approaching head-on at speed v each.
std::string colliding_pair(double v, double dt, const std::string &style_args = "")
{
  return "units lj\natom_style sphere\natom_modify map array\nboundary f f f\n"
         "region box block -5 5 -5 5 -5 5\ncreate_box 1 box\n"
         "create_atoms 1 single -0.6 0 0\ncreate_atoms 1 single 0.6 0 0\n"
         "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
         "pair_style membrane/contact " +
      style_args +
      "\npair_coeff 1 1 hooke 1.0e7\n"
      "velocity all set 0 0 0\n"
      "group left id 1\ngroup right id 2\n"
      "velocity left set " +
      std::to_string(v) +
      " 0 0\n"
      "velocity right set " +
      std::to_string(-v) +
      " 0 0\n"
      "fix nve all nve/sphere\n"
      "timestep " +
      std::to_string(dt) + "\n";
}

}    // namespace

TEST_F(LammpsTest, ContactOverlapGuardCanBeSwitchedOff)
{
  commands(colliding_pair(3000.0, 1e-4, "check/overlap no"));
  EXPECT_EQ(error_of("run 20"), "");
}

TEST_F(LammpsTest, ContactGentleCollisionPassesTheGuard)
{
  // the same collision at a speed the contact resolves: it bounces back
  commands(colliding_pair(1.0, 1e-4));
  EXPECT_EQ(error_of("run 4000"), "");
  const auto v = gather("v", 3);
  EXPECT_LT(v[0], 0.0);    // atom 1 came in along +x and bounced back
  EXPECT_GT(v[3], 0.0);
}
