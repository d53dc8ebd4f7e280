// SPDX-License-Identifier: GPL-2.0-only
// compute membrane/bending through LAMMPS: flat sheet, a fold along a lattice line against
// the closed form of Eq. (1), per-atom p, the threshold fraction, rigid motion, group atoms,
// restart keeping the reference pairs of a fold
// (newton on/off, restart, data file: tests/reference; error messages: tests/reliability).
#include "beam_decks.h"
#include "lammps_fixture.h"

#include "lammps.h"
#include "library.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

using membrane_test::LammpsTest;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;    // positions are exact doubles of the create_atoms text
constexpr int kNx = 12, kNy = 9, kFoldRow = 4;
constexpr double kA = 1.0;
const double kDy = std::sqrt(3.0) / 2.0 * kA;

std::string sheet_deck()
{
  return membrane_test::beam_box(-5.0, 20.0) + membrane_test::beam_sheet(kNx, kNy, kA, 0.0) +
      "bond_style zero\nbond_coeff *\n"
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n";
}

// lattice site (i, j) of beam_sheet: x = (i + (j % 2) / 2) a, y = j dy; ID = j nx + i + 1
struct Site {
  double x, y;
};
Site site(int i, int j)
{
  return {(i + 0.5 * (j % 2)) * kA, j * std::stod(std::to_string(kDy))};
}

// number of lattice directions (0..3) through (i, j) with a neighbour on both sides,
// from the lattice itself (independent of the kernel's pairing)
int pairs_of(int i, int j)
{
  std::set<std::pair<int, int>> sites;
  for (int jj = 0; jj < kNy; jj++)
    for (int ii = 0; ii < kNx; ii++) sites.insert({2 * ii + (jj % 2), jj});    // doubled x
  const int X = 2 * i + (j % 2);
  int n = 0;
  for (const auto &d : {std::pair<int, int>{2, 0}, {1, 1}, {-1, 1}})
    if (sites.count({X + d.first, j + d.second}) && sites.count({X - d.first, j - d.second})) n++;
  return n;
}

// positions of the sheet folded about the row kFoldRow by angle theta (the half y > y0
// turned about the line y = y0)
std::vector<double> folded(double theta)
{
  std::vector<double> x;
  const double y0 = site(0, kFoldRow).y;
  for (int j = 0; j < kNy; j++)
    for (int i = 0; i < kNx; i++) {
      const Site s = site(i, j);
      const double r = s.y - y0;
      if (r > 0.0)
        x.insert(x.end(), {s.x, y0 + r * std::cos(theta), r * std::sin(theta)});
      else
        x.insert(x.end(), {s.x, s.y, 0.0});
    }
  return x;
}

// closed form of p at (i, j) for the fold: on the fold row the pair along the fold gives 1
// and each oblique pair 1/4 + 3/4 cos(theta); elsewhere all bonds of a pair lie in one
// plane and p = 1; a site without a pair reports 1
double fold_p(int i, int j, double theta)
{
  if (j != kFoldRow) return 1.0;
  const int npairs = pairs_of(i, j);
  if (npairs == 0) return 1.0;
  const bool along = i > 0 && i < kNx - 1;    // neighbours on both sides along x
  const int oblique = npairs - (along ? 1 : 0);
  // oblique bond (b_x, b_y) = (a/2, dy): (b_x^2 + b_y^2 cos theta) / (b_x^2 + b_y^2), which is
  // 1/4 + 3/4 cos theta for the exact lattice; dy is the value create_atoms was given
  const double bx = 0.5 * kA, by = site(0, 1).y;
  const double term = (bx * bx + by * by * std::cos(theta)) / (bx * bx + by * by);
  return ((along ? 1.0 : 0.0) + oblique * term) / npairs;
}

class BendingTest : public LammpsTest {
 protected:
  void scatter_x(std::vector<double> x) { lammps_scatter_atoms(lmp, "x", 1, 3, x.data()); }
  std::vector<double> per_atom(const std::string &name)
  {
    std::vector<double> p(natoms());
    lammps_gather(lmp, name.c_str(), 1, 1, p.data());
    return p;
  }
  // per-atom p against the closed form; the global mean and min over the sites of at least
  // min_pairs pairs (sites all: 1, sites interior: 3)
  void expect_fold(const std::string &compute, double theta, int min_pairs = 1)
  {
    const auto p = per_atom("c_" + compute);
    double sum = 0.0, count = 0.0, min = 1.0;
    for (int j = 0; j < kNy; j++)
      for (int i = 0; i < kNx; i++) {
        const double expected = fold_p(i, j, theta);
        EXPECT_NEAR(p[j * kNx + i], expected, kTol) << "site " << i << "," << j;
        if (pairs_of(i, j) >= min_pairs) {
          sum += expected;
          count += 1.0;
          min = std::min(min, expected);
        }
      }
    EXPECT_NEAR(equal("c_" + compute + "[1]"), sum / count, kTol);
    EXPECT_NEAR(equal("c_" + compute + "[2]"), min, kTol);
  }
};

}    // namespace

