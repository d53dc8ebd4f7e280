// SPDX-License-Identifier: GPL-2.0-only
// membrane/sheet through LAMMPS: atom and bond counts of square and disc sheets, per-atom
// bond counts (compute nbond/atom), bond lengths, per-atom properties, noise, newton_bond
// on/off storage, use twice, the printed summary, a flat sheet under membrane/beam, a
// rejected command creating nothing (newton on/off, restart, data file: tests/reference; error messages: tests/reliability).
#include "lammps_fixture.h"

#include "atom.h"
#include "lammps.h"
#include "library.h"

#include "membrane_lattice_kernel.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

using membrane::SheetLattice;
using membrane_test::file_text;
using membrane_test::LammpsTest;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLengthTol = 1e-12;    // relative, positions from a few multiplications
constexpr int kInterior = membrane::kLatticeCoordination;

std::string num(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// bpm/sphere box [lo, hi]^3 with room for a sheet's bonds.
std::string sheet_box(double lo, double hi, const std::string &newton = "on",
                      const std::string &extra = "extra/bond/per/atom 6 extra/special/per/atom 24")
{
  const std::string l = num(lo), h = num(hi);
  return "units lj\n"
         "atom_style bpm/sphere\n"
         "newton on " +
      newton +
      "\n"
      "boundary f f f\n"
      "comm_modify vel yes\n"
      "region box block " +
      l + " " + h + " " + l + " " + h + " " + l + " " + h + "\ncreate_box 2 box bond/types 2 " +
      extra + "\n";
}

// Bonds as the atoms store them (all atoms are local in these serial tests): each pair
// (lower ID, higher ID), and the number of stored entries.
struct StoredBonds {
  std::multiset<std::pair<long, long>> pairs;
  long entries = 0;
  std::set<int> types;
};

}    // namespace

class SheetTest : public LammpsTest {
 protected:
  // Builds a sheet, with a zero bond style so that LAMMPS runs, and does run 0.
  void build(const std::string &sheet_args, const std::string &box = sheet_box(-30, 30))
  {
    commands(box);
    command("membrane/sheet " + sheet_args);
    commands("bond_style zero\nbond_coeff *\n"
             "compute nb all nbond/atom\n"
             "compute bl all bond/local dist\n"
             "thermo_style custom step atoms bonds\n");
    run(0);
  }

  std::vector<double> bonds_per_atom()
  {
    std::vector<double> nb(static_cast<size_t>(natoms()));
    lammps_gather(lmp, "c_nb", 1, 1, nb.data());
    return nb;
  }

  std::vector<double> bond_lengths()
  {
    const int n =
        *static_cast<int *>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
    const auto *dist =
        static_cast<double *>(lammps_extract_compute(lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_VECTOR));
    return std::vector<double>(dist, dist + n);
  }

  StoredBonds stored_bonds()
  {
    StoredBonds out;
    const auto *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i)
      for (int b = 0; b < atom->num_bond[i]; ++b) {
        const long t1 = atom->tag[i], t2 = atom->bond_atom[i][b];
        out.pairs.emplace(std::min(t1, t2), std::max(t1, t2));
        out.types.insert(atom->bond_type[i][b]);
        ++out.entries;
      }
    return out;
  }

  long nbonds() { return static_cast<long>(lmp->atom->nbonds); }
};

TEST_F(SheetTest, SquareSheetCountsFollowTheDocumentedFormula)
{
  struct Case {
    double W, a;
    long nx, ny;
  };
  // nx = floor(W/a) sites per row, ny = floor((W - a)/(a sqrt(3)/2)) + 1 rows
  const Case cases[] = {{5.0, 1.0, 5, 5}, {8.0, 1.0, 8, 9}, {6.0, 1.5, 4, 4}, {12.0, 0.8, 15, 17}};
  for (const auto &c : cases) {
    build("1 1 shape square " + num(c.W) + " spacing " + num(c.a));
    const long n = c.nx * c.ny, m = 3 * c.nx * c.ny - 2 * c.nx - 2 * c.ny + 1;
    EXPECT_EQ(natoms(), n) << "W " << c.W;
    EXPECT_EQ(nbonds(), m) << "W " << c.W;
    EXPECT_EQ(thermo("atoms"), n);
    EXPECT_EQ(thermo("bonds"), m);
    // bonds per atom: 6 inside, fewer on the edges (IDs are row by row: k = j nx + i)
    const auto nb = bonds_per_atom();
    double sum = 0.0;
    long interior = 0;
    for (long k = 0; k < n; ++k) {
      const long i = k % c.nx, j = k / c.nx;
      sum += nb[k];
      if (i > 0 && i < c.nx - 1 && j > 0 && j < c.ny - 1) {
        EXPECT_EQ(nb[k], kInterior) << "interior site " << i << " row " << j;
        ++interior;
      } else {
        EXPECT_LT(nb[k], kInterior) << "edge site " << i << " row " << j;
        EXPECT_GE(nb[k], 2.0);
      }
    }
    EXPECT_EQ(interior, (c.nx - 2) * (c.ny - 2));
    EXPECT_EQ(sum, 2.0 * m);
    reopen();
  }
}

