# SPDX-License-Identifier: GPL-2.0-only
"""Catalogue of bad input: every error path of the MEMBRANE styles that a deck can reach.

Each case is a small deck (a W = 4 sheet of the paper's parameters in a cube, 10 steps) with
one section replaced by a bad one. build/lmp runs it as a subprocess (with a timeout); the case
passes when LAMMPS stops with a non-zero exit code, without a signal, printing an ERROR line
that contains the expected text (which names the problem), and no crash report
(Segmentation fault, Abort, backtrace) -- a crash, a hang or an exit without a message fails.
The last cases make runs go unstable (overlap beyond a radius, non-finite beam energy, a
sphere through a wall, a time step too large for the contact stiffness): the message must say
so and point at the time step.

This catalogue is the one home of the styles' error and warning messages: each message is
checked here, as a user meets it, and nowhere in-process (tests/styles checks physics and that
legal input is accepted; CONTRIBUTING.md, step 9). The last tests read the messages from the
sources and fail for one that has no row here (or no reason in UNREACHABLE).
"""

import re
import subprocess

import pytest
from conftest import SOURCE

SECTIONS = {
    "atom": "atom_style bpm/sphere",
    "box": "region box block -6 6 -6 6 -6 6\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24",
    "sheet": "membrane/sheet 1 1 shape square 4 spacing 1.0 diameter 1.0 mass 1.0 "
             "noise 0.05 seed 4928 center 0 0 0",
    "bond": "bond_style membrane/beam\nbond_coeff * 5.0e3 0.333333 1.0 1.0",
    "pair": "pair_style membrane/contact\npair_coeff * * hooke 1.0e7",
    "comm": "special_bonds lj 1.0 1.0 1.0 coul 1.0 1.0 1.0\ncomm_modify vel yes cutoff 2.0",
    "timestep": "timestep 1.0e-4",
    "integrate": "fix nve all nve/bpm/sphere",
    "box_fix": "fix box all membrane/box 1.0e7 size 8.0 7.99 center 0 0 0",
    "damp": "fix damp all membrane/damping 0.5 0.05",
    "computes": "compute bend all membrane/bending\n"
                "compute wrinkle all membrane/wrinkle grid 8 8 axis both",
    "thermo": "thermo_style custom step pe c_bend[1] c_wrinkle[3] f_box[1] f_damp\n"
              "thermo_modify lost error lost/bond error\nthermo 5",
    "run": "run 10",
}

# the box section with two atom types (the sheet uses type 1 only)
TWO_TYPES_BOX = SECTIONS["box"].replace("create_box 1 box", "create_box 2 box")
# a 2d simulation: the atom and box sections (periodic along z, as LAMMPS requires)
TWO_D = {"atom": "dimension 2\nboundary f f p\natom_style bpm/sphere",
         "box": SECTIONS["box"].replace("-6 6 -6 6 -6 6", "-6 6 -6 6 -0.5 0.5")}
# a bonded partner removed before the run: atom 6 of the sheet, its bonds left in place
# (not the atom of the largest ID, whose map entry LAMMPS keeps; CONTRIBUTING.md, step 9)
DELETE_PARTNER = "group one id 6\ndelete_atoms group one bond no"
LOST_BONDS = "thermo 5\nthermo_modify lost/bond ignore"
# the base deck run, written to a restart file and read back (with what a restart does not keep)
RESTARTED = ("run 10\nwrite_restart tmp.restart\nclear\nread_restart tmp.restart\n"
             "comm_modify vel yes cutoff 2.0\nfix nve all nve/bpm/sphere\n")
# one sphere at the origin instead of the sheet
ONE_SPHERE = "create_atoms 1 single 0 0 0\nset type 1 diameter 1.0 density 1.9"
# one atom of an atomic style (no bonds), nothing else but a compute
ATOMIC = {"atom": "atom_style sphere", "sheet": "create_atoms 1 single 0 0 0",
          "box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box", "bond": "", "comm": "",
          "integrate": "", "box_fix": "", "damp": "", "thermo": ""}


def deck(**replace):
    text = []
    for name, body in SECTIONS.items():
        body = replace.get(name, body)
        text.append(body)
    return "units lj\nboundary f f f\n" + "\n".join(text) + "\n"


# the box section with fix membrane/fire after it (its keywords follow)
FIRE = SECTIONS["box_fix"] + "\nfix fire all membrane/fire"