TEST_F(BendingTest, FlatSheetIsOneEverywhere)
{
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "thermo_style custom step c_b[1] c_b[2] c_b[3]\n");
  run(0);
  EXPECT_NEAR(equal("c_b[1]"), 1.0, kTol);
  EXPECT_NEAR(equal("c_b[2]"), 1.0, kTol);
  EXPECT_EQ(equal("c_b[3]"), 0.0);
  for (double p : per_atom("c_b")) EXPECT_NEAR(p, 1.0, kTol);
}

TEST_F(BendingTest, FoldAlongALatticeLineMatchesClosedForm)
{
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "thermo_style custom step c_b[1] c_b[2] c_b[3]\n");
  run(0);    // pairs from the flat reference
  for (double theta : {0.3, kPi / 2, 100.0 * kPi / 180.0}) {
    scatter_x(folded(theta));
    run(0);
    expect_fold("b", theta);
  }
  // the fold is not trivially 1: interior fold sites at 100 degrees give (1 + cos)/2 of the
  // ideal lattice, up to the 1e-6 rounding of dy in the create_atoms text
  EXPECT_NEAR(per_atom("c_b")[kFoldRow * kNx + 5], 0.5 * (1.0 + std::cos(100.0 * kPi / 180)), 1e-6);
}

TEST_F(BendingTest, SitesInteriorLeavesTheEdgeOutOfTheGlobalValues)
{
  // at 100 degrees the fold row's last site (an edge site, p = 0.120) is the minimum over all
  // sites; over the interior sites the minimum is an interior fold site's 0.413, and the
  // fraction below 0.6 counts the kNx - 2 interior fold sites among the interior ones
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "compute bi all membrane/bending sites interior\n"
           "thermo_style custom step c_b[1] c_b[2] c_b[3] c_bi[1] c_bi[2] c_bi[3]\n");
  run(0);
  const double theta = 100.0 * kPi / 180.0;
  scatter_x(folded(theta));
  run(0);
  expect_fold("b", theta);
  expect_fold("bi", theta, 3);
  EXPECT_LT(equal("c_b[2]"), 0.2);
  EXPECT_GT(equal("c_bi[2]"), 0.4);
  double interior = 0.0;
  for (int j = 0; j < kNy; j++)
    for (int i = 0; i < kNx; i++) interior += pairs_of(i, j) == 3 ? 1.0 : 0.0;
  EXPECT_NEAR(equal("c_bi[3]"), (kNx - 2) / interior, kTol);
  EXPECT_EQ(per_atom("c_b"), per_atom("c_bi"));    // the per-atom p is the same
}

// distance of a position (3 values) to the nearest wall of the cube of side X centred at c,
// from the cube itself: min over the axes of X/2 - |x_k - c_k|
double cube_distance(const double *x, double X, const double *c)
{
  double d = 0.5 * X;
  for (int k = 0; k < 3; k++) d = std::min(d, 0.5 * X - std::fabs(x[k] - c[k]));
  return d;
}

// the closed-form global values of the fold at theta over the sites with a pair whose
// distance to the walls (given for a position) is at least D; `all`: every site with a pair
struct BulkExpected {
  double sum = 0.0, count = 0.0, below = 0.0, min = 1.0, all = 0.0;
};
template <class Distance>
BulkExpected expected_bulk(const std::vector<double> &x, double theta, double D, Distance distance)
{
  BulkExpected e;
  for (int j = 0; j < kNy; j++)
    for (int i = 0; i < kNx; i++) {
      if (pairs_of(i, j) == 0) continue;
      e.all += 1.0;
      if (distance(&x[3 * (j * kNx + i)]) < D) continue;
      const double p = fold_p(i, j, theta);
      e.sum += p;
      e.count += 1.0;
      e.below += p < 0.6 ? 1.0 : 0.0;
      e.min = std::min(e.min, p);
    }
  return e;
}

