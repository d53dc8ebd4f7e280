/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/box

   LAMMPS glue for membrane_wall_kernel.h: per step it sets the side X of the
   cube, or the diameter of the spherical shell (ramp, variable, rate or
   pressure control), applies the six wall forces of cube_walls() (or the
   shell's of sphere_wall()) to the atoms of the group at post_force, tallies the
   energy and virial, reduces the wall forces over the ranks and integrates the
   work of the moving walls with wall_work_increment() (trapezoidal in the
   wall force, consistent with velocity Verlet).
------------------------------------------------------------------------- */

#include "fix_membrane_box.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "membrane_wall_kernel.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// the walls warn when one wall moves more than this fraction of the smallest
// radius of the group in one timestep
constexpr double kMaxWallStepFraction = 0.01;

// Domain::boundary codes: 0 periodic, 1 fixed, 2 shrink-wrapped, 3 shrink-wrapped
// with a minimum
constexpr int kBoundaryShrink = 2;
constexpr int kBoundaryShrinkMin = 3;

bool is_shrink_wrapped(int code)
{
  return code == kBoundaryShrink || code == kBoundaryShrinkMin;
}

// restart record's kRsLatched: a ramp latched by run N start S stop E (from 1.5 on; 1: by a
// plain run N, 0: not latched)
constexpr double kRsLatchedByStartStop = 1.5;

// restart record's kRsMode holds mode + kRsShapeStride * shape (the four modes are 0..3, so
// files written before the shape keyword read as the cube)
constexpr int kRsShapeStride = 8;

const char *shape_name(FixMembraneBox::Shape shape)
{
  return shape == FixMembraneBox::Shape::sphere ? "sphere" : "cube";
}

// restart record: doubles in this order
enum RestartField {
  kRsMode,
  kRsX0,
  kRsX1,
  kRsLatched,
  kRsBegin,
  kRsEnd,
  kRsSide,
  kRsHaveSide,
  kRsWork,
  kRsCx,
  kRsCy,
  kRsCz,
  kRsSize
};

}    // namespace

/* ---------------------------------------------------------------------- */

FixMembraneBox::FixMembraneBox(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(Mode::ramp), shape(Shape::cube), law(membrane::ContactLaw::hooke),
    Yw(0.0), X0(0.0), X1(0.0), dXdt(0.0), P_target(0.0), tau(0.0), vname(nullptr),
    ivar(-1), center{0.0, 0.0, 0.0}, center_given(false), ramp_latched(false), ramp_by_run(false),
    ramp_warned(false), ramp_begin(0), ramp_end(0), have_side(false), X(0.0), Fsum(0.0),
    W_ext(0.0), sums{}, Fwork(0.0), rmin(0.0), rmax(0.0), speed_warned(false)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix membrane/box", error);
  Yw = utils::numeric(FLERR, arg[3], false, lmp);
  if (Yw <= 0.0) error->all(FLERR, "Fix membrane/box wall stiffness Yw must be > 0, got {}", Yw);
  parse_keywords(narg, arg);
  check_system();
  if (!center_given) default_center();

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = kVecSize;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[kVecSize];
  for (int n = 0; n < kVecSize; n++) extlist[n] = 1;
  // intensive: the side, phi, the pressure and the count of sphere-wall contacts (a count,
  // as LAMMPS's own counts, e.g. compute count/type, are: thermo_modify norm yes keeps it)
  extlist[kVecSide] = extlist[kVecPhi] = extlist[kVecPressure] = extlist[kVecContacts] = 0;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  restart_global = 1;
  time_depend = 1;
  dynamic_group_allow = 1;
}

/* ----------------------------------------------------------------------
   fix ID group membrane/box Yw keyword values ...: exactly one of size,
   rate, pressure (the cube's mode), optional center, wall and shape
------------------------------------------------------------------------- */

