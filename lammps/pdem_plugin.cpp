// SPDX-License-Identifier: MIT
// pdem's LAMMPS plugin (plugin load pdemplugin.so): pair style pdem, fix
// wall/pdem and compute pdem/dissipation (docs/lammps.md).
#include "compute_pdem_dissipation.h"
#include "fix_wall_pdem.h"
#include "lammpsplugin.h"
#include "pair_pdem.h"
#include "version.h"

using namespace LAMMPS_NS;

static Pair *pair_creator(LAMMPS *lmp)
{
  return new PairPdem(lmp);
}

static Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallPdem(lmp, argc, argv);
}

static Compute *compute_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputePdemDissipation(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "pdem";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "pdem";
  plugin.info = "pdem's Hertz-Kuwabara-Kono contact law with a Coulomb-capped viscous tangential force";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/pdem";
  plugin.info = "flat walls with pair style pdem's contact law and their dissipation";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "pdem/dissipation";
  plugin.info = "dissipation by pdem's ledger accounts: collisional and frictional, grain-grain and grain-wall";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator;
  (*register_plugin)(&plugin, lmp);
}
