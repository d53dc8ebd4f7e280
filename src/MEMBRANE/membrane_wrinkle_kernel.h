/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: wrinkles of a sheet, the paper's Fig. 2 (header-only kernel).

   The height field h on a regular grid over the reference plane, its real-to-complex
   Fourier transform (FFTW), the dominant mode, its wavelength lambda and amplitude A. Plain numbers in and out, no LAMMPS.

   Grid: Nx x Ny cells along the two in-plane axes, stored x-major (index ix * Ny + iy, the
   layout of fftw_plan_dft_r2c_2d(Nx, Ny)); a 1D profile is the case Ny = 1. Along an axis
   with reference coordinates in [lo, hi] the cells are centred on lo + c * delta,
   c = 0..N-1, delta = (hi - lo) / (N - 1), so the first and last cell centres sit on the
   extreme atoms and the periodic length of the transform is L = N delta. For a lattice
   whose sites sit at spacing s along the axis, N = (hi - lo) / s + 1 puts one column of
   sites at each cell centre and makes L = N s the width W of the sheet.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_WRINKLE_KERNEL_H
#define MEMBRANE_WRINKLE_KERNEL_H

#include "membrane_kernel_defs.h"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace membrane {

// Smallest grid size along an analysed axis.
constexpr int kMinWrinkleGrid = 2;

// Cell spacing and periodic length of a grid of n cells over [lo, hi] (see above).
inline double wrinkle_cell_size(double lo, double hi, int n)
{
  return (hi - lo) / (n - 1);
}
inline double wrinkle_period_length(double lo, double hi, int n)
{
  return n * wrinkle_cell_size(lo, hi, n);    // L = N delta
}

// Cell of coordinate x: the nearest cell centre lo + c delta, clamped to 0..n-1.
inline int wrinkle_cell(double x, double lo, double delta, int n)
{
  if (n <= 1 || !(delta > 0.0)) return 0;
  const int c = static_cast<int>(std::floor((x - lo) / delta + 0.5));
  return c < 0 ? 0 : (c >= n ? n - 1 : c);
}

// Cell averages h along one line of n cells (stride apart, their counts count_stride
// apart); empty cells (count 0) are
// filled by linear interpolation between the nearest non-empty cells of the line and by
// the nearest non-empty value beyond the first/last one. Returns false (and leaves the
// line alone) when the whole line is empty.
inline bool wrinkle_fill_line(double *h, const double *count, int n, int stride, int count_stride)
{
  int prev = -1;
  for (int c = 0; c < n; ++c) {
    if (!(count[c * count_stride] > 0.0)) continue;
    if (prev < 0) {
      for (int e = 0; e < c; ++e) h[e * stride] = h[c * stride];    // leading: constant
    } else {
      for (int e = prev + 1; e < c; ++e) {
        const double t = double(e - prev) / double(c - prev);
        h[e * stride] = (1.0 - t) * h[prev * stride] + t * h[c * stride];
      }
    }
    prev = c;
  }
  if (prev < 0) return false;
  for (int e = prev + 1; e < n; ++e) h[e * stride] = h[prev * stride];    // trailing
  return true;
}

// Height grid from per-cell sums of h and counts (x-major, nx * ny): cell averages, empty
// cells filled along y within each x row, then rows without any atom filled along x.
// Returns false when every cell is empty.
inline bool wrinkle_height_grid(const std::vector<double> &sum, const std::vector<double> &count,
                                int nx, int ny, std::vector<double> &h)
{
  h.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  for (std::size_t c = 0; c < h.size(); ++c)
    if (count[c] > 0.0) h[c] = sum[c] / count[c];
  std::vector<double> row_count(nx, 0.0);
  for (int ix = 0; ix < nx; ++ix)
    if (wrinkle_fill_line(&h[std::size_t(ix) * ny], &count[std::size_t(ix) * ny], ny, 1, 1))
      row_count[ix] = 1.0;
  bool any = false;
  for (int iy = 0; iy < ny; ++iy)
    any = wrinkle_fill_line(&h[iy], row_count.data(), nx, ny, 1) || any;
  return any;
}

// One independent Fourier mode of a real nx x ny grid: signed wave numbers (cycles per
// periodic length), wavelength, amplitude A of the sinusoid it stands for and its power
// A^2/2 (A^2 for the self-conjugate modes, e.g. the Nyquist mode of an even grid), so that
// the powers of all modes sum to the variance of the grid (Parseval).
struct WrinkleMode {
  int kx = 0, ky = 0;
  double wavelength = 0.0;
  double amplitude = 0.0;
  double power = 0.0;
};

