// SPDX-License-Identifier: MIT
// compute ID all pdem/dissipation
// The energy the grains have dissipated, J, by pdem's
// ledger accounts: collisional grain-grain, frictional grain-grain (pair
// style pdem), collisional grain-wall, frictional grain-wall (every fix
// wall/pdem), summed over MPI ranks, since those styles were defined (over
// every run since). A global vector of 4, extensive.
#ifdef COMPUTE_CLASS
#else
#ifndef LMP_COMPUTE_PDEM_DISSIPATION_H
#define LMP_COMPUTE_PDEM_DISSIPATION_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputePdemDissipation : public Compute {
 public:
  ComputePdemDissipation(class LAMMPS *, int, char **);
  ~ComputePdemDissipation() override;
  void init() override;
  void compute_vector() override;
};

}  // namespace LAMMPS_NS

#endif
#endif