void FixMembraneBox::parse_keywords(int narg, char **arg)
{
  int nmodes = 0;
  int iarg = 4;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "size") == 0) {
      ++nmodes;
      iarg = parse_size(iarg, narg, arg);
    } else if (strcmp(key, "rate") == 0) {
      ++nmodes;
      iarg = parse_rate(iarg, narg, arg);
    } else if (strcmp(key, "pressure") == 0) {
      ++nmodes;
      iarg = parse_pressure(iarg, narg, arg);
    } else if (strcmp(key, "center") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box center", error);
      for (int k = 0; k < 3; k++) center[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      center_given = true;
      iarg += 4;
    } else if (strcmp(key, "wall") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box wall", error);
      if (strcmp(arg[iarg + 1], "hooke") == 0)
        law = membrane::ContactLaw::hooke;
      else if (strcmp(arg[iarg + 1], "hertz") == 0)
        law = membrane::ContactLaw::hertz;
      else
        error->all(FLERR, "Fix membrane/box wall law must be hooke or hertz, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "shape") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box shape", error);
      if (strcmp(arg[iarg + 1], "cube") == 0)
        shape = Shape::cube;
      else if (strcmp(arg[iarg + 1], "sphere") == 0)
        shape = Shape::sphere;
      else
        error->all(FLERR, "Fix membrane/box shape must be cube or sphere, got {}", arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix membrane/box keyword: {}", key);
  }
  if (nmodes != 1)
    error->all(FLERR,
               "Fix membrane/box needs exactly one of the keywords size, rate, pressure; got {}",
               nmodes);
}

// size X0 X1 (a ramp over the run) or size v_name (a variable); returns the next argument
int FixMembraneBox::parse_size(int iarg, int narg, char **arg)
{
  if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box size", error);
  if (utils::strmatch(arg[iarg + 1], "^v_")) {
    mode = Mode::variable;
    vname = utils::strdup(arg[iarg + 1] + 2);
    return iarg + 2;
  }
  if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box size", error);
  mode = Mode::ramp;
  X0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  X1 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
  if (X0 <= 0.0 || X1 <= 0.0)
    error->all(FLERR, "Fix membrane/box size X0 X1 must be > 0, got {} {}", X0, X1);
  return iarg + 3;
}

// rate X0 dX/dt
int FixMembraneBox::parse_rate(int iarg, int narg, char **arg)
{
  if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box rate", error);
  mode = Mode::rate;
  X0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  dXdt = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
  if (X0 <= 0.0) error->all(FLERR, "Fix membrane/box rate X0 must be > 0, got {}", X0);
  return iarg + 3;
}

// pressure P X0 tau
int FixMembraneBox::parse_pressure(int iarg, int narg, char **arg)
{
  if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix membrane/box pressure", error);
  mode = Mode::pressure;
  P_target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  X0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
  tau = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
  if (P_target <= 0.0)
    error->all(FLERR, "Fix membrane/box pressure P must be > 0, got {}", P_target);
  if (X0 <= 0.0) error->all(FLERR, "Fix membrane/box pressure X0 must be > 0, got {}", X0);
  if (tau <= 0.0) error->all(FLERR, "Fix membrane/box pressure tau must be > 0, got {}", tau);
  return iarg + 4;
}

void FixMembraneBox::check_system()
{
  if (domain->dimension != 3) error->all(FLERR, "Fix membrane/box requires a 3d simulation");
  if (domain->triclinic) error->all(FLERR, "Fix membrane/box requires an orthogonal box");
  if (!atom->radius_flag)
    error->all(FLERR, "Fix membrane/box requires atoms with a radius (e.g. atom_style bpm/sphere)");
}

// the centre of the simulation box, unless a shrink-wrapped box has followed the atoms in a run
void FixMembraneBox::default_center()
{
  for (const auto &side : domain->boundary)
    if (update->first_update && (is_shrink_wrapped(side[0]) || is_shrink_wrapped(side[1])))
      error->all(FLERR,
                 "Fix membrane/box needs the center keyword when defined after a run with a "
                 "shrink-wrapped boundary (the box then follows the atoms, not the cube)");
  for (int k = 0; k < 3; k++) center[k] = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);
}

