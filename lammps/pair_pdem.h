// SPDX-License-Identifier: MIT
// pair_style pdem [kn gamma_n gamma_t mu [clamp yes|no] [torque_arm radius|contact_point] [max_radius R]]
// (no arguments: the paper's law in SI units, pdem's defaults; max_radius:
// the largest grain to come, for grains inserted after the run starts)
// The paper's Hertz-Kuwabara-Kono normal force and Coulomb-capped viscous
// tangential force between spheres (atom_style sphere), as pdem computes
// them, without contact history; it integrates the collisional and
// frictional dissipation of its contacts for compute pdem/dissipation.
#ifdef PAIR_CLASS
#else
#ifndef LMP_PAIR_PDEM_H
#define LMP_PAIR_PDEM_H

#include "pair.h"
#include "pdem/contact_law.hpp"

namespace LAMMPS_NS {

class PairPdem : public Pair {
 public:
  explicit PairPdem(class LAMMPS *);
  ~PairPdem() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void *extract(const char *, int &) override;

  const pdem::ContactParameters &law() const { return law_; }

 private:
  void allocate();
  pdem::ContactParameters law_;
  double *max_radius_;   // per type, over all ranks, at init
  double radius_floor_;  // max_radius: no type's cutoff radius is below it
  // This rank's grain-grain dissipation, J, since the pair style was
  // defined (over every run): collisional, frictional, integrated by the
  // trapezoid of the rates between force evaluations.
  double dissipated_[2];
  double last_rate_[2];  // this rank's rates at the previous evaluation, W
};

}  // namespace LAMMPS_NS

#endif
#endif
