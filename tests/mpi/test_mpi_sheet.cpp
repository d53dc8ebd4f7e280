// SPDX-License-Identifier: GPL-2.0-only
// membrane/sheet: the same sheet (IDs, positions with noise, per-atom properties, bond
// topology) on the ranks of this mpirun as serially, for newton_bond on and off and for
// processor grids that cut the sheet across its plane and along it.
#include "mpi_compare.h"

#include <string>

using membrane_test::MpiCompareTest;
using membrane_test::SnapshotRequest;

namespace {

// A noisy disc and a square in one box; the disc's plane is the box's mid-plane, where
// the default grids put a sub-domain boundary, so the noise puts its sites on both sides.
std::string sheet_deck(const std::string &newton, const std::string &processors)
{
  return "newton on " + newton + "\n" +
      (processors.empty() ? "" : "processors " + processors + "\n") +
      "units lj\n"
      "atom_style bpm/sphere\n"
      "boundary f f f\n"
      "comm_modify vel yes cutoff 2.5\n"    // no pair style: ghosts for the bonds
      "region box block -12 12 -12 12 -12 12\n"
      "create_box 2 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 24\n"
      "membrane/sheet 1 1 shape disc 9.5 spacing 1.0 density 1.9 noise 0.2 seed 8123\n"
      "membrane/sheet 2 2 shape square 8 spacing 0.9 diameter 0.8 center 2 1 -6 noise 0.3 "
      "seed 77\n"
      "bond_style zero\n"
      "bond_coeff *\n"
      "compute nb all nbond/atom\n"
      "variable six atom c_nb==6\n"
      "compute nbsum all reduce sum c_nb\n"
      "compute nsix all reduce sum v_six\n"
      "compute bl all bond/local dist\n"
      "compute lmin all reduce min c_bl inputs local\n"
      "compute lmax all reduce max c_bl inputs local\n"
      "thermo_style custom step atoms bonds c_nbsum c_nsix c_lmin c_lmax\n"
      "run 0\n";
}

}    // namespace

TEST_F(MpiCompareTest, SheetIsTheSameOnAllRankCountsAndNewtonSettings)
{
  const SnapshotRequest request{{{"x", 3}, {"quat", 4}, {"radius", 1}, {"mass", 1}},
                                {"atoms", "bonds", "c_nbsum", "c_nsix", "c_lmin", "c_lmax"}};
  const auto reference = serial(sheet_deck("on", ""), request);
  ASSERT_GT(reference.values.at("atoms"), 300.0);
  ASSERT_EQ(reference.values.at("c_nbsum"), 2.0 * reference.values.at("bonds"));
  ASSERT_GT(reference.values.at("c_nsix"), 0.0);
  for (const std::string newton : {"on", "off"}) {
    for (const std::string grid : {"", "* * 1", "1 1 *"}) {
      const auto many = parallel(sheet_deck(newton, grid), request);
      // counts and bond statistics exactly, per-atom data bit for bit (ordered by ID)
      for (const auto &[name, value] : reference.values)
        EXPECT_EQ(many.values.at(name), value)
            << name << " newton " << newton << " grid '" << grid << "' on " << nprocs();
      for (const auto &[name, data] : reference.atoms)
        EXPECT_EQ(many.atoms.at(name), data)
            << name << " newton " << newton << " grid '" << grid << "' on " << nprocs();
    }
  }
}
