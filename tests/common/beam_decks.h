// SPDX-License-Identifier: GPL-2.0-only
// Decks of bonded bpm/sphere atoms for the membrane/beam tests: atoms are created one by
// one (create_atoms single) so their IDs do not depend on the processor count.
#pragma once

#include <cmath>
#include <string>

namespace membrane_test {

// Header of a bpm/sphere deck: units lj, the boundary, comm_modify vel yes and the cubic box
// [lo, hi]^3 made by `create_box 1 box <create_box_extra>`.
inline std::string bpm_box(const std::string &lo, const std::string &hi,
                           const std::string &boundary, const std::string &create_box_extra)
{
  return "units lj\n"
         "atom_style bpm/sphere\n"
         "boundary " +
      boundary +
      "\n"
      "comm_modify vel yes\n"
      "region box block " +
      lo + " " + hi + " " + lo + " " + hi + " " + lo + " " + hi + "\ncreate_box 1 box " +
      create_box_extra + "\n";
}

// Header of a deck with room for beams: bpm/sphere, comm_modify vel yes, 1 bond type.
inline std::string beam_box(double lo, double hi, const std::string &boundary = "f f f")
{
  return bpm_box(std::to_string(lo), std::to_string(hi), boundary,
                 "bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24");
}

// n+1 atoms along x at spacing L0 starting at the origin, bonded in a chain.
inline std::string beam_chain(int n, double L0)
{
  std::string lines;
  for (int i = 0; i <= n; i++)
    lines += "create_atoms 1 single " + std::to_string(i * L0) + " 0 0\n";
  for (int i = 1; i <= n; i++)
    lines += "create_bonds single/bond 1 " + std::to_string(i) + " " + std::to_string(i + 1) + "\n";
  return lines;
}

// A triangular patch of nx by ny sites at spacing a in the xy plane, centred near `c`,
// bonded to nearest neighbours (create_bonds many needs a pair style for its neighbour list).
inline std::string beam_sheet(int nx, int ny, double a, double c = 0.0)
{
  std::string lines;
  const double dy = a * std::sqrt(3.0) / 2.0;
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++)
      lines += "create_atoms 1 single " + std::to_string(c + (i + 0.5 * (j % 2)) * a) + " " +
          std::to_string(c + j * dy) + " 0\n";
  lines += "pair_style zero " + std::to_string(1.5 * a) +
      "\n"
      "pair_coeff * *\n"
      "create_bonds many all all 1 " +
      std::to_string(0.9 * a) + " " + std::to_string(1.1 * a) + "\n";
  return lines;
}

}    // namespace membrane_test