FixMembraneBox::~FixMembraneBox()
{
  delete[] vname;
  delete[] extlist;    // allocated in the constructor; Fix::~Fix does not free it
}

int FixMembraneBox::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

void FixMembraneBox::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix membrane/box does not support run_style respa");
  if (mode == Mode::variable) {
    ivar = input->variable->find(vname);
    if (ivar < 0) error->all(FLERR, "Variable {} for fix membrane/box size does not exist", vname);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Variable {} for fix membrane/box size is not equal-style", vname);
  }

  // smallest radius of the group, for the wall-speed guard; the largest, for the hertz shell
  double rmin_local = std::numeric_limits<double>::max();
  double rmax_local = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      rmin_local = std::fmin(rmin_local, atom->radius[i]);
      rmax_local = std::fmax(rmax_local, atom->radius[i]);
    }
  MPI_Allreduce(&rmin_local, &rmin, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&rmax_local, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   setup of a run: the ramp is fixed by the first run with N > 0 (its start
   and stop steps, as fix deform uses them); forces at the current X, no work
------------------------------------------------------------------------- */

void FixMembraneBox::setup(int vflag)
{
  if (mode == Mode::ramp) latch_ramp();
  speed_warned = false;
  v_init(vflag);
  apply(Stage::setup);
}

/* ----------------------------------------------------------------------
   the ramp's steps: update->beginstep/endstep of the first run with N > 0
   (run N start S stop E: S and E; plain run N: its first and last step).
   A later run with steps that starts at or after the end of a ramp its
   first run's own steps set holds X1 all along: a chunked schedule (run N
   several times) that meant one ramp over all chunks; WARNING once
------------------------------------------------------------------------- */

void FixMembraneBox::latch_ramp()
{
  if (!ramp_latched) {
    if (update->endstep <= update->beginstep) return;    // run 0: not yet
    ramp_latched = true;
    ramp_begin = update->beginstep;
    ramp_end = update->endstep;
    ramp_by_run = update->beginstep == update->firststep && update->endstep == update->laststep;
    return;
  }
  if (!ramp_by_run || ramp_warned || update->laststep <= update->firststep ||
      update->firststep < ramp_end)
    return;
  ramp_warned = true;
  if (comm->me == 0)
    error->warning(FLERR,
                   "Fix membrane/box {}: the size ramp from X0 = {} to X1 = {} ended at step {} "
                   "with the first run (a plain run N sets the ramp to its own steps), so this "
                   "run from step {} holds X = X1; to spread one ramp over several runs give "
                   "each the whole schedule, run N start S stop E (doc/fix_membrane_box.rst), "
                   "or use size v_name",
                   id, X0, X1, ramp_end, update->firststep);
}

void FixMembraneBox::min_setup(int vflag)
{
  v_init(vflag);
  apply(Stage::minimize);
}

void FixMembraneBox::post_force(int vflag)
{
  v_init(vflag);
  apply(Stage::step);
}

// minimization: the walls stand still at the current X
void FixMembraneBox::min_post_force(int vflag)
{
  v_init(vflag);
  apply(Stage::minimize);
}

/* ----------------------------------------------------------------------
   side length at the current step, without advancing rate/pressure control
------------------------------------------------------------------------- */

double FixMembraneBox::current_side()
{
  switch (mode) {
    case Mode::ramp:
      if (!ramp_latched) return X0;
      return membrane::ramp_side(X0, X1, static_cast<double>(update->ntimestep),
                                 static_cast<double>(ramp_begin), static_cast<double>(ramp_end));
    case Mode::variable: {
      modify->clearstep_compute();
      const double value = input->variable->compute_equal(ivar);
      modify->addstep_compute(update->ntimestep + 1);
      return value;
    }
    case Mode::rate:
    case Mode::pressure:
      return have_side ? X : X0;
  }
  return X;
}

/* ----------------------------------------------------------------------
   side length of a new timestep (X, Fsum hold the previous step)
------------------------------------------------------------------------- */

double FixMembraneBox::next_side()
{
  const double dt = update->dt;
  switch (mode) {
    case Mode::ramp:
    case Mode::variable:
      return current_side();
    case Mode::rate:
      return X + dXdt * dt;
    case Mode::pressure:
      return X + dt * membrane::pressure_control_rate(mean_pressure(), P_target, tau, X);
  }
  return X;
}

// the mean pressure at the current step: on the six faces (cube) or on the shell
double FixMembraneBox::mean_pressure() const
{
  if (shape == Shape::sphere) return membrane::mean_shell_pressure(Fsum, X);    // (W5)
  return membrane::mean_wall_pressure(Fsum, X);
}

/* ----------------------------------------------------------------------
   X > 0 and the cube (the shell's bounding cube) inside the simulation box on
   every side whose boundary is fixed or periodic; a shrink-wrapped side
   (boundary s or m) follows the atoms, which the walls keep inside the cube,
   so it needs no check; the hertz shell larger than every sphere (W5)
------------------------------------------------------------------------- */

void FixMembraneBox::check_cube()
{
  if (!(X > 0.0))
    error->all(FLERR, "Fix membrane/box side length X = {} at step {} must be > 0", X,
               update->ntimestep);
  const char axes[3] = {'x', 'y', 'z'};
  const char *what = shape == Shape::sphere ? "shell" : "cube";
  for (int k = 0; k < 3; k++) {
    const double lo = center[k] - 0.5 * X;    // (W1) walls at c_k -/+ X/2 (the shell's extent)
    const double hi = center[k] + 0.5 * X;
    const bool lo_out = !is_shrink_wrapped(domain->boundary[k][0]) && lo < domain->boxlo[k];
    const bool hi_out = !is_shrink_wrapped(domain->boundary[k][1]) && hi > domain->boxhi[k];
    if (lo_out || hi_out)
      error->all(FLERR,
                 "Fix membrane/box {} [{}, {}] along {} at step {} extends outside the "
                 "simulation box [{}, {}]: the {} must lie inside the box (or use a "
                 "shrink-wrapped boundary s or m)",
                 what, lo, hi, axes[k], update->ntimestep, domain->boxlo[k], domain->boxhi[k],
                 what);
  }
  if (shape == Shape::sphere && law == membrane::ContactLaw::hertz && !(X > 2.0 * rmax))
    error->all(FLERR,
               "Fix membrane/box shape sphere wall hertz: the shell's diameter D = {} at step {} "
               "must exceed the largest sphere diameter {} of group {} (the concave R* = r R_s "
               "/ (R_s - r) needs R_s > r); use a larger shell or wall hooke",
               X, update->ntimestep, 2.0 * rmax, group->names[igroup]);
}

/* ---------------------------------------------------------------------- */

void FixMembraneBox::apply(Stage stage)
{
  const double X_prev = X;
  const bool first = !have_side;    // the cube's first position: nothing has moved yet
  if (stage == Stage::step)
    X = next_side();
  else if (stage == Stage::setup || !have_side)
    X = current_side();
  check_cube();

  if (stage == Stage::step && have_side && !speed_warned) {
    const double wall_step = 0.5 * std::fabs(X - X_prev);    // (W1) each wall moves dX/2
    if (wall_step > kMaxWallStepFraction * rmin) {
      speed_warned = true;
      if (comm->me == 0)
        error->warning(FLERR,
                       "Fix membrane/box walls moved {:.3g} in one timestep at step {}, more "
                       "than {} of the smallest radius {:.3g}: the wall motion is too fast for "
                       "the timestep",
                       wall_step, update->ntimestep, kMaxWallStepFraction, rmin);
    }
  }

  WallSums local;
  wall_atoms(local);
  if (evflag && vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += local.virial[k];
  const tagint escaped_tag = local.escaped_tag;
  MPI_Allreduce(local.sums, sums, kNumSums, MPI_DOUBLE, MPI_SUM, world);

  if (sums[kSumEscaped] > 0.0 && first) {
    if (shape == Shape::sphere)
      shell_smaller_than_sheet();
    else
      cube_smaller_than_sheet();
  }
  if (sums[kSumEscaped] > 0.0) {
    tagint first_tag = 0;
    MPI_Allreduce(&escaped_tag, &first_tag, 1, MPI_LMP_TAGINT, MPI_MIN, world);
    if (shape == Shape::sphere)
      error->all(FLERR,
                 "Fix membrane/box: atom {} is on or outside the spherical shell (diameter {}) "
                 "at step {}: it went through the shell ({} atoms outside); reduce the timestep "
                 "or the shell speed, or raise Yw",
                 first_tag, X, update->ntimestep, static_cast<bigint>(sums[kSumEscaped]));
    error->all(FLERR,
               "Fix membrane/box: atom {} is on or outside a wall of the cube (side {}) at step "
               "{}: it went through the wall ({} atoms outside); reduce the timestep or the wall "
               "speed, or raise Yw",
               first_tag, X, update->ntimestep, static_cast<bigint>(sums[kSumEscaped]));
  }

  Fsum = 0.0;
  for (int w = 0; w < membrane::kCubeNumWalls; w++) Fsum += sums[kSumWall0 + w];
  // (W3) with the force conjugate to the walls' motion: F (cube), F_R (W6, shell)
  const double Fwork_prev = Fwork;
  Fwork = shape == Shape::sphere ? sums[kSumConjugate] : Fsum;
  if (stage == Stage::step && have_side)
    W_ext += membrane::wall_work_increment(Fwork_prev, Fwork, X_prev, X);
  have_side = true;
}

/* ----------------------------------------------------------------------
   the walls' (or the shell's) forces on the local atoms [from, to) (W1, W5)
   and what they add to this step's sums; the per-atom virial goes to vatom,
   the global one to `part` (an atom's six terms, as Fix::v_tally would add
   them; the cube's off-diagonal ones are 0)
------------------------------------------------------------------------- */

void FixMembraneBox::wall_atoms(WallSums &part)
{
  wall_range(0, atom->nlocal, part);
}

void FixMembraneBox::wall_range(int from, int to, WallSums &into)
{
  if (shape == Shape::sphere)
    wall_loop<Shape::sphere>(from, to, into);
  else
    wall_loop<Shape::cube>(from, to, into);
}

// the loop of wall_range for one shape (a template: no test of the shape per atom)
template <FixMembraneBox::Shape S> void FixMembraneBox::wall_loop(int from, int to, WallSums &into)
{
  constexpr bool sphere = S == Shape::sphere;
  WallSums part;    // local: its sums stay in registers across the force stores
  double **x = atom->x;
  double **f = atom->f;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  membrane::WallResult res;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double d = 2.0 * radius[i];
    part.sums[kSumD3] += d * d * d;
    // no wall, most atoms
    if constexpr (sphere) {
      if (membrane::sphere_interior(center, X, x[i], radius[i])) continue;
      membrane::sphere_wall(law, Yw, center, X, x[i], radius[i], res);
    } else {
      if (membrane::cube_interior(center, X, x[i], radius[i])) continue;
      membrane::cube_walls(law, Yw, center, X, x[i], radius[i], res);
    }
    if (res.escaped) {
      part.sums[kSumEscaped] += 1.0;
      part.escaped_tag = std::min(part.escaped_tag, tag[i]);
    }
    if (res.ncontact == 0) continue;
    for (int k = 0; k < 3; k++) f[i][k] += res.f[k];
    for (int w = 0; w < membrane::kCubeNumWalls; w++) part.sums[kSumWall0 + w] += res.wall_force[w];
    part.sums[kSumEnergy] += res.energy;
    part.sums[kSumContacts] += res.ncontact;
    if constexpr (sphere) part.sums[kSumConjugate] += res.shell_conjugate;
    if (evflag) {
      double vir[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      if constexpr (sphere)
        membrane::sphere_wall_virial(center, X, x[i], res, vir);
      else
        membrane::cube_wall_virial(center, X, x[i], res, vir);
      constexpr int nvir = sphere ? 6 : 3;    // the cube's virial is diagonal
      for (int k = 0; k < nvir; k++) {
        part.virial[k] += vir[k];
        if (vflag_atom) vatom[i][k] += vir[k];
      }
    }
  }
  into.merge(part);
}

/* ----------------------------------------------------------------------
   atoms outside the cube where it starts: nothing went through a wall, the
   cube is too small for the sheet; say so with both sizes
------------------------------------------------------------------------- */

void FixMembraneBox::cube_smaller_than_sheet()
{
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = std::numeric_limits<double>::max();
    hi[k] = -std::numeric_limits<double>::max();
  }
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      lo[k] = std::fmin(lo[k], x[i][k] - atom->radius[i]);
      hi[k] = std::fmax(hi[k], x[i][k] + atom->radius[i]);
    }
  }
  double lo_all[3], hi_all[3];
  MPI_Allreduce(lo, lo_all, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, hi_all, 3, MPI_DOUBLE, MPI_MAX, world);
  double need = 0.0;    // side of the smallest cube about the centre that holds the sheet
  for (int k = 0; k < 3; k++)
    need = std::fmax(need, 2.0 * std::fmax(hi_all[k] - center[k], center[k] - lo_all[k]));
  error->all(FLERR,
             "Fix membrane/box: the cube starts smaller than the sheet: side {} at step {}, but "
             "the atoms of group {} (with their radii) span {:.6g} x {:.6g} x {:.6g} and need a "
             "cube of side {:.6g} about the centre ({}, {}, {}); start the cube at X0 >= {:.6g}",
             X, update->ntimestep, group->names[igroup], hi_all[0] - lo_all[0],
             hi_all[1] - lo_all[1], hi_all[2] - lo_all[2], need, center[0], center[1], center[2],
             need);
}

