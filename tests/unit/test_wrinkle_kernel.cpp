// SPDX-License-Identifier: GPL-2.0-only
// membrane_wrinkle_kernel.h: grid cells, empty-cell filling, the FFT of known sinusoids
// (wavelength and amplitude back exactly), Parseval, mode bookkeeping.
#include "membrane_wrinkle_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using membrane::WrinkleSpectrum;

namespace {

constexpr double kTol = 1e-10;
constexpr double kPi = 3.14159265358979323846;

// h(x) = A sin(2 pi k x / L + phase) sampled at the centres x = c L / n
std::vector<double> sinusoid(int n, int k, double A, double phase)
{
  std::vector<double> h(n);
  for (int c = 0; c < n; ++c) h[c] = A * std::sin(2.0 * kPi * k * c / n + phase);
  return h;
}

double variance(const std::vector<double> &h)
{
  double m = 0.0, m2 = 0.0;
  for (double v : h) {
    m += v;
    m2 += v * v;
  }
  m /= h.size();
  return m2 / h.size() - m * m;
}

}    // namespace

TEST(WrinkleKernel, CellsAreCentredOnTheExtremeAtoms)
{
  const double lo = 2.0, hi = 9.0;
  const int n = 8;
  const double delta = membrane::wrinkle_cell_size(lo, hi, n);
  EXPECT_DOUBLE_EQ(delta, 1.0);
  EXPECT_DOUBLE_EQ(membrane::wrinkle_period_length(lo, hi, n), 8.0);    // L = N delta
  EXPECT_EQ(membrane::wrinkle_cell(lo, lo, delta, n), 0);
  EXPECT_EQ(membrane::wrinkle_cell(hi, lo, delta, n), n - 1);
  EXPECT_EQ(membrane::wrinkle_cell(lo + 3.49, lo, delta, n), 3);
  EXPECT_EQ(membrane::wrinkle_cell(lo + 3.51, lo, delta, n), 4);
  EXPECT_EQ(membrane::wrinkle_cell(lo - 5.0, lo, delta, n), 0);    // clamped
  EXPECT_EQ(membrane::wrinkle_cell(hi + 5.0, lo, delta, n), n - 1);
}

TEST(WrinkleKernel, EmptyCellsAreInterpolated)
{
  // cells 0 and 4 hold data (1 and 5), 1..3 are empty, 5..6 trail
  const std::vector<double> sum = {2.0, 0, 0, 0, 10.0, 0, 0}, count = {2, 0, 0, 0, 2, 0, 0};
  std::vector<double> h;
  ASSERT_TRUE(membrane::wrinkle_height_grid(sum, count, 7, 1, h));
  const std::vector<double> expected = {1, 2, 3, 4, 5, 5, 5};
  for (int c = 0; c < 7; ++c) EXPECT_NEAR(h[c], expected[c], kTol) << c;
  // 2D: a full empty x row is filled along x
  const std::vector<double> s2 = {1, 1, 0, 0, 3, 3}, c2 = {1, 1, 0, 0, 1, 1};
  ASSERT_TRUE(membrane::wrinkle_height_grid(s2, c2, 3, 2, h));
  EXPECT_NEAR(h[2], 2.0, kTol);
  EXPECT_NEAR(h[3], 2.0, kTol);
  const std::vector<double> zero(6, 0.0);
  EXPECT_FALSE(membrane::wrinkle_height_grid(zero, zero, 3, 2, h));
}

TEST(WrinkleKernel, SinusoidGivesItsWavelengthAndAmplitude)
{
  const double L = 23.4;
  for (int n : {16, 33, 64})
    for (int k : {1, 3, 5})
      for (double phase : {0.0, 0.7, kPi / 2}) {
        WrinkleSpectrum fft(n, 1);
        const double A = 0.37;
        auto h = sinusoid(n, k, A, phase);
        for (double &v : h) v += 1.5;    // a rigid shift is the k = 0 mode, ignored
        const auto res = fft.analyse(h, L, 1.0);
        EXPECT_EQ(res.dominant.kx, k);
        EXPECT_NEAR(res.dominant.wavelength, L / k, kTol * L);    // lambda = L/k
        EXPECT_NEAR(res.dominant.amplitude, A, kTol);             // A = 2|H_k|/N
        EXPECT_NEAR(res.dominant.power, 0.5 * A * A, kTol);
      }
}

TEST(WrinkleKernel, DominantModeIsTheLargestOfTwo)
{
  WrinkleSpectrum fft(64, 1);
  auto h = sinusoid(64, 3, 0.2, 0.1);
  const auto h2 = sinusoid(64, 7, 0.5, 1.1);
  for (size_t c = 0; c < h.size(); ++c) h[c] += h2[c];
  const auto res = fft.analyse(h, 10.0, 1.0);
  EXPECT_EQ(res.dominant.kx, 7);
  EXPECT_NEAR(res.dominant.amplitude, 0.5, kTol);
  EXPECT_NEAR(res.spectrum[2].amplitude, 0.2, kTol);    // rows are k = 1, 2, 3, ...
  EXPECT_EQ(res.spectrum[2].kx, 3);
}

