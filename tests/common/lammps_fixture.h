// SPDX-License-Identifier: GPL-2.0-only
// A small GoogleTest fixture that drives LAMMPS through its C++ library API with the
// MEMBRANE plugin loaded, so that a style test reads as its physics:
//
//   TEST_F(LammpsTest, Something) {
//     commands(R"(units lj
//                atom_style bpm/sphere ...)");
//     run(0);
//     EXPECT_NEAR(thermo("pe"), expected, tol);
//   }
#pragma once

#include <gtest/gtest.h>
#include <mpi.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace membrane_test {

// Path of the plugin under test (compiled in by CMake).
const char *plugin_file();
// Number of styles named membrane/... currently registered by plugins.
int count_membrane_plugins();

class LammpsTest : public ::testing::Test {
 protected:
  void SetUp() override { open(); }
  void TearDown() override { close(); }

  // Create a LAMMPS instance on `comm` and load the plugin. Output goes nowhere unless
  // MEMBRANE_TEST_VERBOSE is set in the environment.
  void open(MPI_Comm comm = MPI_COMM_WORLD);
  void close();
  void reopen(MPI_Comm comm = MPI_COMM_WORLD)
  {
    close();
    open(comm);
  }

  // Run one or more input lines (a multi-line string is split into lines).
  void command(const std::string &line);
  void commands(const std::string &lines);
  void run(long nsteps, const std::string &extra = "");

  // Thermo keyword of the last run (as `lammps_get_thermo`) and equal-style variables.
  double thermo(const std::string &keyword);
  double equal(const std::string &expression);    // evaluates v_ style expression via a variable

  // Per-atom double properties gathered on every rank, ordered by atom ID (1..natoms):
  // name is "x", "v", "f", "torque", "omega", "quat", "radius", "mass" ...
  std::vector<double> gather(const std::string &name, int count);
  long natoms();

  // The text of the LAMMPS error raised by `lines`, or "" when they ran without error.
  std::string error_of(const std::string &lines);

  LAMMPS_NS::LAMMPS *lmp = nullptr;
};

// EXPECT that `lines` raise a LAMMPS error whose text contains `text`.
#define EXPECT_LAMMPS_ERROR(lines, text)                                      \
  do {                                                                        \
    const std::string _msg = error_of(lines);                                 \
    EXPECT_NE(_msg, "") << "expected an error containing '" << (text) << "'"; \
    EXPECT_NE(_msg.find(text), std::string::npos)                             \
        << "error text '" << _msg << "' does not contain '" << (text) << "'"; \
  } while (0)

// Relative difference with an absolute floor, for comparisons of physical quantities.
double rel_diff(double a, double b, double floor = 1e-300);

// The whole text of a file (a LAMMPS log or data file a test wrote), "" if it cannot be read.
std::string file_text(const std::string &path);

}    // namespace membrane_test
