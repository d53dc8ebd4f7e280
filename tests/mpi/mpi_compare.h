// SPDX-License-Identifier: GPL-2.0-only
// Run one deck serially (rank 0, MPI_COMM_SELF) and in parallel (MPI_COMM_WORLD) and
// return what each gave, gathered by atom ID on every rank.
#pragma once

#include "lammps_fixture.h"

#include <map>
#include <string>
#include <vector>

namespace membrane_test {

struct Snapshot {
  std::map<std::string, std::vector<double>> atoms;    // per-atom arrays by name, ID order
  std::map<std::string, double> values;                // equal-style expressions
};

struct SnapshotRequest {
  std::vector<std::pair<std::string, int>> atoms;    // e.g. {"f", 3}, {"torque", 3}
  std::vector<std::string> values;                   // e.g. "pe", "f_damp"
};

class MpiCompareTest : public LammpsTest {
 protected:
  void SetUp() override {}
  // Runs `deck` on `comm` (ranks outside it skip) and broadcasts the result from world rank 0.
  Snapshot snapshot(MPI_Comm comm, const std::string &deck, const SnapshotRequest &request);
  Snapshot serial(const std::string &deck, const SnapshotRequest &request);
  Snapshot parallel(const std::string &deck, const SnapshotRequest &request)
  {
    return snapshot(MPI_COMM_WORLD, deck, request);
  }
  static int nprocs();
  // Largest relative difference over all entries (scale: the largest magnitude of `a`).
  static double max_rel_diff(const std::vector<double> &a, const std::vector<double> &b);
};

}    // namespace membrane_test