# (style, id, sections replaced, expected text in the ERROR line)
CASES = [
    # ---- bond_style membrane/beam (bond_membrane_beam.cpp)
    ("bond", "theory_value", {"bond": "bond_style membrane/beam theory bernoulli\n"
                                      "bond_coeff * 5e3 0.3 1 1"},
     "theory must be euler or timoshenko, not bernoulli"),
    ("bond", "theory_missing", {"bond": "bond_style membrane/beam theory"},
     "bond_style membrane/beam theory"),
    ("bond", "every_zero", {"bond": "bond_style membrane/beam every 0\n"
                                    "bond_coeff * 5e3 0.3 1 1"},
     "every must be a number of steps >= 1, not 0"),
    ("bond", "every_missing", {"bond": "bond_style membrane/beam every"},
     "bond_style membrane/beam every"),
    ("bond", "unknown_keyword", {"bond": "bond_style membrane/beam stiff 2\n"
                                         "bond_coeff * 5e3 0.3 1 1"},
     "Unknown bond_style membrane/beam keyword stiff"),
    ("bond", "coeff_count", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1"},
     "expects bond_coeff N E nu w h [tether Lmax] [plastic sigma_y [hardening H]], got 4 "
     "arguments"),
    ("bond", "coeff_type_range", {"bond": "bond_style membrane/beam\nbond_coeff 2 5e3 0.3 1 1"},
     "Numeric index 2 is out of bounds"),
    ("bond", "E_negative", {"bond": "bond_style membrane/beam\nbond_coeff * -5e3 0.3 1 1"},
     "Young's modulus E must be > 0"),
    ("bond", "nu_range", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.5 1 1"},
     "Poisson ratio nu must be in (-1, 0.5)"),
    ("bond", "w_zero", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 0 1"},
     "section width w must be > 0"),
    ("bond", "h_zero", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 0"},
     "section thickness h must be > 0"),
    ("bond", "coeff_keyword", {"bond": "bond_style membrane/beam\n"
                                       "bond_coeff * 5e3 0.3 1 1 tethered 2"},
     "Unknown bond_coeff membrane/beam keyword tethered"),
    ("bond", "plastic_zero", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 plastic 0"},
     "yield stress sigma_y of plastic must be > 0 (pressure units), got 0"),
    ("bond", "plastic_missing", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 plastic"},
     "bond_coeff membrane/beam plastic"),
    ("bond", "hardening_negative",
     {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 plastic 10 hardening -0.1"},
     "hardening H must be >= 0 (a fraction of E; 0: perfectly plastic), got -0.1"),
    ("bond", "hardening_without_plastic",
     {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 hardening 0.1"},
     "hardening H needs plastic sigma_y before it"),
    # a type made plastic after the first run: the bonds' rows have no room for its state
    ("bond", "plastic_after_first_run",
     {"run": "run 0\nbond_coeff * 5.0e3 0.333333 1.0 1.0 plastic 10\nrun 10"},
     "a bond type became plastic after the first run"),
    # a plastic type made elastic (bond_coeff or fix adapt): its plastic strains would be dropped
    ("bond", "plastic_made_elastic",
     {"bond": "bond_style membrane/beam\nbond_coeff * 5.0e3 0.333333 1.0 1.0 plastic 10",
      "run": "run 0\nbond_coeff * 5.0e3 0.333333 1.0 1.0\nrun 10"},
     "bond type 1 is elasto-plastic and its yield stress is now 0"),
    # the /omp beam on two threads without a pair style: LAMMPS would not sum the threads' forces
    ("bond", "omp_threads_without_pair",
     {"atom": "package omp 2\nsuffix omp\natom_style bpm/sphere", "pair": "",
      "comm": "special_bonds lj 1.0 1.0 1.0 coul 1.0 1.0 1.0\ncomm_modify vel yes cutoff 2.0"},
     "Bond style membrane/beam/omp on 2 threads needs a pair style that computes"),
    ("bond", "tether_zero", {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 tether 0"},
     "tether length Lmax must be > 0"),
    ("bond", "tether_below_rest_length",
     {"bond": "bond_style membrane/beam\nbond_coeff * 5e3 0.3 1 1 tether 0.9"},
     "Lmax must exceed every rest length"),
    # the same when the tether is shortened after the references were taken (init_style)
    ("bond", "tether_shortened", {"run": "run 0\nbond_coeff * 5.0e3 0.333333 1.0 1.0 tether 0.9\n"
                                         "run 10"},
     "Lmax must exceed every rest length"),
    ("bond", "tether_reached", {"bond": "bond_style membrane/beam\n"
                                        "bond_coeff * 5.0e3 0.333333 1.0 1.0 tether 1.2",
                                "run": "run 0\ngroup one id 1\n"
                                       "displace_atoms one move -0.3 0 0 units box\nrun 10"},
     "reached its tether length 1.2"),
    ("bond", "atom_style_bond",
     {"atom": "atom_style bond",
      "sheet": "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\nmass 1 1.0\n"
               "create_bonds single/bond 1 1 2",
      "pair": "pair_style zero 1.0\npair_coeff * *", "integrate": "", "box_fix": "",
      "damp": "", "computes": "", "thermo": "thermo_style custom step pe"},
     "requires atom style bpm/sphere (per-atom quat, radius, omega and torque)"),
    ("bond", "E_not_a_number", {"bond": "bond_style membrane/beam\nbond_coeff * abc 0.3 1 1"},
     "Expected floating point parameter instead of 'abc'"),
    ("bond", "comm_vel_no", {"comm": "special_bonds lj 1 1 1 coul 1 1 1\ncomm_modify cutoff 2.0"},
     "requires comm_modify vel yes"),
    ("bond", "bpm_sphere_1", {"atom": "atom_style bpm/sphere 1"},
     "not bpm/sphere 1"),
    ("bond", "atoms_coincide", {"sheet": SECTIONS["sheet"] + "\nset atom 2 x -1.5 y -1.5 z 0"
                                         "\nset atom 1 x -1.5 y -1.5 z 0",
                                "pair": "pair_style membrane/contact check/overlap no\n"
                                        "pair_coeff * * hooke 1e7"},
     "of a bond are at the same place"),
    # a non-finite state reaches the beam: LAMMPS itself stops on non-finite positions
    # ("Non-numeric atom coords - simulation unstable", domain.cpp), so the beam's guard is met
    # by a non-finite quaternion (from an overflowed angular velocity in a real blow-up)
    ("bond", "non_finite_energy", {"run": "run 0\nvariable big atom 1e300*1e300\n"
                                          "variable nan atom v_big-v_big\n"
                                          "set atom 1 quat 0 0 1 v_nan\nrun 10"},
     "non-finite energy for the bond"),
    ("bond", "non_finite_reference",
     {"sheet": SECTIONS["sheet"] + "\nvariable big atom 1e300*1e300"
               "\nvariable nan atom v_big-v_big\nset atom 1 quat 0 0 1 v_nan"},
     "has a zero or non-finite quaternion"),
    # an integrator that does not rotate the quaternions: the beams would see no rotation
    # (membrane_checks.cpp, issue 17)
    ("bond", "integrator_nve_sphere", {"integrate": "fix nve all nve/sphere"},
     "fix nve (style nve/sphere) integrates 16 atoms that carry beams without rotating their "
     "quaternions"),
    ("bond", "integrator_nve", {"integrate": "fix nve all nve"},
     "fix nve (style nve) integrates 16 atoms that carry beams"),
    ("bond", "integrator_nvt_sphere", {"integrate": "fix nve all nvt/sphere temp 1e-3 1e-3 0.1"},
     "fix nve (style nvt/sphere) integrates 16 atoms that carry beams"),
    ("bond", "integrator_second_fix", {"integrate": "group half id <= 8\ngroup rest id > 8\n"
                                                    "fix nve half nve/bpm/sphere\n"
                                                    "fix nve2 rest nve/sphere"},
     "fix nve2 (style nve/sphere) integrates 8 atoms that carry beams"),
    # a partner of a bond gone before the references are taken (store_data)
    ("bond", "partner_missing", {"timestep": "timestep 1.0e-4\n" + DELETE_PARTNER,
                                 "computes": "", "thermo": LOST_BONDS},
     "Bond style membrane/beam: atom 6 of a bond is missing"),
    # ---- pair_style membrane/contact (pair_membrane_contact.cpp)
    ("pair", "unknown_keyword", {"pair": "pair_style membrane/contact cutoff 2\n"
                                         "pair_coeff * * hooke 1e7"},
     "takes only the keyword check/overlap yes|no, got cutoff"),
    ("pair", "check_overlap_missing", {"pair": "pair_style membrane/contact check/overlap"},
     "check/overlap"),
    ("pair", "check_overlap_value", {"pair": "pair_style membrane/contact check/overlap maybe\n"
                                             "pair_coeff * * hooke 1e7"},
     "Expected boolean parameter instead of 'maybe'"),
    ("pair", "coeff_count", {"pair": "pair_style membrane/contact\npair_coeff * * hooke"},
     "pair_coeff expects 4 arguments"),
    ("pair", "coeff_type_range", {"pair": "pair_style membrane/contact\npair_coeff 1 2 hooke 1e7"},
     "Numeric index 2 is out of bounds"),
    ("pair", "mixed_pair_unset",
     {"box": TWO_TYPES_BOX,
      "pair": "pair_style membrane/contact\npair_coeff 1 1 hooke 1e7\npair_coeff 2 2 hertz 1e7"},
     "coefficients for type pair 1 2 are not set (no mixing rule)"),
    ("pair", "law", {"pair": "pair_style membrane/contact\npair_coeff * * linear 1e7"},
     "unknown contact law 'linear' (expected hooke or hertz)"),
    ("pair", "stiffness_negative", {"pair": "pair_style membrane/contact\n"
                                            "pair_coeff * * hooke -1e7"},
     "hooke stiffness Y must be >= 0"),
    ("pair", "unset_pair", {"box": TWO_TYPES_BOX,
                            "pair": "pair_style membrane/contact\npair_coeff 1 1 hooke 1e7"},
     "All pair coeffs are not set"),    # LAMMPS's own check comes first (see the report)
    ("pair", "no_radius", {"atom": "atom_style bond", "sheet": "create_atoms 1 single 0 0 0\n"
                                                             "mass 1 1.0",
                           "bond": "bond_style zero\nbond_coeff *",
                           "integrate": "fix nve all nve", "box_fix": "", "damp": "",
                           "computes": "", "thermo": ""},
     "requires atoms with a radius"),
    ("pair", "timestep_too_large", {"timestep": "timestep 1.0e-3"},
     "time step 0.001 is too large for contact stiffness"),
    # Hertz contacts are checked too, at their stiffest: 2 E* sqrt(R* r) = 7.1e6 here (issue 17)
    ("pair", "timestep_too_large_hertz", {"pair": "pair_style membrane/contact\n"
                                                  "pair_coeff * * hertz 1.0e7",
                                          "timestep": "timestep 1.0e-3"},
     "time step 0.001 is too large for contact stiffness 7.07"),
    ("pair", "overlap_beyond_radius", {"sheet": SECTIONS["sheet"] + "\nset atom 1 x 0.3 y 0.2 z 0"
                                                "\nset atom 2 x 0.35 y 0.2 z 0",
                                       "computes": "", "thermo": "thermo 5"},
     "more than the smaller radius"),
    # ---- fix membrane/damping (fix_membrane_damping.cpp)
    ("damping", "arg_count", {"damp": "fix damp all membrane/damping 0.5"},
     "expects 2 arguments (gamma_t gamma_r), got 1"),
    ("damping", "gamma_t_negative", {"damp": "fix damp all membrane/damping -0.5 0.05"},
     "gamma_t must be >= 0"),
    ("damping", "gamma_r_negative", {"damp": "fix damp all membrane/damping 0.5 -0.05"},
     "gamma_r must be >= 0"),
    ("damping", "gamma_r_needs_omega",
     {"atom": "atom_style bond", "sheet": "create_atoms 1 single 0 0 0\nmass 1 1.0",
      "bond": "bond_style zero\nbond_coeff *", "pair": "pair_style zero 1.0\npair_coeff * *",
      "integrate": "fix nve all nve", "box_fix": "", "computes": "", "thermo": ""},
     "gamma_r > 0 requires atoms with omega, torque and radius"),
    ("damping", "no_mass",
     {"atom": "atom_style bond", "sheet": "create_atoms 1 single 0 0 0",
      "bond": "bond_style zero\nbond_coeff *", "pair": "pair_style zero 1.0\npair_coeff * *",
      "integrate": "", "box_fix": "", "damp": "fix damp all membrane/damping 0.5 0",
      "computes": "", "thermo": ""},
     "Not all per-type masses are set"),    # LAMMPS's own check comes first
    # ---- fix membrane/nve (fix_membrane_nve.cpp)
    ("nve", "damp_negative", {"integrate": "fix nve all membrane/nve damp -5 0.5"},
     "damp gamma_t gamma_r must be >= 0, got -5 0.5"),
    ("nve", "rotate_value", {"integrate": "fix nve all membrane/nve rotate euler"},
     "rotate must be richardson, cayley or exact, got 'euler'"),
    ("nve", "disc_3d", {"integrate": "fix nve all membrane/nve disc"},
     "disc requires a 2d simulation"),
    ("nve", "keyword", {"integrate": "fix nve all membrane/nve dump 5 0.5"},
     "Unknown fix membrane/nve keyword 'dump'"),
    ("nve", "atom_style",
     {"atom": "atom_style sphere", "sheet": "create_atoms 1 single 0 0 0", "bond": "",
      "box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box", "comm": "",
      "integrate": "fix nve all membrane/nve", "box_fix": "", "damp": "", "computes": "",
      "thermo": ""},
     "requires atoms with quat, omega, torque, radius and per-atom mass"),
    ("nve", "respa", {"integrate": "fix nve all membrane/nve\nrun_style respa 2 2"},
     "does not support run_style respa"),
    ("nve", "point_particle",
     {"integrate": "fix nve all membrane/nve\nset atom 3 diameter 0.0",
      "computes": "", "thermo": "thermo 5"},
     "requires extended particles: atom 3 has radius 0"),
    # ---- fix membrane/fire (fix_membrane_fire.cpp)
    ("fire", "needs_value", {"box_fix": FIRE + " ftol"}, "keyword ftol needs a value"),
    ("fire", "ftol_negative", {"box_fix": FIRE + " ftol -1"},
     "ftol must be >= 0, got -1"),
    ("fire", "ttol_negative", {"box_fix": FIRE + " ttol -1"},
     "ttol must be >= 0, got -1"),
    ("fire", "positive", {"box_fix": FIRE + " finc 0"}, "finc must be > 0, got 0"),
    ("fire", "alpha0_one", {"box_fix": FIRE + " alpha0 1.5"},
     "alpha0 must be < 1, got 1.5"),
    ("fire", "falpha_above_one", {"box_fix": FIRE + " falpha 1.1"},
     "falpha must be <= 1, got 1.1"),
    ("fire", "finc_below_one", {"box_fix": FIRE + " finc 0.9"},
     "finc must be >= 1, got 0.9"),
    ("fire", "fdec_one", {"box_fix": FIRE + " fdec 1"}, "fdec must be < 1, got 1"),
    ("fire", "delay_negative", {"box_fix": FIRE + " delay -1"},
     "delay must be >= 0, got -1"),
    ("fire", "maxneg_negative", {"box_fix": FIRE + " maxneg -1"},
     "maxneg must be >= 0 (0: no limit), got -1"),
    ("fire", "keyword", {"box_fix": FIRE + " tol 1"},
     "Unknown fix membrane/fire keyword 'tol'"),
    ("fire", "tmax_below_one", {"box_fix": FIRE + " tmax 0.5"},
     "needs tmin <= 1 <= tmax"),
    ("fire", "atom_style",
     {"atom": "atom_style atomic", "sheet": "create_atoms 1 single 0 0 0\nmass 1 1.0",
      "bond": "", "box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box", "comm": "",
      "integrate": "fix nve all nve", "box_fix": "fix fire all membrane/fire", "damp": "",
      "pair": "", "computes": "", "thermo": ""},
     "requires atoms with omega and torque"),
    ("fire", "respa", {"box_fix": "fix fire all membrane/fire\nrun_style respa 2 2",
                       "thermo": "thermo 5"},
     "does not work with run_style respa"),
    ("fire", "beams_every", {"bond": "bond_style membrane/beam every 3\n"
                                     "bond_coeff * 5.0e3 0.333333 1.0 1.0",
                             "box_fix": FIRE + ""},
     "does not work with bond_style membrane/beam every 3"),
    ("fire", "no_integrator", {"integrate": "", "box_fix": FIRE + ""},
     "needs a time integrator of its atoms"),
    # ---- fix membrane/box (fix_membrane_box.cpp)
    ("box", "arg_count", {"box_fix": "fix box all membrane/box"}, "fix membrane/box"),
    ("box", "Yw_zero", {"box_fix": "fix box all membrane/box 0 size 8 7.5"},
     "wall stiffness Yw must be > 0"),
    ("box", "size_missing", {"box_fix": "fix box all membrane/box 1e7 size"},
     "fix membrane/box size"),
    ("box", "size_X1_missing", {"box_fix": "fix box all membrane/box 1e7 size 8"},
     "fix membrane/box size"),
    ("box", "size_negative", {"box_fix": "fix box all membrane/box 1e7 size 8 -1"},
     "size X0 X1 must be > 0"),
    ("box", "rate_missing", {"box_fix": "fix box all membrane/box 1e7 rate 8"},
     "fix membrane/box rate"),
    ("box", "rate_X0", {"box_fix": "fix box all membrane/box 1e7 rate 0 -0.1"},
     "rate X0 must be > 0"),
    ("box", "pressure_missing", {"box_fix": "fix box all membrane/box 1e7 pressure 1 8"},
     "fix membrane/box pressure"),
    ("box", "pressure_P", {"box_fix": "fix box all membrane/box 1e7 pressure 0 8 1"},
     "pressure P must be > 0"),
    ("box", "pressure_X0", {"box_fix": "fix box all membrane/box 1e7 pressure 1 0 1"},
     "pressure X0 must be > 0"),
    ("box", "pressure_tau", {"box_fix": "fix box all membrane/box 1e7 pressure 1 8 0"},
     "pressure tau must be > 0"),
    ("box", "center_missing", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 center 0 0"},
     "fix membrane/box center"),
    ("box", "wall_missing", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 wall"},
     "fix membrane/box wall"),
    ("box", "wall_law", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 wall soft"},
     "wall law must be hooke or hertz, got soft"),
    ("box", "unknown_keyword", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 speed 1"},
     "Unknown fix membrane/box keyword: speed"),
    ("box", "no_mode", {"box_fix": "fix box all membrane/box 1e7 center 0 0 0"},
     "needs exactly one of the keywords size, rate, pressure; got 0"),
    ("box", "two_modes", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 rate 8 -1"},
     "needs exactly one of the keywords size, rate, pressure; got 2"),
    ("box", "no_radius",
     {"atom": "atom_style bond", "sheet": "create_atoms 1 single 0 0 0\nmass 1 1.0",
      "bond": "bond_style zero\nbond_coeff *", "pair": "pair_style zero 1.0\npair_coeff * *",
      "integrate": "fix nve all nve", "damp": "", "computes": "",
      "thermo": "thermo_style custom step f_box[1]"},
     "requires atoms with a radius"),
    ("box", "variable_missing", {"box_fix": "fix box all membrane/box 1e7 size v_nosuch"},
     "Variable nosuch for fix membrane/box size does not exist"),
    ("box", "variable_not_equal", {"box_fix": "variable side atom x\n"
                                              "fix box all membrane/box 1e7 size v_side"},
     "Variable side for fix membrane/box size is not equal-style"),
    ("box", "X_not_positive", {"box_fix": "variable side equal 0\n"
                                          "fix box all membrane/box 1e7 size v_side"},
     "side length X = 0 at step 0 must be > 0"),
    ("box", "cube_outside_domain", {"box_fix": "fix box all membrane/box 1e7 size 14 13"},
     "extends outside the simulation box"),
    ("box", "sphere_through_wall", {"box_fix": "fix box all membrane/box 1e7 size 8 2 "
                                               "center 0 0 0", "run": "run 10"},
     "went through the wall"),
    ("box", "center_after_shrink_wrapped_run",
     {"atom": "boundary f f s\natom_style bpm/sphere", "box_fix": "",
      "thermo": "thermo_style custom step pe\nthermo 5",
      "run": "run 0\nfix box all membrane/box 1e7 size 8 7.5\nrun 10"},
     "needs the center keyword when defined after a run with a shrink-wrapped boundary"),
    # the cube smaller than the sheet at the start: nothing went through a wall (issue 17)
    ("box", "cube_smaller_than_sheet", {"box_fix": "fix box all membrane/box 1e7 size 3 3"},
     "the cube starts smaller than the sheet: side 3 at step 0, but the atoms of group all"),
    ("box", "respa", {"run": "run_style respa 2 2 pair 1 bond 1\nrun 10"},
     "does not support run_style respa"),
    # shape sphere: the spherical shell (issue 30, item 7)
    ("box", "shape_missing", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 shape"},
     "fix membrane/box shape"),
    ("box", "shape_value", {"box_fix": "fix box all membrane/box 1e7 size 8 7.5 shape ball"},
     "shape must be cube or sphere, got ball"),
    # the W = 4 sheet's corner centres are at rho = 2.18: outside a shell of D = 4 (R_s = 2)
    ("box", "shell_smaller_than_sheet",
     {"box_fix": "fix box all membrane/box 1e7 size 4 4 shape sphere center 0 0 0"},
     "the spherical shell starts smaller than the sheet: diameter 4 at step 0"),
    ("box", "sphere_through_shell", {"box_fix": "fix box all membrane/box 1e7 size 8 2 "
                                                "shape sphere center 0 0 0", "run": "run 10"},
     "is on or outside the spherical shell"),
    ("box", "shell_outside_domain",
     {"box_fix": "fix box all membrane/box 1e7 size 14 13 shape sphere"},
     "shell [-7, 7] along x at step 0 extends outside the simulation box"),
    ("box", "hertz_shell_not_larger_than_a_sphere",
     {"sheet": ONE_SPHERE, "computes": "", "thermo": "thermo 5",
      "box_fix": "fix box all membrane/box 1e7 size 0.9 0.9 wall hertz shape sphere"},
     "the shell's diameter D = 0.9 at step 0 must exceed the largest sphere diameter 1"),
    ("box", "restart_other_shape",
     {"run": RESTARTED + "fix box all membrane/box 1.0e7 size 8.0 7.99 center 0 0 0 "
                         "shape sphere\nrun 10"},
     "the restart file was written with shape cube, not sphere"),
    ("box", "2d", {**TWO_D, "sheet": ONE_SPHERE,
                   "computes": "", "thermo": "thermo 5"},
     "Fix membrane/box requires a 3d simulation"),
    ("box", "triclinic", {"box": SECTIONS["box"].replace("block -6 6 -6 6 -6 6",
                                                         "prism -6 6 -6 6 -6 6 0.5 0 0"),
                          "sheet": ONE_SPHERE,
                          "computes": "", "thermo": "thermo 5"},
     "Fix membrane/box requires an orthogonal box"),
    # ---- compute membrane/bending (compute_membrane_bending.cpp)
    ("bending", "threshold_missing", {"computes": "compute bend all membrane/bending threshold"},
     "threshold needs a value"),
    ("bending", "threshold_value", {"computes": "compute bend all membrane/bending threshold x"},
     "Expected floating point parameter instead of 'x'"),
    ("bending", "unknown_keyword", {"computes": "compute bend all membrane/bending cutoff 2"},
     "Unknown compute membrane/bending keyword: cutoff"),
    ("bending", "sites_missing", {"computes": "compute bend all membrane/bending sites"},
     "sites needs a value: all, interior or bulk D"),
    ("bending", "sites_value", {"computes": "compute bend all membrane/bending sites edge"},
     "sites must be all, interior or bulk D, not edge"),
    ("bending", "bulk_distance_missing",
     {"computes": "compute bend all membrane/bending sites bulk"},
     "sites bulk needs a distance D"),
    ("bending", "bulk_distance_negative",
     {"computes": "compute bend all membrane/bending sites bulk -1.0"},
     "sites bulk distance -1 must be >= 0"),
    ("bending", "bulk_without_box",
     {"box_fix": "", "computes": "compute bend all membrane/bending sites bulk 2.0",
      "thermo": "thermo_style custom step c_bend[1]"},
     "Compute membrane/bending bend with sites bulk needs a fix membrane/box"),
    ("bending", "bulk_two_boxes",
     {"box_fix": SECTIONS["box_fix"] + "\nfix box2 all membrane/box 1.0e7 size 9.0 9.0",
      "computes": "compute bend all membrane/bending sites bulk 2.0",
      "thermo": "thermo_style custom step c_bend[1]"},
     "2 fixes membrane/box are defined; name the one whose walls count with the keyword box ID"),
    ("bending", "bulk_box_not_found",
     {"computes": "compute bend all membrane/bending sites bulk 2.0 box damp",
      "thermo": "thermo_style custom step c_bend[1]"},
     "Compute membrane/bending box damp: no fix membrane/box with this ID"),
    ("bending", "box_without_bulk", {"computes": "compute bend all membrane/bending box box"},
     "box box is only used with sites bulk D"),
    ("bending", "box_missing", {"computes": "compute bend all membrane/bending sites bulk 2 box"},
     "box needs the ID of a fix membrane/box"),
    ("bending", "no_interior_site",
     {"sheet": "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
               "create_atoms 1 single 2 0 0\nset type 1 diameter 1.0 density 1.9\n"
               "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 2 3",
      "computes": "compute bend all membrane/bending sites interior",
      "thermo": "thermo_style custom step c_bend[1]"},
     "with sites interior: group all has no interior site"),
    ("bending", "atomic_style",
     {**ATOMIC, "computes": "compute bend all membrane/bending"},
     "requires bonded atoms"),
    ("bending", "group_without_bonds", {"computes": "group none empty\n"
                                                    "compute bend none membrane/bending",
                                        "thermo": "thermo_style custom step c_bend[1]"},
     "group none has no bonded atoms"),
    ("bending", "no_opposite_bonds",
     {"sheet": "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
               "set type 1 diameter 1.0 density 1.9\ncreate_bonds single/bond 1 1 2",
      "computes": "compute bend all membrane/bending",
      "thermo": "thermo_style custom step c_bend[1]"},
     "found no pair of opposite bonds"),
    # the compute's store (a fix of its own) removed by the user
    ("bending", "store_removed", {"run": "run 0\nunfix bend_MEMBRANE_BENDING_STORE\nrun 10"},
     "Could not find compute membrane/bending fix with ID bend_MEMBRANE_BENDING_STORE"),
    # one atom bonded to 65 others (a sphere of random atoms, no sheet)
    ("bending", "too_many_partners",
     {"box": SECTIONS["box"].replace("extra/bond/per/atom 6 extra/special/per/atom 24",
                                     "extra/bond/per/atom 70 extra/special/per/atom 80"),
      "sheet": "create_atoms 1 single 0 0 0\nregion ball sphere 0 0 0 2.9 side in\n"
               "create_atoms 1 random 65 4928 ball\nset type 1 diameter 0.1 density 1.9\n"
               "group centre id 1\ngroup others id > 1\npair_style zero 3.5\npair_coeff * *\n"
               "create_bonds many centre others 1 0.0 3.0",
      "bond": "bond_style zero\nbond_coeff *", "pair": "", "comm": "comm_modify vel yes",
      "box_fix": "", "damp": "", "computes": "compute bend all membrane/bending",
      "thermo": "thermo_style custom step c_bend[1]", "run": "run 0"},
     "Compute membrane/bending: atom 1 has 65 bonded partners, more than 64"),
    ("bending", "partner_missing", {"thermo": "thermo_style custom step c_bend[1]\n" + LOST_BONDS,
                                    "run": "run 0\n" + DELETE_PARTNER + "\nrun 10"},
     "bonded partner 6 of atom 7 is missing on this processor"),
    # an atom created after the run that found the pairs, read before the next run
    ("bending", "new_atom_before_a_run", {"run": "run 0\ncreate_atoms 1 single 3 3 3\n"
                                                 "set atom 17 diameter 1.0 density 1.9\n"
                                                 "write_dump all custom tmp.dump id c_bend"},
     "used before a run set it up (atom 17 has no pairs yet): run 0 first"),
    # ---- compute membrane/wrinkle (compute_membrane_wrinkle.cpp)
    ("wrinkle", "grid_missing", {"computes": "compute wrinkle all membrane/wrinkle grid 8"},
     "grid needs Nx Ny"),
    ("wrinkle", "grid_small", {"computes": "compute bend all membrane/bending\n"
                                           "compute wrinkle all membrane/wrinkle grid 1 8"},
     "grid must be at least"),
    ("wrinkle", "grid_value", {"computes": "compute wrinkle all membrane/wrinkle grid a 8"},
     "Expected integer parameter instead of 'a'"),
    ("wrinkle", "axis_missing", {"computes": "compute wrinkle all membrane/wrinkle axis"},
     "axis needs x, y or both"),
    ("wrinkle", "axis_value", {"computes": "compute wrinkle all membrane/wrinkle axis z"},
     "axis must be x, y or both (the axes of plane xy), got z"),
    # the axes are those of the plane (issue 31): y is the normal of plane xz
    ("wrinkle", "axis_not_in_plane",
     {"computes": "compute wrinkle all membrane/wrinkle axis y plane xz"},
     "axis must be x, z or both (the axes of plane xz), got y"),
    ("wrinkle", "plane_missing", {"computes": "compute wrinkle all membrane/wrinkle plane"},
     "plane needs xy, xz or yz"),
    ("wrinkle", "plane_value", {"computes": "compute wrinkle all membrane/wrinkle plane zx"},
     "plane must be xy, xz or yz, got zx"),
    ("wrinkle", "unknown_keyword", {"computes": "compute wrinkle all membrane/wrinkle normal z"},
     "Unknown compute membrane/wrinkle keyword: normal"),
    ("wrinkle", "2d", {**TWO_D,
                       "sheet": "", "bond": "", "pair": "", "comm": "", "integrate": "",
                       "box_fix": "", "damp": "",
                       "computes": "compute wrinkle all membrane/wrinkle", "thermo": ""},
     "Compute membrane/wrinkle requires 3d"),
    ("wrinkle", "empty_group", {"computes": "group none empty\n"
                                            "compute wrinkle none membrane/wrinkle",
                                "thermo": "thermo_style custom step c_wrinkle[1]"},
     "group none has no atoms"),
    ("wrinkle", "no_extent", {"computes": "group line id 1\n"
                                          "compute wrinkle line membrane/wrinkle",
                              "thermo": "thermo_style custom step c_wrinkle[1]"},
     "has no reference extent along x"),
    ("wrinkle", "store_removed", {"run": "run 0\nunfix wrinkle_MEMBRANE_WRINKLE_STORE\nrun 10"},
     "Could not find compute membrane/wrinkle fix with ID wrinkle_MEMBRANE_WRINKLE_STORE"),
    # ---- compute membrane/strain (compute_membrane_strain.cpp)
    ("strain", "unknown_keyword", {"computes": "compute strain all membrane/strain cutoff 2",
                                   "thermo": "thermo 5"},
     "Unknown compute membrane/strain keyword: cutoff"),
    ("strain", "atomic_style",
     {**ATOMIC, "computes": "compute strain all membrane/strain"},
     "Compute membrane/strain requires bonded atoms"),
    ("strain", "other_bond_style",
     {"bond": "bond_style harmonic\nbond_coeff * 100 1.0", "integrate": "fix nve all nve/sphere",
      "computes": "compute strain all membrane/strain",
      "thermo": "thermo_style custom step c_strain[1]\nthermo 5"},
     "requires bond_style membrane/beam (alone or in bond_style hybrid)"),
    ("strain", "partner_missing", {"computes": "compute strain all membrane/strain",
                                   "thermo": "thermo_style custom step c_strain[1]\n" + LOST_BONDS,
                                   "run": "run 0\n" + DELETE_PARTNER + "\nrun 10"},
     "bond partner 6 of atom 2 is missing (raise comm_modify cutoff)"),
    # ---- compute membrane/plastic (compute_membrane_plastic.cpp)
    ("plastic", "unknown_keyword", {"computes": "compute ep all membrane/plastic threshold 2",
                                    "thermo": "thermo 5"},
     "Unknown compute membrane/plastic keyword: threshold"),
    ("plastic", "atomic_style",
     {**ATOMIC, "computes": "compute ep all membrane/plastic"},
     "Compute membrane/plastic requires bonded atoms"),
    ("plastic", "other_bond_style",
     {"bond": "bond_style harmonic\nbond_coeff * 100 1.0", "integrate": "fix nve all nve/sphere",
      "computes": "compute ep all membrane/plastic",
      "thermo": "thermo_style custom step c_ep[1]\nthermo 5"},
     "Compute membrane/plastic requires bond_style membrane/beam (alone or in bond_style hybrid)"),
    ("plastic", "partner_missing", {"computes": "compute ep all membrane/plastic",
                                    "thermo": "thermo_style custom step c_ep[1]\n" + LOST_BONDS,
                                    "run": "run 0\n" + DELETE_PARTNER + "\nrun 10"},
     "Compute membrane/plastic: bond partner 6 of atom 2 is missing (raise comm_modify cutoff)"),
    # ---- command membrane/sheet (membrane_sheet.cpp)
    ("sheet", "before_box", {"box": "", "sheet": SECTIONS["sheet"]},
     "membrane/sheet command before simulation box is defined"),
    ("sheet", "arg_count", {"sheet": "membrane/sheet 1"}, "membrane/sheet"),
    ("sheet", "2d", TWO_D,
     "membrane/sheet requires a 3d simulation"),
    ("sheet", "triclinic", {"box": "region box prism -6 6 -6 6 -6 6 1 0 0\ncreate_box 1 box "
                                   "bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24"},
     "membrane/sheet does not support triclinic boxes"),
    ("sheet", "atom_style", {"atom": "atom_style sphere",
                             "box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box"},
     "membrane/sheet requires atom_style bpm/sphere"),
    ("sheet", "no_ids", {"atom": "atom_modify id no\natom_style bpm/sphere"},
     "Atom IDs must be used for molecular systems"),    # LAMMPS's own check comes first
    ("sheet", "atom_type", {"sheet": "membrane/sheet 2 1 shape square 4"},
     "atom type 2 is out of range (1-1)"),
    ("sheet", "bond_type", {"sheet": "membrane/sheet 1 2 shape square 4"},
     "bond type 2 is out of range (1-1)"),
    ("sheet", "shape_missing_value", {"sheet": "membrane/sheet 1 1 shape square"},
     "membrane/sheet shape"),
    ("sheet", "shape_kind", {"sheet": "membrane/sheet 1 1 shape hexagon 4"},
     "shape must be square or disc, not hexagon"),
    ("sheet", "spacing_missing", {"sheet": "membrane/sheet 1 1 shape square 4 spacing"},
     "membrane/sheet spacing"),
    ("sheet", "diameter_missing", {"sheet": "membrane/sheet 1 1 shape square 4 diameter"},
     "membrane/sheet diameter"),
    ("sheet", "diameter_zero", {"sheet": "membrane/sheet 1 1 shape square 4 diameter 0"},
     "diameter must be > 0"),
    ("sheet", "density_missing", {"sheet": "membrane/sheet 1 1 shape square 4 density"},
     "membrane/sheet density"),
    ("sheet", "density_zero", {"sheet": "membrane/sheet 1 1 shape square 4 density 0"},
     "density must be > 0"),
    ("sheet", "mass_missing", {"sheet": "membrane/sheet 1 1 shape square 4 mass"},
     "membrane/sheet mass"),
    ("sheet", "mass_zero", {"sheet": "membrane/sheet 1 1 shape square 4 mass -1"},
     "mass must be > 0"),
    ("sheet", "noise_missing", {"sheet": "membrane/sheet 1 1 shape square 4 noise 0.1 seed"},
     "membrane/sheet noise"),
    ("sheet", "noise_no_seed", {"sheet": "membrane/sheet 1 1 shape square 4 noise 0.1 s 5"},
     "noise expects 'noise A seed S'"),
    ("sheet", "noise_negative", {"sheet": "membrane/sheet 1 1 shape square 4 noise -0.1 seed 5"},
     "noise amplitude must be >= 0"),
    ("sheet", "seed_zero", {"sheet": "membrane/sheet 1 1 shape square 4 noise 0.1 seed 0"},
     "noise seed must be > 0"),
    ("sheet", "center_missing", {"sheet": "membrane/sheet 1 1 shape square 4 center 0 0"},
     "membrane/sheet center"),
    ("sheet", "unknown_keyword", {"sheet": "membrane/sheet 1 1 shape square 4 color red"},
     "Unknown membrane/sheet keyword: color"),
    ("sheet", "no_shape", {"sheet": "membrane/sheet 1 1 spacing 1.0"},
     "requires the keyword 'shape square W' or 'shape disc R'"),
    ("sheet", "spacing_zero", {"sheet": "membrane/sheet 1 1 shape square 4 spacing 0"},
     "spacing must be > 0"),
    ("sheet", "size_zero", {"sheet": "membrane/sheet 1 1 shape disc 0"},
     "disc radius R must be > 0"),
    ("sheet", "square_below_spacing", {"sheet": "membrane/sheet 1 1 shape square 0.5"},
     "square side W = 0.5 must be >= the spacing 1"),
    ("sheet", "density_and_mass", {"sheet": "membrane/sheet 1 1 shape square 4 density 1 mass 1"},
     "takes either density or mass, not both"),
    ("sheet", "outside_box", {"sheet": "membrane/sheet 1 1 shape square 20"},
     "the sheet extends outside the simulation box"),
    # an atom of ID 2^31 - 17 (read_data add) leaves no room for 16 new IDs (smallbig tagint)
    ("sheet", "ids_exhausted",
     {"atom": "atom_style bpm/sphere\natom_modify map hash",
      "sheet": "create_atoms 1 single 5 5 5\nset type 1 diameter 1.0 density 1.9\n"
               "write_data tmp.data\ndelete_atoms group all\nread_data tmp.data add 2147483630 0\n"
               + SECTIONS["sheet"]},
     "membrane/sheet: new atom IDs would exceed the largest atom ID"),
    ("sheet", "bonds_per_atom", {"box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box "
                                        "bond/types 1 extra/bond/per/atom 2 "
                                        "extra/special/per/atom 24"},
     "needs room for"),
    ("sheet", "after_restart", {"sheet": SECTIONS["sheet"] + "\n" + SECTIONS["bond"] +
                                "\n" + SECTIONS["comm"] +
                                "\nwrite_restart tmp.restart\nclear\nread_restart tmp.restart\n"
                                + SECTIONS["sheet"]},
     "Cannot use membrane/sheet after reading restart file"),
]

CRASH = re.compile(r"Segmentation fault|Aborted|core dumped|Backtrace|signal \d+|"
                   r"terminate called|free\(\)|double free|stack smashing", re.I)


def lammps_errors(out):
    """LAMMPS's ERROR lines ("ERROR: ..." or "ERROR on proc N: ..."); not the lines Open MPI's
    runtime adds after MPI_Abort, such as "[host:pid] ... ORTE_ERROR_LOG: Data unpack would
    read past end of buffer" (seen once in CI after error->one)."""
    return [line for line in out.splitlines() if line.lstrip().startswith("ERROR")]


@pytest.mark.parametrize("style,name,replace,expected", CASES,
                         ids=[f"{c[0]}-{c[1]}" if isinstance(c, tuple) else
                              f"{c.values[0]}-{c.values[1]}" for c in CASES])
def test_bad_input_stops_with_a_message(lmp, tmp_path, style, name, replace, expected):
    text = deck(**replace)
    (tmp_path / "in.bad").write_text(text)
    try:
        proc = subprocess.run([lmp, "-in", "in.bad", "-log", "none"], cwd=tmp_path,
                              capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{style}/{name}: hung (> 120 s)\n{text}")
    out = proc.stdout + proc.stderr
    assert proc.returncode >= 0, f"killed by signal {-proc.returncode}\n{out[-3000:]}\n{text}"
    assert proc.returncode != 0, f"exit 0: the bad input was accepted\n{out[-3000:]}\n{text}"
    errors = lammps_errors(out)
    assert errors, f"exit {proc.returncode} without an ERROR line\n{out[-3000:]}\n{text}"
    assert any(expected in l for l in errors), \
        f"ERROR does not name the problem (expected {expected!r}):\n" + "\n".join(errors)
    assert not CRASH.search(out), f"crash report in the output\n{out[-3000:]}"


# ---- legal input that is probably wrong: a WARNING, printed once, and the run goes on
# (style, id, sections replaced, expected text in the WARNING line[, an ERROR the physics of the
# trap may then lead to])
# Renumbering the turned sheet swaps the ends of every beam: each end then gets the other's
# reference frame, turned by 180 degrees, which the exact-angle beam cannot measure
SWAPPED_ENDS = "non-finite energy for the bond"
WARNING_CASES = [
    # the beams' reference state is the current shape (membrane_checks.cpp)
    ("bond", "reference_after_step_0", {"timestep": "timestep 1.0e-4\nreset_timestep 100"},
     "takes the beams' reference state at step 100, not 0"),
    ("bond", "reference_while_moving", {"run": "velocity all set 0.01 0 0\nrun 10"},
     "takes the beams' reference state while 16 atoms carrying beams move"),
    # the sheet turned by 180 degrees, so that the spatial sort of reset_atoms renumbers it; the
    # computes keep atom IDs of their own (the pairs of compute membrane/bending): left out
    ("bond", "reset_atoms_id_after_reference",
     {"sheet": SECTIONS["sheet"] + "\ndisplace_atoms all rotate 0 0 0 0 0 1 180 units box",
      "computes": "", "thermo": "thermo 5", "run": "run 0\nreset_atoms id sort yes\nrun 10"},
     "atoms carrying beams have other IDs than when the beams' reference state was taken",
     SWAPPED_ENDS),
    # the same after a restart: reset_atoms id calls init before the run, the record of the IDs
    # must be read from the restart file then
    ("bond", "reset_atoms_id_after_restart",
     {"sheet": SECTIONS["sheet"] + "\ndisplace_atoms all rotate 0 0 0 0 0 1 180 units box",
      "computes": "", "thermo": "thermo 5",
      "run": RESTARTED + "reset_atoms id sort yes\nrun 10"},
     "atoms carrying beams have other IDs than when the beams' reference state was taken",
     SWAPPED_ENDS),
    # LAMMPS's default special_bonds (lj 0 for bonded neighbours) with the contact pair style:
    # the contacts of the beams' two spheres are dropped (membrane_checks.cpp); two runs, one
    # warning
    ("bond", "bonded_contacts_dropped",
     {"comm": "comm_modify vel yes cutoff 2.0", "run": "run 5\nrun 5"},
     "pair style membrane/contact drops the contacts of every beam's two spheres"),
    # the sheet turned into the xz plane, the compute left at its default plane xy
    # (compute_membrane_wrinkle.cpp); two runs, one warning
    ("wrinkle", "sheet_not_in_plane",
     {"sheet": SECTIONS["sheet"] + "\ndisplace_atoms all rotate 0 0 0 1 0 0 90 units box",
      "run": "run 5\nrun 5"},
     "the reference sheet spreads 2.59808 along z (the normal of plane xy) but"),
    # compute membrane/bending defined on a curved sheet (compute_membrane_bending.cpp)
    ("bending", "reference_not_flat",
     {"sheet": SECTIONS["sheet"] + "\nvariable zf atom 0.5*x*x\nset group all z v_zf"},
     "the reference lattice (the positions when the compute was defined) is not a flat sheet"),
    # a flat sheet in a box that shrink-wraps along z (membrane_sheet.cpp); no run: LAMMPS
    # would stop at its neighbor bins
    ("sheet", "flat_in_shrink_wrapped_z",
     {"atom": "boundary f f s\natom_style bpm/sphere",
      "sheet": "membrane/sheet 1 1 shape square 4 spacing 1.0 diameter 1.0 mass 1.0 "
               "center 0 0 0", "run": ""},
     "the sheet is flat (thickness 0 along z) and the box shrink-wraps along z (boundary s)"),
    # body z along the bonds (a sheet without noise turned so that body z is x)
    ("bond", "frame_fallback",
     {"sheet": "membrane/sheet 1 1 shape square 4 spacing 1.0 diameter 1.0 mass 1.0 "
               "center 0 0 0\nset group all quat 0 1 0 90"},
     "the two ends' body z axes have no mean perpendicular to the bond, so the thickness "
     "direction e3 fell back to a Cartesian axis"),
    ("bond", "frame_tilted", {"sheet": SECTIONS["sheet"] + "\nset atom 6 quat 1 0 0 45"},
     "an end's body z axis is more than 30 degrees from the beam's thickness direction e3"),
    # the sheet stretched by 1.8 after the references were taken (checked every 100 steps)
    ("bond", "stretched_past_self_avoidance",
     {"comm": SECTIONS["comm"].replace("cutoff 2.0", "cutoff 3.5"),
      "run": "run 0\nvariable xs atom 1.8*x\nvariable ys atom 1.8*y\n"
             "set group all x v_xs y v_ys\nrun 100"},
     "a beam without tether is stretched by more than sqrt(3) - 1 of its rest length "
     "(strain 0.8)"),
    # the cube from 8 to 7.5 in the 10 steps: 0.025 per step, the base deck's 7.99 0.0005
    ("box", "walls_too_fast",
     {"box_fix": "fix box all membrane/box 1.0e7 size 8.0 7.5 center 0 0 0"},
     "walls moved 0.025 in one timestep at step 1, more than 0.01 of the smallest radius 0.5"),
    # a ramp meant over three chunks, fixed by the first plain run to its 5 steps (issue 31)
    ("box", "ramp_ended_by_first_run", {"run": "run 5\nrun 5\nrun 5"},
     "the size ramp from X0 = 8 to X1 = 7.99 ended at step 5 with the first run"),
    ("box", "restart_other_mode",
     {"run": RESTARTED + "fix box all membrane/box 1.0e7 rate 7.99 -0.01 center 0 0 0\nrun 10"},
     "Fix membrane/box box: the restart file was written in another mode"),
    ("box", "restart_other_ramp",
     {"run": RESTARTED + "fix box all membrane/box 1.0e7 size 8.0 7.95 center 0 0 0\nrun 10"},
     "continuing the ramp of the restart file from X0 = 8 to X1 = 7.99 (not 8 to 7.95)"),
    # discs (2d) and spheres in one group, damped by one fix
    ("damping", "two_inertias",
     {**TWO_D, "sheet": "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 2 0 0\n"
                        "set type 1 diameter 1.0 density 1.9",
      "bond": "bond_style zero\nbond_coeff *", "box_fix": "", "computes": "",
      "thermo": "thermo 5",
      "integrate": "group first id 1\ngroup second id 2\nfix nve first nve/bpm/sphere disc\n"
                   "fix nve2 second nve/bpm/sphere"},
     "Two integrators (fix nve/bpm/sphere or membrane/nve) of one group use moments of inertia 0.5 m r^2 and 0.4 m r^2"),
    # omega*dt between 1 and 2 for the stiffest contact
    ("pair", "timestep_poorly_resolved", {"timestep": "timestep 3.0e-4"},
     "time step 0.0003 resolves the stiffest contact poorly (omega*dt = 1.34)"),
]

# legal input that used to stop: now it runs without an ERROR (issue 17, point 2)
RUNS_CASES = [
    # a static energy evaluation: no integrator, LAMMPS's default lj time step 0.005
    ("pair", "run_0_without_integrator", {"integrate": "", "timestep": "", "run": "run 0"}),
    # an elasto-plastic sheet in the base deck's crumple
    ("bond", "plastic_beams_run",
     {"bond": "bond_style membrane/beam\nbond_coeff * 5.0e3 0.333333 1.0 1.0 plastic 10 hardening 0.05"}),
    ("pair", "minimize_with_default_timestep",
     {"integrate": "", "timestep": "", "box_fix": "", "damp": "",
      "thermo": "thermo_style custom step pe c_bend[1]",
      "run": "min_style fire\nminimize 0 1e-8 20 200"}),
]


def run_deck(lmp, tmp_path, text):
    (tmp_path / "in.deck").write_text(text)
    proc = subprocess.run([lmp, "-in", "in.deck", "-log", "none"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    return proc, proc.stdout + proc.stderr


def test_base_deck_runs_without_the_warnings(lmp, tmp_path):
    """The deck every case starts from is correct: none of the warnings below fires on it."""
    proc, out = run_deck(lmp, tmp_path, deck())
    assert proc.returncode == 0, out[-3000:]
    fired = [l for l in out.splitlines() if "WARNING" in l
             and any(c[3] in l for c in WARNING_CASES)]
    assert not fired, "\n".join(fired)


def test_chunked_ramp_with_start_stop_does_not_warn(lmp, tmp_path):
    """The idiom the ramp warning points to (doc/fix_membrane_box.rst): every chunk names the
    whole schedule, run N start S stop E, and the ramp spans the three chunks silently."""
    text = deck(thermo=SECTIONS["thermo"] + "\nthermo_style custom step f_box[1]",
                run="run 5 start 0 stop 15\nrun 5 start 0 stop 15\nrun 5 start 0 stop 15")
    proc, out = run_deck(lmp, tmp_path, text)
    assert proc.returncode == 0, out[-3000:]
    assert "size ramp" not in out, out[-3000:]
    assert re.search(r"^\s*15\s+7\.99\s*$", out, re.M), "the ramp did not end at step 15"
    assert re.search(r"^\s*5\s+7\.99666", out, re.M), "X at step 5 is not a third of the ramp"


@pytest.mark.parametrize("case", WARNING_CASES, ids=[f"{c[0]}-{c[1]}" for c in WARNING_CASES])
def test_probably_wrong_input_warns_once(lmp, tmp_path, case):
    style, name, replace, expected = case[:4]
    then = case[4] if len(case) > 4 else None
    text = deck(**replace)
    proc, out = run_deck(lmp, tmp_path, text)
    errors = lammps_errors(out)
    if proc.returncode != 0:    # only the ERROR the trap leads to, after the warning
        assert then and errors and all(then in l for l in errors), \
            f"{style}/{name}: exit {proc.returncode}\n{out[-3000:]}\n{text}"
        assert out.index(expected) < out.index(then), "the ERROR came before the WARNING"
    hits = [l for l in out.splitlines() if "WARNING" in l and expected in l]
    assert len(hits) == 1, (f"{style}/{name}: expected one WARNING with {expected!r}, got "
                            f"{len(hits)}:\n" + "\n".join(l for l in out.splitlines() if "WARNING" in l)
                            + f"\n{text}")
    assert not CRASH.search(out), f"crash report in the output\n{out[-3000:]}"


@pytest.mark.parametrize("style,name,replace", RUNS_CASES, ids=[f"{c[0]}-{c[1]}" for c in RUNS_CASES])
def test_legal_input_runs(lmp, tmp_path, style, name, replace):
    text = deck(**replace)
    proc, out = run_deck(lmp, tmp_path, text)
    errors = lammps_errors(out)
    assert proc.returncode == 0 and not errors, f"{style}/{name}: exit {proc.returncode}\n" \
                                                + "\n".join(errors or out.splitlines()[-20:])


# ---- completeness: every message of the glue has its row

# the sources of each style's messages (CASES' first column)
STYLE_SOURCES = {
    "bond": ("bond_membrane_beam.cpp", "bond_membrane_beam_omp.cpp", "membrane_checks.cpp"),
    "pair": ("pair_membrane_contact.cpp",),
    "damping": ("fix_membrane_damping.cpp", "membrane_checks.cpp"),
    "nve": ("fix_membrane_nve.cpp",),
    "fire": ("fix_membrane_fire.cpp",),
    "box": ("fix_membrane_box.cpp",),
    "bending": ("compute_membrane_bending.cpp",),
    "wrinkle": ("compute_membrane_wrinkle.cpp",),
    "strain": ("compute_membrane_strain.cpp",),
    "plastic": ("compute_membrane_plastic.cpp",),
    "sheet": ("membrane_sheet.cpp",),
}

# messages no deck reaches, each with the reason (the start of the message -> why)
UNREACHABLE = {
    "Compute membrane/bending {} with sites bulk used before fix membrane/box {} placed its walls":
        "the global values are computed at a run's thermo output, after the fixes' setup placed "
        "the walls (or the restart file gave their side); between runs LAMMPS hands a variable "
        "the last values or stops on a compute that is not current",
    "Fix membrane/fire {}: more than {} steps in a row with P <= 0":
        "after each P <= 0 step v = omega = 0, so the next step's power is dt (f^2/m + t^2/I) "
        ">= 0 unless the force vanishes (then the criterion holds first) or the step is unstable; "
        "no deck reaches it deterministically",
    "Incorrect args for bond coefficients":
        "utils::bounds stops on an empty type range first (the check the stock styles keep)",
    "Incorrect args for pair coefficients":
        "utils::bounds stops on an empty type range first (the check the stock styles keep)",
    "Fix membrane/damping requires per-atom or per-type masses":
        "every atom style has one of them; LAMMPS stops first on unset masses (damping/no_mass)",
    "Pair membrane/contact: invalid contact law":
        "only a corrupted restart file has a law other than hooke or hertz",
    "membrane/sheet requires atom IDs":
        "LAMMPS stops first: molecular systems need atom IDs (sheet/no_ids)",
    "membrane/sheet created":
        "a consistency check of the site count across sub-domains (no input makes it differ)",
    "New bond exceeded bonds per atom limit":
        "the room check before it (sheet/bonds_per_atom) stops first",
}

ERROR_CALL = re.compile(r'error->(all|one|warning)\s*\(\s*FLERR\s*,\s*((?:"(?:[^"\\]|\\.)*"\s*)+)')
WILDCARD = None    # a {} field of a message template


def templates(kinds):
    """{(source file, message template)} of the error->all/one or error->warning calls."""
    found = set()
    for path in sorted((SOURCE / "src" / "MEMBRANE").glob("*.cpp")):
        for kind, literals in ERROR_CALL.findall(path.read_text()):
            if kind in kinds:
                text = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', literals))
                found.add((path.name, text.replace('\\"', '"')))
    return found


def literal_chars(template, text):
    """The most characters of `text` matched by literal characters of `template` when `text` is
    a substring of an instance of it, a field standing for a word without whitespace; -1 when
    it is not (an NFA over the template's characters, every position a start)."""
    tokens = []
    for piece in re.split(r"(\{[^{}]*\})", template):
        tokens.extend([WILDCARD] if re.fullmatch(r"\{[^{}]*\}", piece) else piece)
    n = len(tokens)

    def skip_fields(states):
        for i in range(n):
            if i in states and tokens[i] is WILDCARD:
                states[i + 1] = max(states.get(i + 1, -1), states[i])
        return states

    states = skip_fields({i: 0 for i in range(n + 1)})
    for c in text:
        step = {}
        for i, lit in states.items():
            if i < n and tokens[i] is WILDCARD and not c.isspace():
                step[i] = max(step.get(i, -1), lit)
            elif i < n and tokens[i] == c:
                step[i + 1] = max(step.get(i + 1, -1), lit + 1)
        states = skip_fields(step)
        if not states:
            return -1
    return max(states.values())


def covered(cases, every):
    """The templates of ``every`` (from :func:`templates`) that the rows name: among a row's
    style's messages, the one that matches its expected text with the most literal characters
    (at least 8 and half of the text); a text that fits two messages equally (or is LAMMPS's
    own message) names none."""
    by_file = {}
    for name, text in every:
        by_file.setdefault(name, []).append(text)
    hits = set()
    for case in cases:
        style, expected = case[0], case[3]
        scored = [(literal_chars(t, expected), f, t) for f in STYLE_SOURCES[style]
                  for t in by_file.get(f, [])]
        best = max((s for s, _, _ in scored), default=-1)
        if best < max(8, len(expected) // 2):
            continue
        top = [(f, t) for s, f, t in scored if s == best]
        if len(top) == 1:
            hits.add(top[0])
    return hits


def test_the_matcher_tells_messages_apart():
    """literal_chars: a text is found across fields, not across words, and not without its
    literal characters."""
    template = "Fix x: atom {} is outside (side {}) at step {}"
    assert literal_chars(template, "atom 17 is outside (side 3.5)") == len("atom  is outside (side )")
    assert literal_chars(template, "atom 17 18 is outside") == -1    # a field is one word
    assert literal_chars(template, "atom 17 is inside") == -1
    assert literal_chars("Unknown keyword: {}", "keyword: cutoff") == len("keyword: ")


def test_every_style_source_has_a_style():
    """A new source file with messages gets its style in STYLE_SOURCES."""
    files = {f for f, _ in templates(("all", "one", "warning"))}
    mapped = {f for sources in STYLE_SOURCES.values() for f in sources}
    assert files <= mapped, f"add to STYLE_SOURCES: {sorted(files - mapped)}"


@pytest.mark.parametrize("kinds,cases", [(("all", "one"), CASES), (("warning",), WARNING_CASES)],
                         ids=["errors", "warnings"])
def test_every_message_has_a_row(kinds, cases):
    """Every error->all/one message of the glue has a row in CASES naming it, every warning one
    in WARNING_CASES (CONTRIBUTING.md, step 9), or an entry in UNREACHABLE that says why no
    deck reaches it; an UNREACHABLE entry that a row covers, or that names no message, is
    stale."""
    every = templates(kinds)
    hits = covered(cases, every)
    exempt = {(f, t) for f, t in every if any(t.startswith(u) for u in UNREACHABLE)}
    missing = sorted(every - hits - exempt)
    assert not missing, "messages without a row:\n" + "\n".join(f"{f}: {t}" for f, t in missing)
    assert not hits & exempt, f"UNREACHABLE but covered by a row: {sorted(hits & exempt)}"


def test_every_unreachable_entry_names_a_message():
    every = templates(("all", "one", "warning"))
    stale = [u for u in UNREACHABLE if not any(t.startswith(u) for _, t in every)]
    assert not stale, f"UNREACHABLE entries without a message in src/MEMBRANE: {stale}"
