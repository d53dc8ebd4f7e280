// SPDX-License-Identifier: GPL-2.0-only
// pair_style membrane/contact: a dense random packing gives the same forces, energies and
// virial, and the same short trajectory, on the ranks of this mpirun as serially.
#include "mpi_compare.h"

#include <cstdio>
#include <random>
#include <string>

using membrane_test::MpiCompareTest;
using membrane_test::SnapshotRequest;

namespace {

std::string num(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

constexpr int kAtoms = 600;
constexpr double kSide = 8.0;
constexpr double kRmin = 0.3;
constexpr double kRmax = 0.8;
constexpr unsigned kSeed = 4242;

// Atom IDs independent of the processor count: one create_atoms single per atom
// (positions from a fixed-seed generator), radii set per atom ID, two types.
std::string packing_deck(const std::string &newton)
{
  std::mt19937 gen(kSeed);
  std::uniform_real_distribution<double> pos(0.0, kSide), frac(0.0, 1.0);
  std::string deck = "newton " + newton +
      "\nunits lj\natom_style sphere\nboundary p p p\nregion box block 0 " + num(kSide) + " 0 " +
      num(kSide) + " 0 " + num(kSide) + "\ncreate_box 2 box\n";
  std::string sets;
  for (int i = 1; i <= kAtoms; i++) {
    const int type = i % 4 == 0 ? 2 : 1;
    const double r = kRmin + (kRmax - kRmin) * frac(gen);
    deck += "create_atoms " + std::to_string(type) + " single " + num(pos(gen)) + " " +
        num(pos(gen)) + " " + num(pos(gen)) + "\n";
    sets += "set atom " + std::to_string(i) + " diameter " + num(2 * r) + "\n";
  }
  return deck + sets +
      "pair_style membrane/contact check/overlap no\n"
      "pair_coeff 1 1 hooke 100.0\n"
      "pair_coeff 2 2 hertz 50.0\n"
      "pair_coeff 1 2 hertz 80.0\n"
      "compute epair all pair membrane/contact\n"
      "compute pea all pe/atom pair\n"
      "compute pr all pressure NULL pair\n"
      "thermo_style custom step c_epair c_pr[*]\n";
}

const SnapshotRequest kRequest{
    {{"f", 3}, {"x", 3}},
    {"c_epair", "c_pr[1]", "c_pr[2]", "c_pr[3]", "c_pr[4]", "c_pr[5]", "c_pr[6]"}};

}    // namespace

TEST_F(MpiCompareTest, ContactStaticPackingAgrees)
{
  for (const std::string newton : {"on", "off"}) {
    const std::string deck = packing_deck(newton) + "run 0\n";
    const auto one = serial(deck, kRequest);
    const auto many = parallel(deck, kRequest);
    ASSERT_GT(one.values.at("c_epair"), 0.0);
    for (const auto &[name, value] : one.values)
      EXPECT_NEAR(many.values.at(name), value, 1e-12 * std::abs(value))
          << name << " newton " << newton << " on " << nprocs();
    EXPECT_LT(max_rel_diff(one.atoms.at("f"), many.atoms.at("f")), 1e-12)
        << "newton " << newton << " on " << nprocs();
  }
}

TEST_F(MpiCompareTest, ContactTrajectoryAgrees)
{
  // the overlapping packing relaxes; atoms move across processor boundaries and reneighbour
  const std::string deck = packing_deck("on") +
      "fix nve all nve/sphere\n"
      "timestep 0.002\n"
      "neighbor 0.2 bin\nneigh_modify every 1 delay 0 check yes\n"
      "run 200\n";
  const auto one = serial(deck, kRequest);
  const auto many = parallel(deck, kRequest);
  ASSERT_GT(one.values.at("c_epair"), 0.0);
  // round-off of differently ordered force sums grows along the trajectory
  constexpr double kTrajectoryTol = 1e-9;
  EXPECT_NEAR(many.values.at("c_epair"), one.values.at("c_epair"),
              kTrajectoryTol * one.values.at("c_epair"))
      << "on " << nprocs();
  EXPECT_LT(max_rel_diff(one.atoms.at("x"), many.atoms.at("x")), kTrajectoryTol)
      << "on " << nprocs();
  EXPECT_LT(max_rel_diff(one.atoms.at("f"), many.atoms.at("f")), kTrajectoryTol)
      << "on " << nprocs();
}