TEST(WrinkleKernel, NyquistModeAmplitude)
{
  // h = A cos(pi c) on an even grid: self-conjugate, A = |H|/N, power A^2
  const int n = 10;
  std::vector<double> h(n);
  for (int c = 0; c < n; ++c) h[c] = (c % 2 ? -0.3 : 0.3);
  WrinkleSpectrum fft(n, 1);
  const auto res = fft.analyse(h, 5.0, 1.0);
  EXPECT_EQ(res.dominant.kx, n / 2);
  EXPECT_NEAR(res.dominant.amplitude, 0.3, kTol);
  EXPECT_NEAR(res.dominant.power, 0.09, kTol);
  EXPECT_NEAR(res.dominant.wavelength, 2 * 5.0 / n, kTol);
}

TEST(WrinkleKernel, TwoDimensionalObliqueMode)
{
  // h = A cos(2 pi (kx x/Lx + ky y/Ly)) with kx = -2, ky = 3: lambda = 1/|q|
  const int nx = 16, ny = 12;
  const double Lx = 8.0, Ly = 6.0, A = 0.25;
  for (const auto &k : {std::pair<int, int>{-2, 3}, {4, 0}, {0, 5}, {3, 2}}) {
    std::vector<double> h(nx * ny);
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy)
        h[ix * ny + iy] =
            A * std::cos(2 * kPi * (k.first * double(ix) / nx + k.second * double(iy) / ny) + 0.3);
    WrinkleSpectrum fft(nx, ny);
    const auto res = fft.analyse(h, Lx, Ly);
    // the mode is listed once: (kx, ky) or its conjugate (-kx, -ky)
    const int sign = (res.dominant.kx == k.first && res.dominant.ky == k.second) ? 1 : -1;
    EXPECT_EQ(res.dominant.kx, sign * k.first);
    EXPECT_EQ(res.dominant.ky, sign * k.second);
    const double q = std::hypot(k.first / Lx, k.second / Ly);
    EXPECT_NEAR(res.dominant.wavelength, 1.0 / q, kTol);
    EXPECT_NEAR(res.dominant.amplitude, A, kTol);
  }
}

TEST(WrinkleKernel, ParsevalPowerSumsToVariance)
{
  std::mt19937 gen(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const auto &dims : {std::pair<int, int>{64, 1}, {33, 1}, {16, 12}, {15, 9}, {8, 7}}) {
    std::vector<double> h(dims.first * dims.second);
    for (double &v : h) v = 0.5 + g(gen);
    WrinkleSpectrum fft(dims.first, dims.second);
    const auto res = fft.analyse(h, 3.0, 2.0);
    double total = 0.0;
    for (const auto &m : res.spectrum) total += m.power;
    EXPECT_NEAR(total, variance(h), 1e-10 * variance(h)) << dims.first << "x" << dims.second;
  }
}

TEST(WrinkleKernel, IndependentModeCount)
{
  // a real grid of N values has N - 1 independent non-constant degrees of freedom: every
  // mode listed counts 2 (cos, sin) except the self-conjugate ones (1)
  for (const auto &dims : {std::pair<int, int>{64, 1}, {33, 1}, {16, 12}, {15, 9}, {8, 7}}) {
    WrinkleSpectrum fft(dims.first, dims.second);
    std::vector<double> h(dims.first * dims.second, 0.0);
    const auto res = fft.analyse(h, 1.0, 1.0);
    EXPECT_EQ(static_cast<int>(res.spectrum.size()), fft.nmodes());
    int self = 0;
    const bool evx = dims.first % 2 == 0, evy = dims.second % 2 == 0 && dims.second > 1;
    self = (1 + evx) * (1 + evy) - 1;    // self-conjugate modes other than (0, 0)
    EXPECT_EQ(2 * fft.nmodes() - self, dims.first * dims.second - 1);
  }
}

TEST(WrinkleKernel, TriangularSheetBinnedOntoAMatchedGrid)
{
  // rows of a triangular lattice alternate by a/2: x sites at spacing a/2; a grid of
  // 2 nx cells puts one site column per cell and L = nx a, the width of the sheet
  const int nx = 24, ny = 6, k = 3;
  const double a = 1.0, A = 0.4, W = nx * a;
  const int ngrid = 2 * nx;
  std::vector<double> x, hsite;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.push_back((i + 0.5 * (j % 2)) * a);
      hsite.push_back(A * std::sin(2 * kPi * k * x.back() / W));
    }
  const double lo = 0.0, hi = (nx - 0.5) * a;
  const double delta = membrane::wrinkle_cell_size(lo, hi, ngrid);
  EXPECT_NEAR(membrane::wrinkle_period_length(lo, hi, ngrid), W, kTol);
  std::vector<double> sum(ngrid, 0.0), count(ngrid, 0.0), h;
  for (size_t s = 0; s < x.size(); ++s) {
    const int c = membrane::wrinkle_cell(x[s], lo, delta, ngrid);
    sum[c] += hsite[s];
    count[c] += 1.0;
  }
  for (double c : count) EXPECT_EQ(c, ny / 2);
  ASSERT_TRUE(membrane::wrinkle_height_grid(sum, count, ngrid, 1, h));
  WrinkleSpectrum fft(ngrid, 1);
  const auto res = fft.analyse(h, W, 1.0);
  EXPECT_NEAR(res.dominant.wavelength, W / k, kTol);
  EXPECT_NEAR(res.dominant.amplitude, A, kTol);
}
