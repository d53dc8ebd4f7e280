// SPDX-License-Identifier: GPL-2.0-only
// compute membrane/wrinkle through LAMMPS: a sheet deformed to a known sinusoid returns its
// wavelength and amplitude (matched grid: exactly; default grid: to the issue's 1%), A/lambda,
// the extents after a compression, axis y and both, a sheet in the xz plane (keyword plane),
// the power spectrum (Parseval), restart keeping the reference
// (newton on/off, restart, data file: tests/reference; error messages: tests/reliability).
#include "beam_decks.h"
#include "lammps_fixture.h"

#include "lammps.h"
#include "library.h"

#include <cmath>
#include <cstdio>
#include <string>

using membrane_test::LammpsTest;

namespace {

constexpr int kNx = 24, kNy = 8;
constexpr double kA = 1.0;
constexpr double kW = kNx * kA;    // width along x: sites at spacing a/2, L = 2 nx (a/2)
constexpr double kAmp = 0.3;
constexpr int kWaves = 3;    // lambda = 8
constexpr double kExact = 1e-9;
constexpr double kIssueTolerance = 0.01;    // the issue's 1%
// beam_sheet writes every row's y with std::to_string (6 decimals): the top row is at
const double kYmax = std::stod(std::to_string((kNy - 1) * std::sqrt(3.0) / 2.0 * kA));
// and the grid of Ny = ny cells along y has the periodic length ny / (ny - 1) * y_max
const double kLy = kNy * kYmax / (kNy - 1);
// the rows are then equally spaced only to 1e-6: a y sinusoid is sampled that well
constexpr double kRowRounding = 1e-6;

std::string sheet_deck()
{
  return membrane_test::beam_box(-5.0, 30.0) + membrane_test::beam_sheet(kNx, kNy, kA, 0.0) +
      "bond_style zero\nbond_coeff *\n"
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n";
}

std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// z = A sin(2 pi k x / W) on every atom (the sheet is flat at z = 0)
std::string sinusoid_x()
{
  return "variable h atom " + num(kAmp) + "*sin(2*PI*" + std::to_string(kWaves) + "*x/" + num(kW) +
      ")\ndisplace_atoms all move 0 0 v_h\n";
}

class WrinkleTest : public LammpsTest {
 protected:
  double out(const std::string &c, int k)
  {
    return equal("c_" + c + "[" + std::to_string(k) + "]");
  }
};

}    // namespace

TEST_F(WrinkleTest, SinusoidOnAMatchedGridIsExact)
{
  commands(sheet_deck() + "compute w all membrane/wrinkle grid " + std::to_string(2 * kNx) + " " +
           std::to_string(kNy) + " axis x\n" + sinusoid_x() +
           "thermo_style custom step c_w[1] c_w[2] c_w[3] c_w[4] c_w[5] c_w[6] c_w[7]\n");
  run(0);
  const double lambda = kW / kWaves;
  EXPECT_NEAR(out("w", 1), lambda, kExact * lambda);
  EXPECT_NEAR(out("w", 2), kAmp, kExact);
  EXPECT_NEAR(out("w", 3), kAmp / lambda, kExact);
  EXPECT_NEAR(out("w", 4), (kNx - 0.5) * kA, kExact);    // projected extents
  EXPECT_NEAR(out("w", 5), kYmax, kExact);
  EXPECT_NEAR(out("w", 6), kW, kExact);     // periodic length L_x = W
  EXPECT_NEAR(out("w", 7), kLy, kExact);    // (Ny cells over (ny-1) dy)
}

TEST_F(WrinkleTest, SinusoidOnTheDefaultGridWithinOnePercent)
{
  commands(sheet_deck() + "compute w all membrane/wrinkle\n" + sinusoid_x() +
           "thermo_style custom step c_w[1] c_w[2] c_w[3]\n");
  run(0);
  const double lambda = kW / kWaves;
  EXPECT_LT(std::fabs(out("w", 1) / lambda - 1.0), kIssueTolerance) << out("w", 1);
  EXPECT_LT(std::fabs(out("w", 2) / kAmp - 1.0), kIssueTolerance) << out("w", 2);
  EXPECT_LT(std::fabs(out("w", 3) / (kAmp / lambda) - 1.0), kIssueTolerance);
}

TEST_F(WrinkleTest, SpectrumRowsAndParseval)
{
  const int n = 2 * kNx;
  commands(sheet_deck() + "compute w all membrane/wrinkle grid " + std::to_string(n) + " 4\n" +
           sinusoid_x() + "thermo_style custom step c_w[1] c_w[3][4]\n");
  run(0);
  // rows k = 1..N/2: [1] kx, [2] ky, [3] wavelength, [4] power; A^2/2 in the row k = 3
  double total = 0.0;
  for (int k = 1; k <= n / 2; k++) {
    const std::string row = "c_w[" + std::to_string(k) + "]";
    EXPECT_EQ(equal(row + "[1]"), k);
    EXPECT_EQ(equal(row + "[2]"), 0.0);
    EXPECT_NEAR(equal(row + "[3]"), kW / k, kExact);
    total += equal(row + "[4]");
  }
  EXPECT_NEAR(equal("c_w[3][4]"), 0.5 * kAmp * kAmp, kExact);
  // Parseval: the mean square of the (zero-mean) sinusoid
  EXPECT_NEAR(total, 0.5 * kAmp * kAmp, kExact);
}