struct WrinkleResult {
  WrinkleMode dominant;                 // the mode of largest amplitude (first on ties)
  std::vector<WrinkleMode> spectrum;    // every independent mode except (0, 0)
};

// Real-to-complex FFT of an nx x ny height grid (ny = 1: a 1D profile of nx cells) with
// periodic lengths Lx, Ly, and the spectrum of its independent modes. The plan is made
// once (FFTW_ESTIMATE) and reused.
class WrinkleSpectrum {
 public:
  WrinkleSpectrum(int nx, int ny) : nx_(nx), ny_(ny), nyc_(ny / 2 + 1)
  {
    if (nx < kMinWrinkleGrid || ny < 1) throw std::invalid_argument("wrinkle grid too small");
    in_ = static_cast<double *>(fftw_malloc(sizeof(double) * nx_ * ny_));
    out_ = static_cast<fftw_complex *>(fftw_malloc(sizeof(fftw_complex) * nx_ * nyc_));
    if (ny_ == 1)
      plan_ = fftw_plan_dft_r2c_1d(nx_, in_, out_, FFTW_ESTIMATE);
    else
      plan_ = fftw_plan_dft_r2c_2d(nx_, ny_, in_, out_, FFTW_ESTIMATE);
  }
  ~WrinkleSpectrum()
  {
    fftw_destroy_plan(plan_);
    fftw_free(in_);
    fftw_free(out_);
  }
  WrinkleSpectrum(const WrinkleSpectrum &) = delete;
  WrinkleSpectrum &operator=(const WrinkleSpectrum &) = delete;

  int nx() const { return nx_; }
  int ny() const { return ny_; }

  // Number of independent modes except (0, 0): the rows of the spectrum.
  int nmodes() const
  {
    int n = 0;
    for (int ix = 0; ix < nx_; ++ix)
      for (int ky = 0; ky < nyc_; ++ky)
        if (independent(ix, ky)) ++n;
    return n;
  }

  // Transform h (nx * ny values, x-major) and return the spectrum and the dominant mode.
  WrinkleResult analyse(const std::vector<double> &h, double Lx, double Ly)
  {
    if (h.size() != std::size_t(nx_) * ny_) throw std::invalid_argument("wrinkle grid size");
    for (std::size_t c = 0; c < h.size(); ++c) in_[c] = h[c];
    fftw_execute(plan_);
    const double ncell = double(nx_) * ny_;
    WrinkleResult result;
    result.spectrum.reserve(nmodes());
    bool first = true;
    for (int ix = 0; ix < nx_; ++ix)
      for (int ky = 0; ky < nyc_; ++ky) {
        if (!independent(ix, ky)) continue;
        WrinkleMode m;
        m.kx = signed_kx(ix);
        m.ky = ky;
        const double qx = m.kx / Lx, qy = (ny_ > 1) ? m.ky / Ly : 0.0;
        m.wavelength = 1.0 / std::sqrt(qx * qx + qy * qy);    // lambda = 1/|k/L|
        const fftw_complex &H = out_[std::size_t(ix) * nyc_ + ky];
        const double absH = std::hypot(H[0], H[1]);
        // A = 2|H|/N for a mode paired with its conjugate, |H|/N for a self-conjugate one
        const double weight = self_conjugate(ix, ky) ? 1.0 : 2.0;
        m.amplitude = weight * absH / ncell;
        m.power = weight * absH * absH / (ncell * ncell);    // A^2/2 (A^2 self-conjugate)
        if (first || m.amplitude > result.dominant.amplitude) result.dominant = m;
        first = false;
        result.spectrum.push_back(m);
      }
    return result;
  }

 private:
  int nx_, ny_, nyc_;
  double *in_ = nullptr;
  fftw_complex *out_ = nullptr;
  fftw_plan plan_ = nullptr;

  int signed_kx(int ix) const { return ix <= nx_ / 2 ? ix : ix - nx_; }
  bool ky_self_conjugate(int ky) const { return ky == 0 || (ny_ % 2 == 0 && 2 * ky == ny_); }
  bool self_conjugate(int ix, int ky) const
  {
    return ky_self_conjugate(ky) && (ix == 0 || (nx_ % 2 == 0 && 2 * ix == nx_));
  }
  // stored bins that are not the conjugate of another stored bin, and not (0, 0): on the
  // self-conjugate ky columns only kx >= 0 (the negative kx are their conjugates)
  bool independent(int ix, int ky) const
  {
    if (ix == 0 && ky == 0) return false;
    return !ky_self_conjugate(ky) || ix <= nx_ / 2;
  }
};

}    // namespace membrane

#endif