TEST_F(SheetTest, DiscSheetCountsFollowTheLattice)
{
  struct Case {
    double R;
    long n, m;
  };
  // R = a: a hexagon of 7 sites and 12 bonds; R = 2a: 19 and 42; R = 3a: 37 and 90
  const Case cases[] = {{1.0, 7, 12}, {2.0, 19, 42}, {3.0, 37, 90}};
  for (const auto &c : cases) {
    build("1 1 shape disc " + num(c.R));
    EXPECT_EQ(natoms(), c.n) << "R " << c.R;
    EXPECT_EQ(nbonds(), c.m) << "R " << c.R;
    reopen();
  }
  for (const double R : {4.5, 7.2}) {
    build("1 1 shape disc " + num(R) + " spacing 0.9");
    const auto s = SheetLattice::disc(R, 0.9);
    EXPECT_EQ(natoms(), s.size());
    EXPECT_EQ(nbonds(), static_cast<long>(s.bonds().size()));
    // every atom within R of the centre (the box centre, 0), 6 bonds for all but the rim
    const auto x = gather("x", 3);
    const auto nb = bonds_per_atom();
    long six = 0;
    for (long k = 0; k < natoms(); ++k) {
      const double r = std::hypot(x[3 * k], x[3 * k + 1]);
      EXPECT_LE(r, R * (1.0 + 1e-9));
      if (r < R - 0.9) EXPECT_EQ(nb[k], kInterior) << "site at r = " << r;
      six += nb[k] == kInterior;
    }
    EXPECT_GT(six, natoms() / 2);
    EXPECT_LT(six, natoms());
    reopen();
  }
}

TEST_F(SheetTest, BondsJoinNearestNeighboursAtTheSpacing)
{
  const double a = 1.25;
  build("1 2 shape square 10 spacing " + num(a));
  const auto len = bond_lengths();
  ASSERT_EQ(static_cast<long>(len.size()), nbonds());
  for (const double l : len) EXPECT_NEAR(l, a, kLengthTol * a);
  const auto stored = stored_bonds();
  EXPECT_EQ(stored.types, std::set<int>{2});
  // exactly the lattice's pairs, each once (IDs from 1)
  std::multiset<std::pair<long, long>> expected;
  for (const auto &[k1, k2] : SheetLattice::square(10.0, a).bonds())
    expected.emplace(k1 + 1, k2 + 1);
  EXPECT_EQ(stored.pairs, expected);
}

