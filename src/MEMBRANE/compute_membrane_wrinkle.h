/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/wrinkle
   Height field of the sheet along the reference normal on a regular grid over
   the reference plane, its FFT (FFTW r2c), the dominant wavelength and
   amplitude, the projected extents and the power spectrum.
   Physics: membrane_wrinkle_kernel.h; documentation: doc/compute_membrane_wrinkle.rst
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(membrane/wrinkle,ComputeMembraneWrinkle);
// clang-format on
#else

#ifndef LMP_COMPUTE_MEMBRANE_WRINKLE_H
#define LMP_COMPUTE_MEMBRANE_WRINKLE_H

#include "compute.h"

namespace membrane {
class WrinkleSpectrum;
}

namespace LAMMPS_NS {

class ComputeMembraneWrinkle : public Compute {
 public:
  ComputeMembraneWrinkle(class LAMMPS *, int, char **);
  ~ComputeMembraneWrinkle() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  enum class Axis { first, second, both };    // of the plane's two axes (x, y for plane xy)
  Axis axis;
  int plane[2];                   // the plane's axes (0 x, 1 y, 2 z): xy, xz or yz
  int normal;                     // the third axis, the plane's normal
  int ngrid[2];                   // cells along the plane's two axes (keyword grid)
  int nfft[2];                    // the transformed grid: (Nx, 1), (Ny, 1) or (Nx, Ny)
  double ref_lo[2], ref_hi[2];    // reference bounding box of the group along the plane's axes
  double period[2];               // periodic lengths L_x, L_y of the grid
  char *id_fix;
  class FixStoreAtom *fix;
  membrane::WrinkleSpectrum *spectrum;
  double result[7];
  bigint analysed_step;
  bool warned_plane;    // the reference sheet is not in the plane (once)

  void reference_box();
  void analyse();
};

}    // namespace LAMMPS_NS

#endif
#endif
