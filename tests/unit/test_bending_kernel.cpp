// SPDX-License-Identifier: GPL-2.0-only
// membrane_bending_kernel.h: Eq. (1) of the paper, p = 1 flat, closed forms of folds,
// pairing of opposite bonds, invariances, global summary.
#include "membrane_bending_kernel.h"
#include "membrane_test_kernels.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr double kTol = 1e-12;
constexpr double kPi = 3.14159265358979323846;

// the six neighbour directions of a triangular lattice, unit length
std::vector<std::array<double, 3>> hexagon()
{
  std::vector<std::array<double, 3>> d;
  for (int k = 0; k < 6; ++k) d.push_back({std::cos(k * kPi / 3), std::sin(k * kPi / 3), 0.0});
  return d;
}

// p of a site from its neighbour vectors, pairs found by the kernel
double bending_of(const std::vector<std::array<double, 3>> &ref,
                  const std::vector<std::array<double, 3>> &now, int *npairs_out = nullptr)
{
  const int n = static_cast<int>(ref.size());
  std::vector<double> d(3 * n);
  for (int b = 0; b < n; ++b)
    for (int k = 0; k < 3; ++k) d[3 * b + k] = ref[b][k];
  int pairs[3][2];
  const int npairs =
      membrane::find_opposite_pairs(n, reinterpret_cast<const double(*)[3]>(d.data()), pairs);
  if (npairs_out) *npairs_out = npairs;
  double dn[3][3], dm[3][3];
  for (int p = 0; p < npairs; ++p)
    for (int k = 0; k < 3; ++k) {
      dn[p][k] = now[pairs[p][0]][k];
      dm[p][k] = now[pairs[p][1]][k];
    }
  return membrane::local_bending(dn, dm, npairs);
}

// rotation of v about the x axis by angle t
std::array<double, 3> rot_x(const std::array<double, 3> &v, double t)
{
  return {v[0], v[1] * std::cos(t) - v[2] * std::sin(t), v[1] * std::sin(t) + v[2] * std::cos(t)};
}

}    // namespace

TEST(BendingKernel, FlatLatticeHasThreePairsAndPOne)
{
  const auto d = hexagon();
  int npairs = 0;
  EXPECT_NEAR(bending_of(d, d, &npairs), 1.0, kTol);
  EXPECT_EQ(npairs, 3);
  // each pair is a pair of opposite directions k, k+3
  std::vector<double> flat;
  for (const auto &v : d) flat.insert(flat.end(), v.begin(), v.end());
  int pairs[3][2];
  ASSERT_EQ(
      membrane::find_opposite_pairs(6, reinterpret_cast<const double(*)[3]>(flat.data()), pairs),
      3);
  for (const auto &p : pairs) EXPECT_EQ(p[1] - p[0], 3);
}

TEST(BendingKernel, SinglePairBentByAngleGivesCosine)
{
  // three atoms on a line, the bond to m turned by theta: the term is cos(theta)
  for (double theta : {0.0, 0.1, 0.5, 1.0, kPi / 2, 2.5}) {
    const double dn[1][3] = {{-1.0, 0.0, 0.0}};
    const double dm[1][3] = {{2.0 * std::cos(theta), 0.0, 2.0 * std::sin(theta)}};
    EXPECT_NEAR(membrane::pair_alignment(dn[0], dm[0]), std::cos(theta), kTol) << theta;
    EXPECT_NEAR(membrane::local_bending(dn, dm, 1), std::cos(theta), kTol) << theta;
  }
}

TEST(BendingKernel, PairIsSymmetricInItsTwoBonds)
{
  const double dn[3] = {-1.0, 0.2, 0.3}, dm[3] = {0.9, 0.1, -0.4};
  EXPECT_NEAR(membrane::pair_alignment(dn, dm), membrane::pair_alignment(dm, dn), kTol);
  // a straight line (dm = -c dn) is 1 whatever the lengths
  const double straight[3] = {2.0, -0.4, -0.6};
  EXPECT_NEAR(membrane::pair_alignment(dn, straight), 1.0, kTol);
}

TEST(BendingKernel, FoldAlongALatticeLineGivesClosedForm)
{
  // site on a fold line along x: the half y > 0 turned by theta about x. The pair along the
  // fold gives 1, the two oblique pairs (at 60 degrees to the fold) 1/4 + 3/4 cos(theta),
  // so p = (1 + cos theta) / 2.
  const auto ref = hexagon();
  for (double theta : {0.2, 0.7, kPi / 2, 2.0}) {
    auto now = ref;
    for (auto &v : now)
      if (v[1] > 1e-9) v = rot_x(v, theta);
    EXPECT_NEAR(bending_of(ref, now), 0.5 * (1.0 + std::cos(theta)), kTol) << theta;
  }
}

