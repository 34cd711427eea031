// SPDX-License-Identifier: MIT
#include "fix_wall_pdem.h"

#include <cstring>

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_pdem.h"
#include "pdem_contact.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixWallPdem::FixWallPdem(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), plane_count_(0), pair_(nullptr), dissipated_{0.0, 0.0}, last_rate_{0.0, 0.0}
{
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 1;
  for (int k = 3; k < narg; k += 3) {
    const int axis = strcmp(arg[k], "xplane") == 0 ? 0 : strcmp(arg[k], "yplane") == 0 ? 1 :
                     strcmp(arg[k], "zplane") == 0 ? 2 : -1;
    if (axis < 0 || k + 2 >= narg)
      error->all(FLERR, "Illegal fix wall/pdem command: expected xplane, yplane or zplane followed by lo hi "
                 "(each a number or NULL), got {}", arg[k]);
    for (int p = 0; p < plane_count_; p++)
      if (planes_[p].axis == axis) error->all(FLERR, "Illegal fix wall/pdem command: {} given twice", arg[k]);
    for (int end = 0; end < 2; end++) {
      const char *value = arg[k + 1 + end];
      if (strcmp(value, "NULL") == 0) continue;
      planes_[plane_count_++] = {axis, end == 0 ? 1.0 : -1.0, utils::numeric(FLERR, value, false, lmp)};
    }
  }
  if (plane_count_ == 0) error->all(FLERR, "Illegal fix wall/pdem command: no wall given");
}

int FixWallPdem::setmask()
{
  return POST_FORCE;
}

void FixWallPdem::init()
{
  pair_ = dynamic_cast<PairPdem *>(force->pair_match("pdem", 1));
  if (pair_ == nullptr) error->all(FLERR, "Fix wall/pdem requires pair_style pdem, whose contact law it applies");
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wall/pdem requires atom_style sphere");
}

void FixWallPdem::setup(int vflag)
{
  post_force(vflag);
}

void FixWallPdem::post_force(int)
{
  const pdem::ContactParameters &law = pair_->law();
  const double arm_fraction = 2.0 * law.arm_overlap_fraction();
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius;
  double rate[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int p = 0; p < plane_count_; p++) {
      const Plane &plane = planes_[p];
      const double distance = plane.side * (x[i][plane.axis] - plane.coordinate);
      const double a = radius[i] - distance;
      if (a <= 0.0) continue;
      double n[3] = {0.0, 0.0, 0.0};
      n[plane.axis] = plane.side;
      const double arm = radius[i] - arm_fraction * a;
      // v_c = v_i - arm w_i x n (the wall at rest)
      const double v_c[3] = {v[i][0] - arm * (omega[i][1] * n[2] - omega[i][2] * n[1]),
                             v[i][1] - arm * (omega[i][2] * n[0] - omega[i][0] * n[2]),
                             v[i][2] - arm * (omega[i][0] * n[1] - omega[i][1] * n[0])};
      const pdem_lammps::ContactResult c = pdem_lammps::contact(law, a, n, v_c);
      for (int k = 0; k < 3; k++) f[i][k] += c.force[k], torque[i][k] += arm * c.torque_lever[k];
      rate[0] += c.collision_power;
      rate[1] += c.friction_power;
    }
  }
  if (!update->setupflag)
    for (int k = 0; k < 2; k++) dissipated_[k] += 0.5 * update->dt * (last_rate_[k] + rate[k]);
  last_rate_[0] = rate[0], last_rate_[1] = rate[1];
}

double FixWallPdem::compute_vector(int n)
{
  double total = 0.0;
  MPI_Allreduce(&dissipated_[n], &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

void *FixWallPdem::extract(const char *name, int &dim)
{
  dim = 1;
  if (strcmp(name, "pdem/dissipation") == 0) return (void *) dissipated_;
  return nullptr;
}
