/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: local bending of a triangular lattice (header-only kernel).

   The paper's Eq. (1):

     p = (1/3) sum_{i=1..3} (l_i^n . l_i^m) / (|l_i^n| |l_i^m|)

   over the three lattice directions through a site, l^n and l^m the bonds on opposite
   sides of the site, both oriented along the line (from n through the site to m), so
   that a flat sheet has p = 1 and a fold has p < 1. Plain numbers in and out, no LAMMPS.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_BENDING_KERNEL_H
#define MEMBRANE_BENDING_KERNEL_H

#include "membrane_kernel_defs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace membrane {

// Number of lattice directions through a site of a triangular lattice (Eq. 1: i = 1..3).
constexpr int kLatticeDirections = 3;
// Two bonds of a site form an opposite pair when the cosine of the angle between their
// reference bond vectors (both pointing away from the site) is below this: antiparallel
// to within about 25 degrees. Neighbouring directions of a triangular lattice are 60
// degrees apart (cos = 0.5) and the next ones 120 degrees (cos = -0.5), so the choice is
// unambiguous for any reasonably regular lattice.
constexpr double kOppositeBondCos = -0.9;
// p of a site without any opposite pair (an isolated atom or a corner): counted as flat.
constexpr double kFlatBending = 1.0;

// One term of Eq. (1). dn = x_n - x_i and dm = x_m - x_i are the bond vectors from the
// site i to its partners n and m on opposite sides; along the line the bonds are
// l^n = x_i - x_n = -dn and l^m = x_m - x_i = dm, so the term is -dn.dm / (|dn||dm|).
// A degenerate (zero-length) bond gives a flat term (1).
inline double pair_alignment(const double dn[3], const double dm[3])
{
  const double ln = std::sqrt(dot3(dn, dn)), lm = std::sqrt(dot3(dm, dm));
  if (!(ln > 0.0) || !(lm > 0.0)) return kFlatBending;
  return -dot3(dn, dm) / (ln * lm);    // Eq. (1): l^n . l^m / (l^n l^m)
}

// p of a site from its npairs (0..3) opposite pairs: dn[k], dm[k] the two bond vectors of
// pair k (see pair_alignment). Eq. (1) is the mean over the three directions; a site on
// the edge of the sheet has fewer pairs and p is the mean over the pairs it has.
// Without any pair p = kFlatBending.
inline double local_bending(const double (*dn)[3], const double (*dm)[3], int npairs)
{
  if (npairs <= 0) return kFlatBending;
  double sum = 0.0;
  for (int k = 0; k < npairs; ++k) sum += pair_alignment(dn[k], dm[k]);
  return sum / npairs;    // Eq. (1): (1/3) sum_i over the pairs present
}

// Opposite pairs among the nbond reference bond vectors d[b] = x_b - x_i of one site:
// every pair (a, b) with cos(d_a, d_b) < kOppositeBondCos is a candidate; the candidates
// are taken most antiparallel first, each bond in at most one pair, at most maxpairs
// pairs (ties broken by bond order, so the result is deterministic). Writes the bond
// indices of each pair (lower index first) to pairs and returns their number.
inline int find_opposite_pairs(int nbond, const double (*d)[3], int (*pairs)[2],
                               int maxpairs = kLatticeDirections)
{
  struct Candidate {
    double cos;
    int a, b;
  };
  std::vector<Candidate> candidates;
  for (int a = 0; a < nbond; ++a)
    for (int b = a + 1; b < nbond; ++b) {
      const double la = std::sqrt(dot3(d[a], d[a])), lb = std::sqrt(dot3(d[b], d[b]));
      if (!(la > 0.0) || !(lb > 0.0)) continue;
      const double c = dot3(d[a], d[b]) / (la * lb);
      if (c < kOppositeBondCos) candidates.push_back({c, a, b});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate &x, const Candidate &y) {
                     return x.cos < y.cos;
                   });
  std::vector<bool> used(static_cast<std::size_t>(std::max(nbond, 0)), false);
  int npairs = 0;
  for (const auto &c : candidates) {
    if (npairs >= maxpairs) break;
    if (used[c.a] || used[c.b]) continue;
    used[c.a] = used[c.b] = true;
    pairs[npairs][0] = c.a;
    pairs[npairs][1] = c.b;
    ++npairs;
  }
  return npairs;
}

// Global summary over the sites that have at least one pair: sum and minimum of p and
// the number of sites with p < threshold (the style reduces the four over the ranks).
struct BendingSummary {
  double sum = 0.0;
  double min = std::numeric_limits<double>::infinity();
  double count = 0.0;
  double below = 0.0;

  void add(double p, double threshold)
  {
    sum += p;
    min = std::min(min, p);
    count += 1.0;
    if (p < threshold) below += 1.0;
  }
  // mean p, min p and the fraction below the threshold; kFlatBending, kFlatBending and 0
  // when there is no site
  double mean() const { return count > 0.0 ? sum / count : kFlatBending; }
  double minimum() const { return count > 0.0 ? min : kFlatBending; }
  double fraction_below() const { return count > 0.0 ? below / count : 0.0; }
};

}    // namespace membrane

#endif
