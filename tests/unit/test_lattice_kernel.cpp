// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of membrane_lattice_kernel.h: sheet counts, positions, neighbour pairs, noise.
//
// The bond lists are checked against a brute-force search over all pairs of sites, and
// the disc against a brute-force scan of the infinite lattice, so a wrong index rule,
// row parity or rim test shows up as a count or a pair that differs.

#include "membrane_lattice_kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

using membrane::SheetLattice;

namespace {

constexpr double kGeomTol = 1e-12;    // relative, positions from a few multiplications

struct Site {
  double x, y;
};

std::vector<Site> positions(const SheetLattice &s)
{
  std::vector<Site> out;
  for (const auto &row : s.rows())
    for (long i = row.imin; i <= row.imax; ++i) {
      double xy[2];
      s.position(i, row.j, xy);
      out.push_back({xy[0], xy[1]});
    }
  return out;
}

// Every pair closer than 1.5 a, by brute force.
std::set<std::pair<long, long>> close_pairs(const std::vector<Site> &p, double a)
{
  std::set<std::pair<long, long>> out;
  for (size_t k1 = 0; k1 < p.size(); ++k1)
    for (size_t k2 = k1 + 1; k2 < p.size(); ++k2)
      if (std::hypot(p[k1].x - p[k2].x, p[k1].y - p[k2].y) < 1.5 * a)
        out.emplace(static_cast<long>(k1), static_cast<long>(k2));
  return out;
}

void expect_bonds_are_nearest_neighbours(const SheetLattice &s)
{
  const double a = s.spacing();
  const auto p = positions(s);
  ASSERT_EQ(static_cast<long>(p.size()), s.size());
  const auto bonds = s.bonds();
  const std::set<std::pair<long, long>> listed(bonds.begin(), bonds.end());
  EXPECT_EQ(listed.size(), bonds.size()) << "a pair is listed twice";
  EXPECT_EQ(listed, close_pairs(p, a));
  for (const auto &[k1, k2] : bonds) {
    EXPECT_LT(k1, k2);
    EXPECT_NEAR(std::hypot(p[k1].x - p[k2].x, p[k1].y - p[k2].y), a, kGeomTol * a);
  }
}

}    // namespace

TEST(LatticeKernel, SquareCountsFollowTheDocumentedRule)
{
  struct Case {
    double W, a;
    long nx, ny;
  };
  // nx = floor(W/a), ny = floor((W - a)/(a sqrt(3)/2)) + 1
  const Case cases[] = {{40.0, 1.0, 40, 46}, {80.0, 1.0, 80, 92}, {5.0, 1.0, 5, 5},
                        {1.0, 1.0, 1, 1},    {2.0, 1.0, 2, 2},    {6.0, 1.5, 4, 4},
                        {3.0, 0.3, 10, 11},  {10.0, 1.0, 10, 11}, {1.9, 1.0, 1, 2}};
  for (const auto &c : cases) {
    EXPECT_EQ(membrane::square_sites_per_row(c.W, c.a), c.nx) << "W " << c.W << " a " << c.a;
    EXPECT_EQ(membrane::square_rows(c.W, c.a), c.ny) << "W " << c.W << " a " << c.a;
    const auto s = SheetLattice::square(c.W, c.a);
    EXPECT_EQ(s.size(), c.nx * c.ny);
    EXPECT_EQ(s.size(), membrane::square_site_count(c.nx, c.ny));
    EXPECT_EQ(static_cast<long>(s.bonds().size()), membrane::square_bond_count(c.nx, c.ny));
  }
  EXPECT_EQ(membrane::square_bond_count(2, 2), 5);    // a rhombus: 4 edges, 1 diagonal
  EXPECT_EQ(membrane::square_bond_count(40, 46), 5349);
}

TEST(LatticeKernel, SquareBondsAreExactlyTheNearestNeighbourPairs)
{
  for (const double W : {1.0, 2.0, 3.0, 4.5, 7.0})
    for (const double a : {1.0, 0.7})
      expect_bonds_are_nearest_neighbours(SheetLattice::square(W, a));
}

TEST(LatticeKernel, SquareCoordination)
{
  const auto s = SheetLattice::square(8.0, 1.0);
  const long nx = 8, ny = 9;
  ASSERT_EQ(s.size(), nx * ny);
  const auto z = s.coordination();
  long six = 0, sum = 0;
  for (const auto &row : s.rows())
    for (long i = row.imin; i <= row.imax; ++i) {
      const int zi = z[s.index(i, row.j)];
      sum += zi;
      EXPECT_LE(zi, membrane::kLatticeCoordination);
      const bool interior = i > 0 && i < nx - 1 && row.j > 0 && row.j < ny - 1;
      if (interior)
        EXPECT_EQ(zi, membrane::kLatticeCoordination) << "site " << i << " row " << row.j;
      else
        EXPECT_LT(zi, membrane::kLatticeCoordination) << "site " << i << " row " << row.j;
      six += zi == membrane::kLatticeCoordination;
    }
  EXPECT_EQ(six, (nx - 2) * (ny - 2));
  EXPECT_EQ(sum, 2 * membrane::square_bond_count(nx, ny));
  // corners: bottom row (even) left 2, right 3
  EXPECT_EQ(z[s.index(0, 0)], 2);
  EXPECT_EQ(z[s.index(nx - 1, 0)], 3);
}

