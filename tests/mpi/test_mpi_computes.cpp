// SPDX-License-Identifier: GPL-2.0-only
// compute membrane/bending, membrane/wrinkle and membrane/strain give the same outputs on 1, 2
// and 4 ranks:
// a folded, wrinkled beam sheet vibrating (atoms migrate, bonds cross sub-domains).
#include "mpi_compare.h"

#include "../common/beam_decks.h"

#include <string>

using membrane_test::MpiCompareTest;
using membrane_test::SnapshotRequest;

namespace {

std::string computes_deck(const std::string &processors)
{
  return (processors.empty() ? "" : "processors " + processors + "\n") +
      membrane_test::beam_box(-4, 20) + membrane_test::beam_sheet(16, 10, 1.0, 0.0) +
      "bond_style membrane/beam\n"
      "bond_coeff 1 5000 0.333333 1.0 0.5\n"
      "set type 1 diameter 1.0\nset type 1 mass 1.0\n"
      "compute b all membrane/bending threshold 0.95\n"
      // the sites at least 3 from the walls of a fixed cube (x walls 2 beyond the sheet)
      "fix box all membrane/box 1.0e3 size 20.0 20.0 center 8 6.5 6.5\n"
      "compute bb all membrane/bending sites bulk 3.0\n"
      "compute w all membrane/wrinkle grid 32 10\n"
      "compute w2 all membrane/wrinkle grid 16 10 axis both\n"
      "compute st all membrane/strain threshold 0.01\n"
      // a wrinkle along x and a fold about the row y = 4 dy
      "variable h atom 0.2*sin(2*PI*2*x/16)+(y>3.5)*(y-3.464102)*0.4\n"
      "displace_atoms all move 0 0 v_h\n"
      "velocity all create 0.5 4928459 loop geom\n"
      "fix nve all nve/bpm/sphere\n"
      "variable pid atom c_b*id\n"
      "compute r all reduce sum c_b v_pid\n"
      "thermo_style custom step c_b[1] c_b[2] c_b[3] c_bb[1] c_bb[2] c_bb[3] c_bb[4] c_w[1] "
      "c_w[2] c_w[4] c_w2[1] c_r[1] "
      "c_r[2] c_st[1] c_st[2] c_st[3] c_st[4]\n"
      "timestep 5e-4\n"
      "run 100\n";
}

}    // namespace

TEST_F(MpiCompareTest, BendingAndWrinkleAgreeOnAllRankCounts)
{
  const SnapshotRequest request{
      {{"x", 3}}, {"c_b[1]",  "c_b[2]", "c_b[3]", "c_bb[1]", "c_bb[2]", "c_bb[3]",   "c_bb[4]",
                   "c_w[1]",  "c_w[2]", "c_w[3]", "c_w[4]",  "c_w[5]",  "c_w[5][4]", "c_w2[1]",
                   "c_w2[2]", "c_r[1]", "c_r[2]", "c_st[1]", "c_st[2]", "c_st[3]"}};
  const auto reference = serial(computes_deck(""), request);
  ASSERT_LT(reference.values.at("c_b[2]"), 0.99);    // the fold is seen
  ASSERT_GT(reference.values.at("c_b[3]"), 0.0);
  // the bulk leaves sites out, and not all of them
  ASSERT_GT(reference.values.at("c_bb[4]"), 0.0);
  ASSERT_LT(reference.values.at("c_bb[4]"), 16.0 * 10.0 - 4.0);
  ASSERT_GT(reference.values.at("c_w[2]"), 0.1);      // the wrinkle is seen
  ASSERT_GT(reference.values.at("c_st[1]"), 0.01);    // beams are stretched, some above 1 %
  ASSERT_GT(reference.values.at("c_st[3]"), 0.0);
  ASSERT_LT(reference.values.at("c_st[3]"), 1.0);
  for (const std::string grid : {"", "* * 1"}) {
    const auto many = parallel(computes_deck(grid), request);
    for (const auto &[name, value] : reference.values)
      EXPECT_NEAR(many.values.at(name), value, 1e-10 * std::abs(value))
          << name << " grid '" << grid << "' on " << nprocs();
  }
}