TEST(BendingKernel, RigidMotionAndScaleDoNotChangeP)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const auto ref = hexagon();
  auto bent = ref;
  for (auto &v : bent)
    for (auto &c : v) c += u(gen);
  const double p = bending_of(ref, bent);
  EXPECT_LT(p, 1.0);
  // rotate about an arbitrary axis (here x then a z rotation) and scale by 3
  auto moved = bent;
  for (auto &v : moved) {
    v = rot_x(v, 0.8);
    const double c = std::cos(1.3), s = std::sin(1.3);
    v = {3.0 * (c * v[0] - s * v[1]), 3.0 * (s * v[0] + c * v[1]), 3.0 * v[2]};
  }
  EXPECT_NEAR(bending_of(ref, moved), p, kTol);
}

TEST(BendingKernel, EdgeSitesUseThePairsTheyHave)
{
  const auto h = hexagon();
  // bottom edge: neighbours at 0, 60, 120, 180 degrees -> one pair (0, 180)
  std::vector<std::array<double, 3>> edge = {h[0], h[1], h[2], h[3]};
  int npairs = 0;
  auto now = edge;
  now[3] = {-std::cos(0.4), 0.0, -std::sin(0.4)};    // bend the pair by 0.4
  EXPECT_NEAR(bending_of(edge, now, &npairs), std::cos(0.4), kTol);
  EXPECT_EQ(npairs, 1);
  // corner: neighbours at 0 and 60 degrees -> no pair, p = 1
  std::vector<std::array<double, 3>> corner = {h[0], h[1]};
  EXPECT_EQ(bending_of(corner, corner, &npairs), membrane::kFlatBending);
  EXPECT_EQ(npairs, 0);
}

TEST(BendingKernel, PairingToleratesADistortedReference)
{
  // a reference lattice with 5% noise still pairs k with k+3 (cos < -0.9)
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> d;
    for (const auto &v : hexagon())
      for (int k = 0; k < 3; ++k) d.push_back(v[k] + u(gen));
    int pairs[3][2];
    ASSERT_EQ(
        membrane::find_opposite_pairs(6, reinterpret_cast<const double(*)[3]>(d.data()), pairs), 3);
    for (const auto &p : pairs) EXPECT_EQ(p[1] - p[0], 3);
  }
  // the threshold: bonds 150 degrees apart (cos = -0.87) are not a pair, 160 (-0.94) are
  const double d150[2][3] = {{1, 0, 0}, {std::cos(150 * kPi / 180), std::sin(150 * kPi / 180), 0}};
  const double d160[2][3] = {{1, 0, 0}, {std::cos(160 * kPi / 180), std::sin(160 * kPi / 180), 0}};
  int pairs[3][2];
  EXPECT_EQ(membrane::find_opposite_pairs(2, d150, pairs), 0);
  EXPECT_EQ(membrane::find_opposite_pairs(2, d160, pairs), 1);
}

TEST(BendingKernel, MostAntiparallelCandidateWins)
{
  // bond 0 has two candidates (bonds 1 and 2); the more antiparallel one (2) is its pair
  const double d[3][3] = {{1, 0, 0}, {-1, 0.3, 0}, {-1, 0.05, 0}};
  int pairs[3][2];
  ASSERT_EQ(membrane::find_opposite_pairs(3, d, pairs), 1);
  EXPECT_EQ(pairs[0][0], 0);
  EXPECT_EQ(pairs[0][1], 2);
}

TEST(BendingKernel, SummaryMeanMinFractionAndMerge)
{
  const std::vector<double> p = {1.0, 0.9, 0.5, 0.3, 0.95, 0.59};
  membrane::BendingSummary all, a, b;
  for (size_t k = 0; k < p.size(); ++k) {
    all.add(p[k], 0.6);
    (k % 2 ? a : b).add(p[k], 0.6);
  }
  membrane_test::merge(a, b);
  double mean = 0.0;
  for (double v : p) mean += v;
  mean /= p.size();
  for (const auto *s : {&all, &a}) {
    EXPECT_NEAR(s->mean(), mean, kTol);
    EXPECT_EQ(s->minimum(), 0.3);
    EXPECT_NEAR(s->fraction_below(), 3.0 / 6.0, kTol);    // 0.5, 0.3, 0.59
  }
  membrane::BendingSummary none;
  EXPECT_EQ(none.mean(), 1.0);
  EXPECT_EQ(none.minimum(), 1.0);
  EXPECT_EQ(none.fraction_below(), 0.0);
}
