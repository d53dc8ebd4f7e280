// The same decks on the ranks of this mpirun and serially on rank 0 agree.
#include "mpi_compare.h"

#include <string>

using membrane_test::MpiCompareTest;
using membrane_test::SnapshotRequest;

namespace {

// Atoms with IDs that do not depend on the processor count (create_atoms on a region
// numbers atoms processor by processor): one create_atoms single per site of an n^3 grid.
std::string grid_atoms(int n, double spacing)
{
  std::string lines;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      for (int k = 0; k < n; k++)
        lines += "create_atoms 1 single " + std::to_string((i + 0.5) * spacing) + " " +
            std::to_string((j + 0.5) * spacing) + " " + std::to_string((k + 0.5) * spacing) + "\n";
  return lines;
}

// Damped spheres flying across processor boundaries (atoms migrate), no interactions.
const std::string kDampedGas = R"(
units lj
atom_style bpm/sphere
boundary p p p
comm_modify vel yes
region box block 0 8 0 8 0 8
create_box 1 box
)" + grid_atoms(6, 8.0 / 6.0) +
    R"(
set type 1 diameter 1.0
set type 1 mass 1.0
velocity all create 2.0 87287 loop geom
set type 1 omega 1.0 -2.0 0.5
fix nve all nve/bpm/sphere
fix damp all membrane/damping 0.2 0.05
timestep 0.005
run 400
)";

}    // namespace

TEST_F(MpiCompareTest, DampingTallyAndTrajectoryAgree)
{
  const SnapshotRequest request{{{"x", 3}, {"v", 3}, {"omega", 3}},
                                {"f_damp", "f_damp[1]", "f_damp[2]", "ke"}};
  const auto one = serial(kDampedGas, request);
  const auto many = parallel(kDampedGas, request);
  ASSERT_GT(one.values.at("f_damp"), 0.0);
  for (const auto &[name, value] : one.values)
    EXPECT_NEAR(many.values.at(name), value, 1e-12 * std::abs(value)) << name << " on " << nprocs();
  for (const auto &[name, data] : one.atoms)
    EXPECT_LT(max_rel_diff(data, many.atoms.at(name)), 1e-12) << name << " on " << nprocs();
}