TEST_F(SheetTest, PerAtomPropertiesAndPlacement)
{
  const double d = 0.8, rho = 2.5, cx = 1.5, cy = -2.0, cz = 3.25;
  build("2 1 shape square 6 diameter " + num(d) + " density " + num(rho) + " center " + num(cx) +
        " " + num(cy) + " " + num(cz));
  const long n = natoms();
  ASSERT_EQ(n, 6 * 6);    // nx = 6, ny = floor(5/(sqrt(3)/2)) + 1 = 6
  const auto x = gather("x", 3), q = gather("quat", 4), r = gather("radius", 1),
             m = gather("rmass", 1), v = gather("v", 3), w = gather("omega", 3);
  std::vector<int> type(static_cast<size_t>(n));
  lammps_gather_atoms(lmp, "type", 0, 1, type.data());
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (long k = 0; k < n; ++k) {
    EXPECT_EQ(q[4 * k], 1.0);
    EXPECT_EQ(q[4 * k + 1], 0.0);
    EXPECT_EQ(q[4 * k + 2], 0.0);
    EXPECT_EQ(q[4 * k + 3], 0.0);
    EXPECT_EQ(r[k], 0.5 * d);
    EXPECT_DOUBLE_EQ(m[k], rho * kPi / 6.0 * d * d * d);
    EXPECT_EQ(type[k], 2);
    EXPECT_EQ(x[3 * k + 2], cz);    // no noise: flat
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(v[3 * k + c], 0.0);
      EXPECT_EQ(w[3 * k + c], 0.0);
    }
    xlo = std::min(xlo, x[3 * k]);
    xhi = std::max(xhi, x[3 * k]);
    ylo = std::min(ylo, x[3 * k + 1]);
    yhi = std::max(yhi, x[3 * k + 1]);
  }
  // the centre of the bounding box of the site centres is `center`
  EXPECT_NEAR(0.5 * (xlo + xhi), cx, kLengthTol * 10);
  EXPECT_NEAR(0.5 * (ylo + yhi), cy, kLengthTol * 10);
  EXPECT_NEAR(xhi - xlo, 5.5, kLengthTol * 10);    // (nx - 1 + 1/2) a
  EXPECT_NEAR(yhi - ylo, 5 * std::sqrt(3.0) / 2, kLengthTol * 10);
  reopen();

  // mass keyword, default diameter = spacing, default centre = box centre (here 1, 1, 1)
  build("1 1 shape disc 2 spacing 0.9 mass 3.5", sheet_box(-9, 11));
  const auto r2 = gather("radius", 1), m2 = gather("rmass", 1), x2 = gather("x", 3);
  for (long k = 0; k < natoms(); ++k) {
    EXPECT_EQ(r2[k], 0.45);
    EXPECT_EQ(m2[k], 3.5);
  }
  // the disc's centre site (ID 10 of 19: rows of 3, 4, 5 sites below it) is at the centre
  ASSERT_EQ(natoms(), 19);
  EXPECT_EQ(x2[3 * 9], 1.0);
  EXPECT_EQ(x2[3 * 9 + 1], 1.0);
  EXPECT_EQ(x2[3 * 9 + 2], 1.0);
  reopen();

  // default mass 1
  build("1 1 shape square 3");
  for (const double mk : gather("rmass", 1)) EXPECT_EQ(mk, 1.0);
}

TEST_F(SheetTest, NoiseIsBoundedAndReproducible)
{
  const double A = 0.05, cz = 0.5;
  const std::string args = "1 1 shape square 10 center 0 0 " + num(cz) + " noise " + num(A);
  build("1 1 shape square 10 center 0 0 " + num(cz));
  const auto flat = gather("x", 3);
  reopen();
  build(args + " seed 4711");
  const auto x1 = gather("x", 3);
  reopen();
  build(args + " seed 4711");
  const auto x2 = gather("x", 3);
  reopen();
  build(args + " seed 4712");
  const auto x3 = gather("x", 3);
  ASSERT_EQ(x1.size(), flat.size());
  long nonzero = 0, differ = 0;
  double zmax = 0.0;
  for (size_t k = 0; k < x1.size() / 3; ++k) {
    const double dz = x1[3 * k + 2] - cz;
    EXPECT_LE(std::fabs(dz), A);
    zmax = std::max(zmax, std::fabs(dz));
    nonzero += dz != 0.0;
    differ += x3[3 * k + 2] != x1[3 * k + 2];
    EXPECT_EQ(x1[3 * k], flat[3 * k]);    // only z moves
    EXPECT_EQ(x1[3 * k + 1], flat[3 * k + 1]);
  }
  EXPECT_EQ(x1, x2);
  EXPECT_EQ(nonzero, static_cast<long>(x1.size() / 3));
  EXPECT_GT(zmax, 0.9 * A);    // 110 sites spread over [-A, A]
  EXPECT_EQ(differ, static_cast<long>(x1.size() / 3));
}

TEST_F(SheetTest, NewtonBondOnAndOffGiveTheSameTopology)
{
  build("1 1 shape square 7", sheet_box(-10, 10, "on"));
  const long m = nbonds();
  const auto nb_on = bonds_per_atom();
  const auto on = stored_bonds();
  reopen();
  build("1 1 shape square 7", sheet_box(-10, 10, "off"));
  EXPECT_EQ(nbonds(), m);
  EXPECT_EQ(thermo("bonds"), m);
  EXPECT_EQ(bonds_per_atom(), nb_on);
  const auto off = stored_bonds();
  // newton_bond on: each bond stored once, on the lower ID; off: on both atoms
  EXPECT_EQ(on.entries, m);
  EXPECT_EQ(off.entries, 2 * m);
  std::multiset<std::pair<long, long>> twice;
  for (const auto &p : on.pairs) {
    twice.insert(p);
    twice.insert(p);
  }
  EXPECT_EQ(off.pairs, twice);
  for (int i = 0; i < lmp->atom->nlocal; ++i) EXPECT_LE(lmp->atom->num_bond[i], kInterior);
}