TEST_F(BendingTest, SitesBulkCountsOnlySitesAwayFromTheWallsAtThisStep)
{
  // the fold at 100 degrees in a cube whose x walls are 1.25 (side 14) and then 0.75 (side
  // 13) beyond the sheet's widest rows: with D = 2 the fold row's end sites (the edge site of
  // p = 0.120 among them) leave the bulk, and with the smaller cube one more; the global
  // values over the bulk against the closed form, the bulk from the cube's own geometry
  const double c[3] = {0.5 * (kNx - 0.5) * kA, site(0, kFoldRow).y, 2.5};
  const double D = 2.0;
  commands(sheet_deck() + "variable X equal 14.0\n" +
           "fix box all membrane/box 1.0e3 size v_X center " + std::to_string(c[0]) + " " +
           std::to_string(c[1]) + " " + std::to_string(c[2]) +
           "\n"
           "compute b all membrane/bending\n"
           "compute bb all membrane/bending sites bulk " +
           std::to_string(D) +
           "\n"
           "thermo_style custom step c_b[1] c_b[2] c_b[4] c_bb[1] c_bb[2] c_bb[3] c_bb[4]\n");
  run(0);
  const double theta = 100.0 * kPi / 180.0;
  const auto x = folded(theta);
  scatter_x(x);
  for (double X : {14.0, 13.0}) {
    command("variable X equal " + std::to_string(X));
    run(0);
    const auto e = expected_bulk(x, theta, D, [&](const double *xi) {
      return cube_distance(xi, X, c);
    });
    EXPECT_NEAR(equal("c_bb[1]"), e.sum / e.count, kTol) << "X " << X;
    EXPECT_NEAR(equal("c_bb[2]"), e.min, kTol) << "X " << X;
    EXPECT_NEAR(equal("c_bb[3]"), e.below / e.count, kTol) << "X " << X;
    EXPECT_EQ(equal("c_bb[4]"), e.count) << "X " << X;
    EXPECT_EQ(equal("c_b[4]"), e.all) << "X " << X;
    // the fold row (x = 0 .. kNx - 1, the cube centred on the odd rows' wider span) has its
    // sites 1 .. kNx - 2 (X 14) or 2 .. kNx - 2 (X 13) at least D from the x walls
    EXPECT_EQ(e.below, X > 13.5 ? kNx - 2 : kNx - 3) << "X " << X;
    EXPECT_GT(equal("c_bb[2]"), 0.4);    // the edge site's 0.120 is in the wall band
    EXPECT_LT(equal("c_b[2]"), 0.2);
  }
  EXPECT_EQ(per_atom("c_b"), per_atom("c_bb"));    // the per-atom p is the same
}

TEST_F(BendingTest, SitesBulkNamesItsBoxAndZeroDistanceIsSitesAll)
{
  // two cubes: the keyword box picks the one whose walls count; D = 0 keeps every site
  // inside, so it gives the values of sites all
  commands(sheet_deck() +
           "fix near all membrane/box 1.0e3 size 13.0 13.0 center 5.75 3.4641 2.5\n"
           "fix far all membrane/box 1.0e3 size 20.0 20.0 center 7.5 7.5 7.5\n"
           "compute b all membrane/bending\n"
           "compute bnear all membrane/bending sites bulk 2.0 box near\n"
           "compute bfar all membrane/bending sites bulk 2.0 box far\n"
           "compute b0 all membrane/bending sites bulk 0.0 box near\n"
           "thermo_style custom step c_b[1] c_b[4] c_bnear[4] c_bfar[4] c_b0[1] c_b0[4]\n");
  run(0);
  scatter_x(folded(100.0 * kPi / 180.0));
  run(0);
  EXPECT_EQ(equal("c_bfar[4]"), equal("c_b[4]"));
  EXPECT_LT(equal("c_bnear[4]"), equal("c_b[4]"));
  EXPECT_EQ(equal("c_b0[4]"), equal("c_b[4]"));
  EXPECT_EQ(equal("c_b0[1]"), equal("c_b[1]"));
}

