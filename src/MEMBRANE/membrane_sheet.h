/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: membrane/sheet command
   Creates a triangular-lattice membrane of bpm/sphere atoms with
   nearest-neighbour bonds. Geometry: membrane_lattice_kernel.h;
   documentation: doc/membrane_sheet.rst
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(membrane/sheet,MembraneSheet);
// clang-format on
#else

#ifndef LMP_MEMBRANE_SHEET_H
#define LMP_MEMBRANE_SHEET_H

#include "command.h"

#include <vector>

namespace membrane {
class SheetLattice;
}

namespace LAMMPS_NS {

class MembraneSheet : public Command {
 public:
  MembraneSheet(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  struct Args;    // the command's arguments, with their defaults (membrane_sheet.cpp)

  // The steps of command(), in order (as create_atoms.cpp splits its command).
  void check_system();
  Args parse(int narg, char **arg);
  std::vector<double> positions(const Args &args, const membrane::SheetLattice &sheet);
  void warn_if_flat(const Args &args, const std::vector<double> &xyz);
  void check_bond_room(const membrane::SheetLattice &sheet);
  tagint first_free_tag(long nsites);
  std::vector<int> create_sheet_atoms(const Args &args, const std::vector<double> &xyz,
                                      tagint tag_offset);
  void create_sheet_bonds(const Args &args, const membrane::SheetLattice &sheet,
                          const std::vector<int> &local, tagint tag_offset);
  void report(const Args &args, bigint natoms_previous, bigint nbonds_previous);
};

}    // namespace LAMMPS_NS

#endif
#endif
