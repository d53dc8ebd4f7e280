/* -*- c++ -*- ----------------------------------------------------------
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

namespace LAMMPS_NS {

class MembraneSheet : public Command {
 public:
  MembraneSheet(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