/* ----------------------------------------------------------------------
   atoms outside the shell where it starts: the shell is too small for the
   sheet; say so with the diameter it needs, D >= 2 max(rho + r) (W5)
------------------------------------------------------------------------- */

void FixMembraneBox::shell_smaller_than_sheet()
{
  double reach = 0.0;    // max over the group of rho + r
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double rho;
    const double delta = membrane::shell_overlap(center, X, x[i], atom->radius[i], rho);
    reach = std::fmax(reach, delta + 0.5 * X);    // rho + r
  }
  double reach_all = 0.0;
  MPI_Allreduce(&reach, &reach_all, 1, MPI_DOUBLE, MPI_MAX, world);
  error->all(FLERR,
             "Fix membrane/box: the spherical shell starts smaller than the sheet: diameter {} "
             "at step {}, but the atoms of group {} (with their radii) reach {:.6g} from the "
             "centre ({}, {}, {}) and need a shell of diameter D >= 2 max(rho + r) = {:.6g}; "
             "start the shell at X0 >= {:.6g}",
             X, update->ntimestep, group->names[igroup], reach_all, center[0], center[1], center[2],
             2.0 * reach_all, 2.0 * reach_all);
}

/* ---------------------------------------------------------------------- */

double FixMembraneBox::compute_scalar()
{
  return sums[kSumEnergy];
}

