// SPDX-License-Identifier: MIT
// fix ID group wall/pdem [xplane lo hi] [yplane lo hi] [zplane lo hi]
// Flat walls at rest, normal to the axes (lo or hi may be NULL), against which
// the grains of the group feel pair style pdem's contact law, as pdem's own
// walls do (torque arm R - 2 f a). It integrates the grain-wall collisional
// and frictional dissipation for compute pdem/dissipation; its global vector
// is those two, J, summed over ranks, since the fix was defined.
#ifdef FIX_CLASS
#else
#ifndef LMP_FIX_WALL_PDEM_H
#define LMP_FIX_WALL_PDEM_H

#include "fix.h"

namespace LAMMPS_NS {

class FixWallPdem : public Fix {
 public:
  FixWallPdem(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  void *extract(const char *, int &) override;

 private:
  struct Plane {
    int axis;      // 0, 1, 2
    double side;   // +1: the lower wall (normal +e_axis), -1: the upper one
    double coordinate;
  };
  Plane planes_[6];  // each axis at most once (refused otherwise), two ends each
  int plane_count_;
  class PairPdem *pair_;
  double dissipated_[2];  // this rank's: collisional, frictional, J
  double last_rate_[2];
};

}  // namespace LAMMPS_NS

#endif
#endif
