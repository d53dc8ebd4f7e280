"""Catalogue of bad input: every error path of the MEMBRANE styles that a deck can reach.

Each case is a small deck (a W = 4 sheet of the paper's parameters in a cube, 10 steps) with
one section replaced by a bad one. build/lmp runs it as a subprocess (with a timeout); the case
passes when LAMMPS stops with a non-zero exit code, without a signal, printing an ERROR line
that contains the expected text (which names the problem), and no crash report
(Segmentation fault, Abort, backtrace) -- a crash, a hang or an exit without a message fails.
The last cases make runs go unstable (overlap beyond a radius, non-finite beam energy, a
sphere through a wall, a time step too large for the contact stiffness): the message must say
so and point at the time step.

This catalogue is the one home of the styles' error messages: each message is checked here, as
a user meets it, and nowhere in-process (tests/styles checks physics and that legal input is
accepted; CONTRIBUTING.md, step 9).
"""

import re
import subprocess

import pytest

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
    "box_fix": "fix box all membrane/box 1.0e7 size 8.0 7.5 center 0 0 0",
    "damp": "fix damp all membrane/damping 0.5 0.05",
    "computes": "compute bend all membrane/bending\n"
                "compute wrinkle all membrane/wrinkle grid 8 8 axis both",
    "thermo": "thermo_style custom step pe c_bend[1] c_wrinkle[3] f_box[1] f_damp\n"
              "thermo_modify lost error lost/bond error\nthermo 5",
    "run": "run 10",
}

# the box section with two atom types (the sheet uses type 1 only)
TWO_TYPES_BOX = SECTIONS["box"].replace("create_box 1 box", "create_box 2 box")


def deck(**replace):
    text = []
    for name, body in SECTIONS.items():
        body = replace.get(name, body)
        text.append(body)
    return "units lj\nboundary f f f\n" + "\n".join(text) + "\n"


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
     "expects bond_coeff N E nu w h [tether Lmax], got 4 arguments"),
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
    # ---- compute membrane/bending (compute_membrane_bending.cpp)
    ("bending", "threshold_missing", {"computes": "compute bend all membrane/bending threshold"},
     "threshold needs a value"),
    ("bending", "threshold_value", {"computes": "compute bend all membrane/bending threshold x"},
     "Expected floating point parameter instead of 'x'"),
    ("bending", "unknown_keyword", {"computes": "compute bend all membrane/bending cutoff 2"},
     "Unknown compute membrane/bending keyword: cutoff"),
    ("bending", "sites_missing", {"computes": "compute bend all membrane/bending sites"},
     "sites needs a value: all or interior"),
    ("bending", "sites_value", {"computes": "compute bend all membrane/bending sites edge"},
     "sites must be all or interior, not edge"),
    ("bending", "no_interior_site",
     {"sheet": "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
               "create_atoms 1 single 2 0 0\nset type 1 diameter 1.0 density 1.9\n"
               "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 2 3",
      "computes": "compute bend all membrane/bending sites interior",
      "thermo": "thermo_style custom step c_bend[1]"},
     "with sites interior: group all has no interior site"),
    ("bending", "atomic_style",
     {"atom": "atom_style sphere", "sheet": "create_atoms 1 single 0 0 0",
      "box": "region box block -6 6 -6 6 -6 6\ncreate_box 1 box", "bond": "", "comm": "",
      "integrate": "", "box_fix": "", "damp": "",
      "computes": "compute bend all membrane/bending", "thermo": ""},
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
     "axis must be x, y or both, got z"),
    ("wrinkle", "unknown_keyword", {"computes": "compute wrinkle all membrane/wrinkle plane xy"},
     "Unknown compute membrane/wrinkle keyword: plane"),
    ("wrinkle", "2d", {"atom": "dimension 2\nboundary f f p\natom_style bpm/sphere",
                       "box": "region box block -6 6 -6 6 -0.5 0.5\ncreate_box 1 box bond/types 1 "
                              "extra/bond/per/atom 6 extra/special/per/atom 24",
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
    # ---- command membrane/sheet (membrane_sheet.cpp)
    ("sheet", "before_box", {"box": "", "sheet": SECTIONS["sheet"]},
     "membrane/sheet command before simulation box is defined"),
    ("sheet", "arg_count", {"sheet": "membrane/sheet 1"}, "membrane/sheet"),
    ("sheet", "2d", {"atom": "dimension 2\nboundary f f p\natom_style bpm/sphere",
                     "box": "region box block -6 6 -6 6 -0.5 0.5\ncreate_box 1 box bond/types 1 "
                            "extra/bond/per/atom 6 extra/special/per/atom 24"},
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
      "run": "run 10\nwrite_restart tmp.restart\nclear\nread_restart tmp.restart\n"
             "comm_modify vel yes cutoff 2.0\nfix nve all nve/bpm/sphere\n"
             "reset_atoms id sort yes\nrun 10"},
     "atoms carrying beams have other IDs than when the beams' reference state was taken",
     SWAPPED_ENDS),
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
]

# legal input that used to stop: now it runs without an ERROR (issue 17, point 2)
RUNS_CASES = [
    # a static energy evaluation: no integrator, LAMMPS's default lj time step 0.005
    ("pair", "run_0_without_integrator", {"integrate": "", "timestep": "", "run": "run 0"}),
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
