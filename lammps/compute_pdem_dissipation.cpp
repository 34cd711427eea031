// SPDX-License-Identifier: MIT
#include "compute_pdem_dissipation.h"

#include <cstring>

#include "error.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputePdemDissipation::ComputePdemDissipation(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal compute pdem/dissipation command: it takes no arguments");
  vector_flag = 1;
  size_vector = 4;
  extvector = 1;
  vector = new double[4];
}

ComputePdemDissipation::~ComputePdemDissipation()
{
  delete[] vector;
}

void ComputePdemDissipation::init()
{
  if (force->pair_match("pdem", 1) == nullptr)
    error->all(FLERR, "Compute pdem/dissipation requires pair_style pdem");
}

void ComputePdemDissipation::compute_vector()
{
  invoked_vector = update->ntimestep;
  double local[4] = {0.0, 0.0, 0.0, 0.0};
  int dim = 0;
  const double *pair = (const double *) force->pair_match("pdem", 1)->extract("pdem/dissipation", dim);
  local[0] = pair[0], local[1] = pair[1];
  for (int k = 0; k < modify->nfix; k++) {
    if (strcmp(modify->fix[k]->style, "wall/pdem") != 0) continue;
    const double *wall = (const double *) modify->fix[k]->extract("pdem/dissipation", dim);
    local[2] += wall[0], local[3] += wall[1];
  }
  MPI_Allreduce(local, vector, 4, MPI_DOUBLE, MPI_SUM, world);
}