TEST_F(SheetTest, TwoSheetsGetConsecutiveIds)
{
  commands(sheet_box(-10, 10));
  command("create_atoms 1 single 9 9 9");
  command("membrane/sheet 1 1 shape square 4 center 0 -5 0");
  command("membrane/sheet 1 2 shape square 4 center 0 5 0");
  commands("bond_style zero\nbond_coeff *\ncompute nb all nbond/atom\n");
  run(0);
  const long n = 4 * 4, m = 3 * 4 * 4 - 2 * 4 - 2 * 4 + 1;
  ASSERT_EQ(natoms(), 1 + 2 * n);
  EXPECT_EQ(nbonds(), 2 * m);
  const auto x = gather("x", 3);
  for (long k = 1; k < 1 + n; ++k) EXPECT_LT(x[3 * k + 1], 0.0) << "ID " << k + 1;
  for (long k = 1 + n; k < 1 + 2 * n; ++k) EXPECT_GT(x[3 * k + 1], 0.0) << "ID " << k + 1;
  const auto stored = stored_bonds();
  for (const auto &[t1, t2] : stored.pairs) {
    EXPECT_GE(t1, 2);
    EXPECT_EQ((t1 - 2) / n, (t2 - 2) / n) << "bond " << t1 << "-" << t2 << " joins the sheets";
  }
  EXPECT_EQ(stored.types, (std::set<int>{1, 2}));
  std::vector<double> nb(static_cast<size_t>(natoms()));
  lammps_gather(lmp, "c_nb", 1, 1, nb.data());
  EXPECT_EQ(nb[0], 0.0);
  for (long k = 0; k < n; ++k) EXPECT_EQ(nb[1 + k], nb[1 + n + k]);
}

TEST_F(SheetTest, PrintsWhatItCreated)
{
  const std::string logname = "/tmp/membrane_sheet_test_" + std::to_string(getpid()) + ".log";
  commands(sheet_box(-10, 10));
  command("log " + logname);
  command("membrane/sheet 1 1 shape square 5");
  command("membrane/sheet 1 1 shape disc 2 center 0 0 5");
  command("log none");
  const std::string text = file_text(logname);
  std::remove(logname.c_str());
  EXPECT_NE(text.find("Created 25 atoms and 56 bonds in a square membrane sheet (5 x 5 sites"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Created 19 atoms and 42 bonds in a disc membrane sheet (radius 2"),
            std::string::npos)
      << text;
}

TEST_F(SheetTest, FlatSheetHasNoBeamEnergy)
{
  // the reference state of membrane/beam is the sheet as built: flat or noisy, it stores
  // only round-off (angles and lengths to 1e-16: E L0 (1e-16)^2 ~ 1e-28 per beam; the
  // beam's FMA build contracts a.b + c.d, so even the flat sheet's e.u is not exactly 0)
  constexpr double kRoundOffEnergy = 1e-24;    // measured: up to 1.5e-26
  for (const std::string newton : {"on", "off"})
    for (const std::string noise : {"", " noise 0.02 seed 99"}) {
      commands(sheet_box(-12, 12, newton));
      command("membrane/sheet 1 1 shape square 10" + noise);
      commands("bond_style membrane/beam\n"
               "bond_coeff 1 5000 0.333333 1.0 1.0\n"
               "bond_coeff 2 5000 0.333333 1.0 1.0\n"
               "fix nve all nve/bpm/sphere\n"
               "thermo_style custom step pe ebond\n"
               "thermo_modify norm no\n");
      run(0);
      EXPECT_LT(std::fabs(thermo("ebond")), kRoundOffEnergy) << newton << noise;
      EXPECT_EQ(thermo("ebond"), thermo("pe")) << newton << noise;
      // and it stays at rest
      run(10);
      EXPECT_LT(std::fabs(thermo("ebond")), kRoundOffEnergy) << newton << noise;
      for (const double vk : gather("v", 3)) EXPECT_LT(std::fabs(vk), 1e-12) << newton << noise;
      reopen();
    }
}

// A rejected command creates nothing (its error messages: tests/reliability/test_bad_input.py).
TEST_F(SheetTest, RejectedCommandCreatesNothing)
{
  commands(sheet_box(-5, 5));
  for (const std::string args :
       {"3 1 shape square 4", "1 1 shape square 4 density 1 mass 1", "1 1 shape square 12",
        "1 1 shape square 4 center 0 0 4.99 noise 0.1 seed 3"}) {
    EXPECT_NE(error_of("membrane/sheet " + args), "") << args;
    EXPECT_EQ(natoms(), 0) << args;
  }
}