TEST_F(BendingTest, SitesBulkOfAShellIsTheDistanceToTheSphere)
{
  // shape sphere: a site is in the bulk when R_s - |x - c| >= D; the count against the
  // shell's own geometry (the fold's sites near the equator and the corners leave the bulk)
  const double c[3] = {5.75, 3.4641, 3.5}, Ds = 16.0, D = 2.0;
  commands(sheet_deck() +
           "fix shell all membrane/box 1.0e3 size 16.0 16.0 center 5.75 3.4641 "
           "3.5 shape sphere\n"
           "compute b all membrane/bending\n"
           "compute bb all membrane/bending sites bulk 2.0\n"
           "thermo_style custom step c_b[4] c_bb[2] c_bb[4]\n");
  run(0);
  const double theta = 100.0 * kPi / 180.0;
  const auto x = folded(theta);
  scatter_x(x);
  run(0);
  const auto e = expected_bulk(x, theta, D, [&](const double *xi) {
    return 0.5 * Ds -
        std::sqrt(std::pow(xi[0] - c[0], 2) + std::pow(xi[1] - c[1], 2) +
                  std::pow(xi[2] - c[2], 2));
  });
  EXPECT_EQ(equal("c_bb[4]"), e.count);
  EXPECT_NEAR(equal("c_bb[2]"), e.min, kTol);
  EXPECT_GT(e.count, 0.0);
  EXPECT_LT(e.count, e.all);
}

TEST_F(BendingTest, ThresholdFraction)
{
  // at 100 degrees the interior fold sites have p = 0.413, the row's last site 0.120
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "compute b3 all membrane/bending threshold 0.3\n"
           "compute b0 all membrane/bending threshold 0.0\n"
           "thermo_style custom step c_b[3] c_b3[3] c_b0[3]\n");
  run(0);
  scatter_x(folded(100.0 * kPi / 180.0));
  run(0);
  double count = 0.0;
  for (int j = 0; j < kNy; j++)
    for (int i = 0; i < kNx; i++) count += pairs_of(i, j) > 0 ? 1.0 : 0.0;
  EXPECT_NEAR(equal("c_b[3]"), (kNx - 1) / count, kTol);    // default threshold 0.6
  EXPECT_NEAR(equal("c_b3[3]"), 1.0 / count, kTol);
  EXPECT_EQ(equal("c_b0[3]"), 0.0);
}

TEST_F(BendingTest, RigidMotionKeepsP)
{
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "thermo_style custom step c_b[1] c_b[2]\n");
  run(0);
  scatter_x(folded(0.8));
  commands("displace_atoms all rotate 7 7 0 1 1 1 37\n"
           "displace_atoms all move 0.3 -0.2 1.1\n");
  run(0);
  expect_fold("b", 0.8);
}

TEST_F(BendingTest, GroupAtomsOnlyAndOthersZero)
{
  commands(sheet_deck() + "group fold id " + std::to_string(kFoldRow * kNx + 1) + ":" +
           std::to_string((kFoldRow + 1) * kNx) +
           "\n"
           "compute b fold membrane/bending\n"
           "thermo_style custom step c_b[1] c_b[2]\n");
  run(0);
  scatter_x(folded(kPi / 2));
  run(0);
  const auto p = per_atom("c_b");
  double sum = 0.0, count = 0.0;
  for (int j = 0; j < kNy; j++)
    for (int i = 0; i < kNx; i++) {
      if (j != kFoldRow) {
        EXPECT_EQ(p[j * kNx + i], 0.0);    // outside the group
        continue;
      }
      EXPECT_NEAR(p[j * kNx + i], fold_p(i, j, kPi / 2), kTol);
      if (pairs_of(i, j) > 0) {
        sum += fold_p(i, j, kPi / 2);
        count += 1.0;
      }
    }
  EXPECT_NEAR(equal("c_b[1]"), sum / count, kTol);
}

// The reference pairs come back from the restart file: a fold of 100 degrees pairs other
// bonds than the flat sheet, so a compute that took a new reference would report p = 1 at the
// fold (tests/reference/compute_membrane_bending.yaml checks the continuation of a small
// deformation, which pairs the same bonds either way).
TEST_F(BendingTest, RestartKeepsTheReferencePairs)
{
  const std::string file = ::testing::TempDir() + "membrane_bending.restart";
  const double theta = 100.0 * kPi / 180.0;
  commands(sheet_deck() +
           "compute b all membrane/bending\n"
           "thermo_style custom step c_b[1]\n");
  run(0);
  scatter_x(folded(theta));
  command("write_restart " + file);
  reopen();
  // a compute defined on the folded sheet would not pair the oblique bonds across the
  // fold (they are 100 degrees off antiparallel) and would report p = 1 there
  commands("read_restart " + file +
           "\n"
           "compute b all membrane/bending\n"
           "thermo_style custom step c_b[1] c_b[2]\n");
  run(0);
  expect_fold("b", theta);
  commands("compute fresh all membrane/bending\nthermo_style custom step c_fresh[2]\n");
  run(0);
  EXPECT_NEAR(equal("c_fresh[2]"), 1.0, kTol);
  std::remove(file.c_str());
}
