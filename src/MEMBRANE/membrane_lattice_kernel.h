/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: triangular-lattice sheet geometry (header-only).

   Used by the membrane/sheet command.  No LAMMPS includes.

   Reference: doc/design.rst, "The model" and "Lattice" (a sheet is a triangular
   lattice of spheres, nearest neighbours joined by beams); paper sizes
   W = 40 and 80 with d = a = 1 give about 1.8e3 and 7.4e3 spheres.

   Lattice.  Sites sit in rows j at height y = j h, h = a sqrt(3)/2; site i of
   row j is at x = (i + p_j/2) a with p_j = j mod 2 (0 or 1, also for j < 0),
   so odd rows are shifted by half a spacing.  The six nearest neighbours of a
   site are (i +- 1, j) and, in rows j +- 1, the columns i - 1 + p_j and i + p_j.

   Shapes (every row is one contiguous range of columns, so both are simple to
   index and to bond):
     square W:  nx = floor(W/a) sites per row and ny = floor((W - a)/h) + 1 rows
                (W >= a).  With d = a a row of nx spheres is nx a <= W wide edge
                to edge, and ny rows are (ny - 1) h + a <= W tall; odd rows stick
                out a/2 to the right.  N = nx ny sites and
                M = 3 nx ny - 2 nx - 2 ny + 1 bonds (W = 40, a = 1: 40 x 46 =
                1840 sites; W = 80: 80 x 92 = 7360, the paper's sizes).
                The centre of the bounding box of the site centres is the origin.
     disc R:    every site of the lattice with a site at the origin whose centre
                is within distance R of it (R >= 0): (2i + p_j)^2 + 3 j^2 <= 4 (R/a)^2
                in exact integer arithmetic, with a relative tolerance of
                kRadiusTolerance on R so that sites exactly on the circle are kept.
                N is the number of such sites (R = 0: 1, R = a: 7, R = sqrt(3) a: 13,
                R = 2a: 19, R = 3a: 37; about (2 pi/sqrt(3)) (R/a)^2 for large R);
                M is the number of nearest-neighbour pairs of them (R = a: 12).

   Site numbering.  Row by row from the lowest row up, left to right in a row:
   site k of the sheet has the k-th smallest (j, i).  Bonds are listed once per
   pair (k1 < k2) in the order of k1, then right, upper-left, upper-right.

   Noise.  z offset of site k = A (2 u - 1), u in [0, 1) from a splitmix64 hash
   of (seed, k): reproducible, and independent of how the sites are shared out.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_LATTICE_KERNEL_H
#define MEMBRANE_LATTICE_KERNEL_H

#include "membrane_kernel_defs.h"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace membrane {

constexpr double kRowHeightFactor = 0.86602540378443864676;    // sqrt(3)/2
constexpr double kRoundingTolerance = 1e-9;    // W/a = 40 (to round-off) gives nx = 40
constexpr double kRadiusTolerance = 1e-9;      // relative, for sites on the disc's rim
constexpr int kLatticeCoordination = 6;        // neighbours of an interior site
constexpr int kForwardNeighbours = 3;          // right, upper-left, upper-right

enum class SheetShape { square, disc };

// Parity of a row (0 even, 1 odd), also for negative rows.
inline long row_parity(long j)
{
  return ((j % 2) + 2) % 2;
}

// Sites per row and rows of a square sheet of side W and spacing a (W >= a > 0).
inline long square_sites_per_row(double W, double a)
{
  return static_cast<long>(std::floor(W / a + kRoundingTolerance));
}
inline long square_rows(double W, double a)
{
  return static_cast<long>(std::floor((W - a) / (kRowHeightFactor * a) + kRoundingTolerance)) + 1;
}
inline long square_site_count(long nx, long ny)
{
  return nx * ny;
}
inline long square_bond_count(long nx, long ny)
{
  return 3 * nx * ny - 2 * nx - 2 * ny + 1;
}

class SheetLattice {
 public:
  struct Row {
    long j;        // row index (height j h)
    long imin;     // first column
    long imax;     // last column (imax >= imin)
    long first;    // site number of column imin
  };

  // Square sheet of side W (needs W >= a).
  static SheetLattice square(double W, double a)
  {
    SheetLattice s(a);
    const long nx = square_sites_per_row(W, a), ny = square_rows(W, a);
    for (long j = 0; j < ny; ++j) s.add_row(j, 0, nx - 1);
    // centre of the bounding box of the site centres at the origin
    const double xspan = (static_cast<double>(nx - 1) + (ny > 1 ? 0.5 : 0.0)) * a;
    s.x0 = -0.5 * xspan;
    s.y0 = -0.5 * static_cast<double>(ny - 1) * kRowHeightFactor * a;
    return s;
  }

  // Disc of radius R around a site at the origin (R >= 0).
  static SheetLattice disc(double R, double a)
  {
    SheetLattice s(a);
    const double rho = R / a * (1.0 + kRadiusTolerance);
    const double four_rho2 = 4.0 * rho * rho;
    const long jmax = static_cast<long>(std::floor(rho / kRowHeightFactor));
    for (long j = -jmax; j <= jmax; ++j) {
      const long p = row_parity(j);
      const double room = four_rho2 - 3.0 * static_cast<double>(j * j);    // (2i + p)^2 <= room
      if (room < 0.0) continue;
      const long half = static_cast<long>(std::floor(std::sqrt(room)));    // |2i + p| <= half
      // smallest i with 2i + p >= -half and largest with 2i + p <= half
      const long imin = static_cast<long>(std::ceil((-half - p) / 2.0));
      const long imax = static_cast<long>(std::floor((half - p) / 2.0));
      if (imax >= imin) s.add_row(j, imin, imax);
    }
    s.x0 = 0.0;
    s.y0 = 0.0;
    return s;
  }

  long size() const { return nsites; }
  const std::vector<Row> &rows() const { return row_list; }
  double spacing() const { return a; }

  // Position of site (i, j) in the plane of the sheet, relative to its centre.
  void position(long i, long j, double xy[2]) const
  {
    xy[0] = x0 + (static_cast<double>(i) + 0.5 * static_cast<double>(row_parity(j))) * a;
    xy[1] = y0 + static_cast<double>(j) * kRowHeightFactor * a;
  }

  // Site number of (i, j), or -1 if the sheet has no such site.
  long index(long i, long j) const
  {
    const long r = j - jlo;
    if (row_list.empty() || r < 0 || r >= static_cast<long>(row_list.size())) return -1;
    const Row &row = row_list[r];
    if (i < row.imin || i > row.imax) return -1;
    return row.first + (i - row.imin);
  }

  // Every nearest-neighbour pair once, (k1, k2) with k1 < k2.
  std::vector<std::pair<long, long>> bonds() const
  {
    std::vector<std::pair<long, long>> list;
    for (const Row &row : row_list) {
      const long p = row_parity(row.j);
      for (long i = row.imin; i <= row.imax; ++i) {
        const long k = row.first + (i - row.imin);
        const long forward[kForwardNeighbours] = {index(i + 1, row.j), index(i - 1 + p, row.j + 1),
                                                  index(i + p, row.j + 1)};
        for (long k2 : forward)
          if (k2 >= 0) list.emplace_back(k, k2);
      }
    }
    return list;
  }

  // Bonds per site (all neighbours in the sheet).
  std::vector<int> coordination() const
  {
    std::vector<int> count(static_cast<size_t>(nsites), 0);
    for (const auto &b : bonds()) {
      ++count[b.first];
      ++count[b.second];
    }
    return count;
  }

 private:
  explicit SheetLattice(double spacing) : a(spacing) {}

  void add_row(long j, long imin, long imax)
  {
    if (row_list.empty()) jlo = j;
    row_list.push_back(Row{j, imin, imax, nsites});
    nsites += imax - imin + 1;
  }

  double a;
  double x0 = 0.0, y0 = 0.0;
  long jlo = 0;
  long nsites = 0;
  std::vector<Row> row_list;
};

// Uniform number in [0, 1) from (seed, k): splitmix64 of the two combined.
inline double hash_uniform(std::uint64_t seed, std::uint64_t k)
{
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + k + 0x632BE59BD9B4E019ULL;
  for (int round = 0; round < 2; ++round) {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
  }
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// z displacement of site k: uniform in [-A, A].
inline double sheet_noise(double A, std::uint64_t seed, std::uint64_t k)
{
  return A * (2.0 * hash_uniform(seed, k) - 1.0);
}

// Mass of a sphere of diameter d and density rho: rho pi/6 d^3.
inline double sphere_mass(double rho, double d)
{
  return rho * (kPi / 6.0) * d * d * d;
}

}    // namespace membrane

#endif
