// SPDX-License-Identifier: MIT
#include "pair_pdem.h"

#include <cmath>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pdem_contact.h"
#include "update.h"

using namespace LAMMPS_NS;

PairPdem::PairPdem(LAMMPS *lmp) :
    Pair(lmp), max_radius_(nullptr), radius_floor_(0.0), dissipated_{0.0, 0.0}, last_rate_{0.0, 0.0}
{
  single_enable = 0;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
}

PairPdem::~PairPdem()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    delete[] max_radius_;
  }
}

void PairPdem::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  max_radius_ = new double[n + 1];
}

void PairPdem::settings(int narg, char **arg)
{
  // No arguments: the paper's steel grains (pdem's defaults, SI units).
  law_ = pdem::ContactParameters{};
  radius_floor_ = 0.0;
  if (narg != 0 && narg < 4)
    error->all(FLERR, "Illegal pair_style pdem command: needs kn gamma_n gamma_t mu "
               "[clamp yes|no] [torque_arm radius|contact_point] [max_radius R], or nothing for the paper's law");
  if (narg >= 4) {
    law_.kn = utils::numeric(FLERR, arg[0], false, lmp);
    law_.gamma_n = utils::numeric(FLERR, arg[1], false, lmp);
    law_.gamma_t = utils::numeric(FLERR, arg[2], false, lmp);
    law_.mu = utils::numeric(FLERR, arg[3], false, lmp);
  }
  // The onset impulse needs the kick of pdem's own integrator; LAMMPS integrates here.
  law_.onset_correction = false;
  for (int k = narg >= 4 ? 4 : narg; k < narg; k += 2) {
    if (k + 1 >= narg) error->all(FLERR, "Illegal pair_style pdem command: {} needs a value", arg[k]);
    if (strcmp(arg[k], "clamp") == 0) {
      if (strcmp(arg[k + 1], "yes") != 0 && strcmp(arg[k + 1], "no") != 0)
        error->all(FLERR, "Illegal pair_style pdem command: clamp must be yes or no");
      law_.clamp = strcmp(arg[k + 1], "yes") == 0;
    } else if (strcmp(arg[k], "max_radius") == 0) {
      radius_floor_ = utils::numeric(FLERR, arg[k + 1], false, lmp);
      if (!(radius_floor_ > 0.0) || !std::isfinite(radius_floor_))
        error->all(FLERR, "Illegal pair_style pdem command: max_radius must be finite and > 0");
    } else if (strcmp(arg[k], "torque_arm") == 0) {
      if (strcmp(arg[k + 1], "radius") == 0) law_.torque_arm = pdem::TorqueArm::radius;
      else if (strcmp(arg[k + 1], "contact_point") == 0) law_.torque_arm = pdem::TorqueArm::contact_point;
      else error->all(FLERR, "Illegal pair_style pdem command: torque_arm must be radius or contact_point");
    } else {
      error->all(FLERR, "Illegal pair_style pdem command: unknown keyword {}", arg[k]);
    }
  }
  if (!(law_.kn > 0.0) || !(law_.gamma_n >= 0.0) || !(law_.gamma_t >= 0.0) || !(law_.mu >= 0.0) ||
      !std::isfinite(law_.kn + law_.gamma_n + law_.gamma_t + law_.mu))
    error->all(FLERR, "Illegal pair_style pdem command: kn must be finite and > 0, gamma_n, gamma_t and mu "
               "finite and >= 0");
}

void PairPdem::coeff(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff * * (pdem has none)");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) setflag[i][j] = 1, count++;
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairPdem::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair pdem requires atom_style sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair pdem requires ghost atoms store velocity: comm_modify vel yes");
  const int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = 1;
  // Each type's largest radius over all ranks, at least max_radius: the
  // cutoff of a pair of types is their sum. A type without grains yet takes
  // the largest of any type.
  const int n = atom->ntypes;
  double *local = new double[n + 1];
  for (int t = 0; t <= n; t++) local[t] = 0.0;
  for (int i = 0; i < atom->nlocal; i++) local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local, max_radius_, n + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] local;
  double largest = radius_floor_;
  for (int t = 1; t <= n; t++) largest = MAX(largest, max_radius_[t]);
  if (!(largest > 0.0))
    error->all(FLERR, "Pair pdem: no grains when the run starts; give pair_style pdem ... max_radius R "
               "for grains inserted later");
  for (int t = 1; t <= n; t++) max_radius_[t] = max_radius_[t] > 0.0 ? MAX(max_radius_[t], radius_floor_) : largest;
}

double PairPdem::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "All pair coeffs are not set");
  return max_radius_[i] + max_radius_[j];
}

void PairPdem::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double arm_fraction = law_.arm_overlap_fraction();
  double rate[2] = {0.0, 0.0};

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double reach = radius[i] + radius[j];
      if (rsq >= reach * reach) continue;
      const double r = std::sqrt(rsq);
      const double n[3] = {d[0] / r, d[1] / r, d[2] / r};
      const double a = reach - r;
      const double arm_i = radius[i] - arm_fraction * a, arm_j = radius[j] - arm_fraction * a;
      // v_c = v_i - v_j - (arm_i w_i + arm_j w_j) x n (pdem's scalar kernel)
      const double w[3] = {arm_i * omega[i][0] + arm_j * omega[j][0], arm_i * omega[i][1] + arm_j * omega[j][1],
                           arm_i * omega[i][2] + arm_j * omega[j][2]};
      const double v_c[3] = {v[i][0] - v[j][0] - (w[1] * n[2] - w[2] * n[1]),
                             v[i][1] - v[j][1] - (w[2] * n[0] - w[0] * n[2]),
                             v[i][2] - v[j][2] - (w[0] * n[1] - w[1] * n[0])};
      const pdem_lammps::ContactResult c = pdem_lammps::contact(law_, a, n, v_c);
      for (int k = 0; k < 3; k++) f[i][k] += c.force[k], torque[i][k] += arm_i * c.torque_lever[k];
      // A pair across ranks is computed on both without newton_pair: each books half.
      const bool owns_j = newton_pair || j < nlocal;
      const double share = owns_j ? 1.0 : 0.5;
      if (owns_j)
        for (int k = 0; k < 3; k++) f[j][k] -= c.force[k], torque[j][k] += arm_j * c.torque_lever[k];
      rate[0] += share * c.collision_power;
      rate[1] += share * c.friction_power;
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, c.elastic_energy, 0.0, c.force[0], c.force[1], c.force[2], d[0], d[1],
                     d[2]);
    }
  }
  // Setup evaluates forces before the first step: no time passes there.
  if (!update->setupflag)
    for (int k = 0; k < 2; k++) dissipated_[k] += 0.5 * update->dt * (last_rate_[k] + rate[k]);
  last_rate_[0] = rate[0], last_rate_[1] = rate[1];
}

void *PairPdem::extract(const char *name, int &dim)
{
  dim = 1;
  if (strcmp(name, "pdem/dissipation") == 0) return (void *) dissipated_;
  return nullptr;
}