TEST_F(WrinkleTest, ExtentsFollowACompression)
{
  commands(sheet_deck() +
           "compute w all membrane/wrinkle grid 48 8\n"
           "variable dx atom -0.1*x\ndisplace_atoms all move v_dx 0 0\n" +
           "thermo_style custom step c_w[4] c_w[5]\n");
  run(0);
  EXPECT_NEAR(out("w", 4), 0.9 * (kNx - 0.5) * kA, kExact);
  EXPECT_NEAR(out("w", 5), kYmax, kExact);
}

TEST_F(WrinkleTest, AxisYAndBoth)
{
  // axis both on a triangular lattice: Nx = sites per row puts one site in every cell (the
  // rows' half-spacing offset rounds into the same column); a finer Nx leaves alternate
  // cells of a column empty
  commands(sheet_deck() + "compute wy all membrane/wrinkle grid 4 " + std::to_string(kNy) +
           " axis y\n"
           "compute wb all membrane/wrinkle grid " +
           std::to_string(kNx) + " " + std::to_string(kNy) +
           " axis both\n"
           "variable h atom " +
           num(kAmp) + "*cos(2*PI*2*y/" + num(kLy) +
           ")\n"
           "displace_atoms all move 0 0 v_h\n"
           "thermo_style custom step c_wy[1] c_wy[2] c_wb[1] c_wb[2] c_wy[1][2] c_wb[2][2]\n");
  run(0);
  EXPECT_NEAR(out("wy", 1), kLy / 2, kExact);    // lambda = L_y / k, from the reference box
  EXPECT_NEAR(out("wy", 2), kAmp, kRowRounding);
  EXPECT_NEAR(out("wb", 1), kLy / 2, kExact);
  EXPECT_NEAR(out("wb", 2), kAmp, kRowRounding);
  EXPECT_EQ(equal("c_wy[2][1]"), 0.0);    // axis y: kx = 0, ky = k
  EXPECT_EQ(equal("c_wy[2][2]"), 2.0);
  EXPECT_EQ(equal("c_wb[2][1]"), 0.0);    // both: the first rows are kx = 0, ky = 1, 2, ...
  EXPECT_EQ(equal("c_wb[2][2]"), 2.0);
  EXPECT_NEAR(equal("c_wb[2][4]"), 0.5 * kAmp * kAmp, 2 * kAmp * kRowRounding);
}

// The sheet turned into the xz plane (rows along z) and wrinkled along y: with plane xz the
// compute returns what it returns for the same sheet in the xy plane (the matched grid: exact);
// the default plane xy sees no height at all (the wrinkle is an in-plane displacement there).
TEST_F(WrinkleTest, SheetInTheXzPlane)
{
  commands(sheet_deck() + "displace_atoms all rotate 0 0 0 1 0 0 90 units box\n" +
           "compute w all membrane/wrinkle plane xz grid " + std::to_string(2 * kNx) + " " +
           std::to_string(kNy) + " axis x\n" + "compute wxy all membrane/wrinkle grid " +
           std::to_string(2 * kNx) + " " + std::to_string(kNy) + " axis x\n" + "variable h atom " +
           num(kAmp) + "*sin(2*PI*" + std::to_string(kWaves) + "*x/" + num(kW) +
           ")\ndisplace_atoms all move 0 v_h 0\n" +
           "thermo_style custom step c_w[1] c_w[2] c_w[4] c_w[5] c_w[6] c_w[7] c_wxy[2]\n");
  run(0);
  const double lambda = kW / kWaves;
  EXPECT_NEAR(out("w", 1), lambda, kExact * lambda);
  EXPECT_NEAR(out("w", 2), kAmp, kExact);
  EXPECT_NEAR(out("w", 4), (kNx - 0.5) * kA, kExact);    // extents along x and z
  EXPECT_NEAR(out("w", 5), kYmax, kExact);
  EXPECT_NEAR(out("w", 6), kW, kExact);
  EXPECT_NEAR(out("w", 7), kLy, kExact);
  EXPECT_NEAR(out("wxy", 2), 0.0, kExact);
}

// The reference positions come back from the restart file: the sinusoid's amplitude, where a
// new reference reports none.
TEST_F(WrinkleTest, RestartKeepsTheReference)
{
  const std::string file = ::testing::TempDir() + "membrane_wrinkle.restart";
  commands(sheet_deck() + "compute w all membrane/wrinkle grid 48 8\n" + sinusoid_x());
  command("write_restart " + file);
  reopen();
  commands("read_restart " + file +
           "\n"
           "compute w all membrane/wrinkle grid 48 8\n"
           "compute fresh all membrane/wrinkle grid 48 8\n"
           "thermo_style custom step c_w[1] c_w[2] c_fresh[2]\n");
  run(0);
  EXPECT_NEAR(out("w", 1), kW / kWaves, kExact);
  EXPECT_NEAR(out("w", 2), kAmp, kExact);
  EXPECT_NEAR(out("fresh", 2), 0.0, kExact);    // a new reference: no height
  std::remove(file.c_str());
}