TEST(LatticeKernel, SquareIsCentredAndRowsAlternate)
{
  const double a = 1.3;
  const auto s = SheetLattice::square(6.0, a);    // nx = 4, ny = floor(4.7/1.1258) + 1 = 5
  const auto p = positions(s);
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const auto &q : p) {
    xlo = std::min(xlo, q.x);
    xhi = std::max(xhi, q.x);
    ylo = std::min(ylo, q.y);
    yhi = std::max(yhi, q.y);
  }
  EXPECT_NEAR(xlo + xhi, 0.0, kGeomTol);
  EXPECT_NEAR(ylo + yhi, 0.0, kGeomTol);
  EXPECT_NEAR(xhi - xlo, 3.5 * a, kGeomTol);
  EXPECT_NEAR(yhi - ylo, 4.0 * membrane::kRowHeightFactor * a, kGeomTol);
  double r0[2], r1[2], r2[2];
  s.position(0, 0, r0);
  s.position(0, 1, r1);
  s.position(0, 2, r2);
  EXPECT_NEAR(r1[0] - r0[0], 0.5 * a, kGeomTol);
  EXPECT_NEAR(r2[0] - r0[0], 0.0, kGeomTol);
  // numbering is row by row, left to right
  EXPECT_EQ(s.index(0, 0), 0);
  EXPECT_EQ(s.index(3, 0), 3);
  EXPECT_EQ(s.index(0, 1), 4);
  EXPECT_EQ(s.index(4, 0), -1);
  EXPECT_EQ(s.index(0, 5), -1);
}

TEST(LatticeKernel, DiscCountsMatchABruteForceScan)
{
  // known shells: 1 + 6 (a) + 6 (sqrt 3 a) + 6 (2a) + 12 (sqrt 7 a) + 6 (3a)
  EXPECT_EQ(SheetLattice::disc(0.0, 1.0).size(), 1);
  EXPECT_EQ(SheetLattice::disc(0.99, 1.0).size(), 1);
  EXPECT_EQ(SheetLattice::disc(1.0, 1.0).size(), 7);
  EXPECT_EQ(SheetLattice::disc(std::sqrt(3.0), 1.0).size(), 13);
  EXPECT_EQ(SheetLattice::disc(2.0, 1.0).size(), 19);
  EXPECT_EQ(SheetLattice::disc(3.0, 1.0).size(), 37);
  EXPECT_EQ(SheetLattice::disc(1.4, 0.7).size(), 19);    // R = 2a, other units
  EXPECT_EQ(SheetLattice::disc(1.0, 1.0).bonds().size(), 12u);
  EXPECT_EQ(SheetLattice::disc(2.0, 1.0).bonds().size(), 42u);    // hexagon of side 2
  for (const double R : {0.5, 1.0, 2.2, 3.7, 5.0, 7.3, 12.0}) {
    long brute = 0;
    const long n = static_cast<long>(R) + 2;
    for (long j = -2 * n; j <= 2 * n; ++j)
      for (long i = -2 * n; i <= 2 * n; ++i) {
        // Cartesian lattice e1 = (1, 0), e2 = (1/2, sqrt3/2): |i e1 + j e2|^2 = i^2 + ij + j^2
        if (i * i + i * j + j * j <= R * R * (1.0 + 1e-9)) ++brute;
      }
    const auto s = SheetLattice::disc(R, 1.0);
    EXPECT_EQ(s.size(), brute) << "R " << R;
    for (const auto &q : positions(s)) EXPECT_LE(std::hypot(q.x, q.y), R * (1.0 + 1e-9));
  }
  // density of the lattice: about 2 pi/sqrt(3) (R/a)^2 sites
  const double R = 40.0;
  const double expected = 2.0 * M_PI / std::sqrt(3.0) * R * R;
  EXPECT_NEAR(SheetLattice::disc(R, 1.0).size(), expected, 0.02 * expected);
}

TEST(LatticeKernel, DiscBondsAreExactlyTheNearestNeighbourPairs)
{
  for (const double R : {1.0, 2.0, 2.6, 4.1, 6.0}) {
    const auto s = SheetLattice::disc(R, 1.0);
    expect_bonds_are_nearest_neighbours(s);
    // the centre site is at the origin and has 6 neighbours
    double xy[2];
    s.position(0, 0, xy);
    EXPECT_EQ(xy[0], 0.0);
    EXPECT_EQ(xy[1], 0.0);
    EXPECT_EQ(s.coordination()[s.index(0, 0)], membrane::kLatticeCoordination);
  }
}

TEST(LatticeKernel, NoiseIsBoundedReproducibleAndSeeded)
{
  const double A = 0.05;
  const int n = 10000;
  double mean = 0.0, lo = 1.0, hi = -1.0;
  int differ = 0;
  for (int k = 0; k < n; ++k) {
    const double z = membrane::sheet_noise(A, 12345, k);
    EXPECT_LE(std::fabs(z), A);
    EXPECT_EQ(z, membrane::sheet_noise(A, 12345, k));
    differ += z != membrane::sheet_noise(A, 12346, k);
    mean += z / n;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_EQ(differ, n);
  // uniform on [-A, A]: mean 0 with sd A/sqrt(3n), extremes near +-A
  EXPECT_LT(std::fabs(mean), 5.0 * A / std::sqrt(3.0 * n));
  EXPECT_LT(lo, -0.99 * A);
  EXPECT_GT(hi, 0.99 * A);
  EXPECT_EQ(membrane::sheet_noise(0.0, 1, 7), 0.0);
  for (int k = 0; k < 100; ++k) {
    const double u = membrane::hash_uniform(1, k);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(LatticeKernel, SphereMass)
{
  EXPECT_DOUBLE_EQ(membrane::sphere_mass(1.0, 1.0), M_PI / 6.0);
  EXPECT_DOUBLE_EQ(membrane::sphere_mass(2.5, 0.8), 2.5 * M_PI / 6.0 * 0.512);
}
