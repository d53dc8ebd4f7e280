// SPDX-License-Identifier: GPL-2.0-only
#include "mpi_compare.h"

#include <algorithm>
#include <cmath>

namespace membrane_test {

namespace {

  void bcast_vector(std::vector<double> &v)
  {
    long n = static_cast<long>(v.size());
    MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    v.resize(n);
    MPI_Bcast(v.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }

}    // namespace

Snapshot MpiCompareTest::snapshot(MPI_Comm comm, const std::string &deck,
                                  const SnapshotRequest &request)
{
  Snapshot snap;
  if (comm != MPI_COMM_NULL) {
    open(comm);
    commands(deck);
    for (const auto &[name, count] : request.atoms) snap.atoms[name] = gather(name, count);
    for (const auto &value : request.values) snap.values[value] = equal(value);
    close();
  }
  for (const auto &[name, count] : request.atoms) bcast_vector(snap.atoms[name]);
  for (const auto &value : request.values)
    MPI_Bcast(&snap.values[value], 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return snap;
}

Snapshot MpiCompareTest::serial(const std::string &deck, const SnapshotRequest &request)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return snapshot(me == 0 ? MPI_COMM_SELF : MPI_COMM_NULL, deck, request);
}

int MpiCompareTest::nprocs()
{
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

double MpiCompareTest::max_rel_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size()) return HUGE_VAL;
  double scale = 0.0, diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::fabs(a[i]));
    diff = std::max(diff, std::fabs(a[i] - b[i]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

}    // namespace membrane_test