bool FixMembraneBox::wall_distance(const double x[3], double &distance) const
{
  if (!have_side) return false;
  distance = shape == Shape::sphere ? membrane::shell_wall_distance(center, X, x)
                                    : membrane::cube_wall_distance(center, X, x);
  return true;
}

/* ---------------------------------------------------------------------- */

double FixMembraneBox::compute_vector(int n)
{
  if (n == kVecSide) return X;
  if (n == kVecForce) return Fsum;
  if (n >= kVecWall0 && n < kVecWall0 + membrane::kCubeNumWalls)
    return sums[kSumWall0 + n - kVecWall0];
  if (n == kVecEnergy) return sums[kSumEnergy];
  if (n == kVecWork) return W_ext;
  if (n == kVecPhi) {
    if (!have_side) return 0.0;
    if (shape == Shape::sphere) return membrane::shell_packing_fraction(sums[kSumD3], X);
    return membrane::packing_fraction(sums[kSumD3], X);
  }
  if (n == kVecContacts) return sums[kSumContacts];
  if (n == kVecPressure) return have_side ? mean_pressure() : 0.0;
  return 0.0;
}

/* ----------------------------------------------------------------------
   restart: mode and shape, ramp (X0, X1, start and stop step), X, W_ext,
   centre
------------------------------------------------------------------------- */

void FixMembraneBox::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[kRsSize];
  list[kRsMode] =
      static_cast<double>(static_cast<int>(mode) + kRsShapeStride * static_cast<int>(shape));
  list[kRsX0] = X0;
  list[kRsX1] = X1;
  // 0: not latched; 1: by a run's own steps (also files written before issue 31); 2: start/stop
  list[kRsLatched] = ramp_latched ? (ramp_by_run ? 1.0 : 2.0) : 0.0;
  list[kRsBegin] = static_cast<double>(ramp_begin);
  list[kRsEnd] = static_cast<double>(ramp_end);
  list[kRsSide] = X;
  list[kRsHaveSide] = have_side ? 1.0 : 0.0;
  list[kRsWork] = W_ext;
  for (int k = 0; k < 3; k++) list[kRsCx + k] = center[k];
  const int size = kRsSize * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), kRsSize, fp);
}

void FixMembraneBox::restart(char *buf)
{
  double list[kRsSize];
  std::memcpy(list, buf, sizeof(list));
  W_ext = list[kRsWork];
  if (!center_given)
    for (int k = 0; k < 3; k++) center[k] = list[kRsCx + k];
  const int code = static_cast<int>(list[kRsMode]);
  const Mode stored = static_cast<Mode>(code % kRsShapeStride);
  const Shape stored_shape = static_cast<Shape>(code / kRsShapeStride);    // 0: cube (old files)
  if (stored_shape != shape)
    error->all(FLERR,
               "Fix membrane/box {}: the restart file was written with shape {}, not {}: define "
               "the fix with the shape of the file, or with another ID to start anew",
               id, shape_name(stored_shape), shape_name(shape));
  // the side continues whatever the mode; the ramp only in ramp mode
  if (list[kRsHaveSide] > 0.0) {
    X = list[kRsSide];
    have_side = true;
  }
  if (stored != mode) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix membrane/box {}: the restart file was written in another mode; only X "
                     "and W_ext continue",
                     id);
    return;
  }
  if (mode == Mode::ramp && list[kRsLatched] > 0.0) {
    if ((list[kRsX0] != X0 || list[kRsX1] != X1) && comm->me == 0)
      error->warning(FLERR,
                     "Fix membrane/box {}: continuing the ramp of the restart file from X0 = {} to "
                     "X1 = {} (not {} to {})",
                     id, list[kRsX0], list[kRsX1], X0, X1);
    X0 = list[kRsX0];
    X1 = list[kRsX1];
    ramp_latched = true;
    ramp_by_run = list[kRsLatched] < kRsLatchedByStartStop;
    ramp_begin = static_cast<bigint>(list[kRsBegin]);
    ramp_end = static_cast<bigint>(list[kRsEnd]);
  }
}
