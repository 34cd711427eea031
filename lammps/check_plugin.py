# SPDX-License-Identifier: MIT
"""Checks of pdem's LAMMPS plugin, run by scripts/lammps-plugin.

  check_plugin.py LMP PLUGIN PDEM

1. Collisions of two of the paper's grains (head-on at 1 m/s, and at 30
   degrees) in LAMMPS with pair style pdem, against `pdem collide` at the same
   steps per contact: the restitution and the collisional and frictional
   energies. LAMMPS's velocity Verlet evaluates the velocity-dependent forces
   at the half-step velocity, pdem at the predicted one, so the two agree to
   the integrators' first-order difference in dt, which falls with the step:
   the check runs two resolutions and asks for the difference to fall and to
   be within 1e-3 at 2000 steps per contact.
2. A damped gas of 324 grains at about 0.5 m/s in a box of fix wall/pdem,
   under gravity, for 3.2 ms, on 1 and on 2 MPI ranks (mpirun; on 2
   with newton on and off): the dissipation totals by account (compute
   pdem/dissipation) must agree to round-off (1e-9 relative; the ranks sum
   forces in another order and the trajectories part by round-off).

Exit code 0 when every check passes; a table of the numbers on stdout.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

LMP, PLUGIN, PDEM = sys.argv[1:4]
RADIUS, MASS = 0.003, 9.08e-4
DENSITY = MASS / (4.0 / 3.0 * math.pi * RADIUS**3)
LAW = "4.02e9 3660 10980 0.3"  # the paper's k_n, gamma_n, gamma_t, mu (pdem's defaults)
failures = []


def lammps(deck, ranks=1):
    """Runs a deck; returns the values it prints as 'pdem: name value'."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "in.deck")
        with open(path, "w") as f:
            f.write(deck)
        command = [LMP, "-in", path, "-log", "none", "-screen", "none"]
        if ranks > 1:
            command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
        run = subprocess.run(command, cwd=folder, capture_output=True, text=True)
        out = run.stdout
        if os.path.exists(os.path.join(folder, "values.txt")):
            with open(os.path.join(folder, "values.txt")) as f:
                out += f.read()
        if run.returncode != 0:
            sys.exit(f"lmp failed ({run.returncode}):\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    return {m.group(1): float(m.group(2)) for m in re.finditer(r"pdem: (\S+) (\S+)", out)}


def collision_deck(angle, dt, steps):
    v_n, v_t = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    return f"""
units si
atom_style sphere
atom_modify map array
dimension 3
boundary f f f
region box block -0.02 0.02 -0.02 0.02 -0.02 0.02
create_box 1 box
create_atoms 1 single 0 0 {RADIUS + 1e-9!r}
create_atoms 1 single 0 0 {-RADIUS - 1e-9!r}
set atom * diameter {2 * RADIUS}
set atom * density {DENSITY!r}
group upper id 1
group lower id 2
velocity upper set {v_t / 2!r} 0 {-v_n / 2!r}
velocity lower set {-v_t / 2!r} 0 {v_n / 2!r}
plugin load {PLUGIN}
pair_style pdem {LAW}
pair_coeff * *
comm_modify vel yes
neighbor 0.0005 bin
fix integrate all nve/sphere
compute loss all pdem/dissipation
thermo_style custom step c_loss[1] c_loss[2]
timestep {dt!r}
run {steps}
variable dx equal x[1]-x[2]
variable dz equal z[1]-z[2]
variable dvx equal vx[1]-vx[2]
variable dvz equal vz[1]-vz[2]
variable coll equal c_loss[1]
variable fric equal c_loss[2]
print "pdem: dx ${{dx}}" file values.txt
print "pdem: dz ${{dz}}" append values.txt
print "pdem: dvx ${{dvx}}" append values.txt
print "pdem: dvz ${{dvz}}" append values.txt
print "pdem: coll ${{coll}}" append values.txt
print "pdem: fric ${{fric}}" append values.txt
"""


def normal_speed_at_separation(values):
    """The relative velocity along the line of centres where the grains parted
    (as pdem collide resolves it): the centres at |d - s v| = 2R, s >= 0, back
    along the free flight since."""
    d, v = (values["dx"], values["dz"]), (values["dvx"], values["dvz"])
    dv, vv, dd = d[0] * v[0] + d[1] * v[1], v[0] ** 2 + v[1] ** 2, d[0] ** 2 + d[1] ** 2
    s = (dv - math.sqrt(dv * dv - vv * (dd - (2 * RADIUS) ** 2))) / vv
    n = (d[0] - s * v[0], d[1] - s * v[1])
    return (v[0] * n[0] + v[1] * n[1]) / math.hypot(*n)


def check_collisions():
    print("collision | steps per contact | e_n LAMMPS | e_n pdem | E_coll LAMMPS / pdem - 1 | E_fric LAMMPS / pdem - 1")
    for angle in (0.0, 30.0):
        differences = []
        for steps_per_contact in (250, 2000):
            pdem = json.loads(subprocess.run([PDEM, "collide", "--v0", "1", "--angle", str(angle), "--steps-per-contact",
                                              str(steps_per_contact), "--json"], capture_output=True, text=True,
                                             check=True).stdout)
            dt = pdem["dt"]
            steps = int(1.5 * pdem["t_contact"] / dt)
            values = lammps(collision_deck(angle, dt, steps))
            e_n = normal_speed_at_separation(values) / math.cos(math.radians(angle))
            d_coll = values["coll"] / pdem["E_coll"] - 1
            d_fric = values["fric"] / pdem["E_fric"] - 1 if pdem["E_fric"] > 1e-12 * pdem["E_in"] else 0.0
            print(f"{angle:g} deg | {steps_per_contact} | {e_n:.7f} | {pdem['e_n']:.7f} | {d_coll:.2e} | {d_fric:.2e}")
            differences.append(max(abs(e_n - pdem["e_n"]), abs(d_coll), abs(d_fric)))
        if not (differences[1] < differences[0] and differences[1] < 1e-3):
            failures.append(f"collision at {angle} deg: LAMMPS and pdem differ by {differences} "
                            "(asked: falling with dt, below 1e-3 at 2000 steps per contact)")


BED = f"""
units si
atom_style sphere
boundary f f f
region box block 0 0.06 0 0.06 0 0.1 units box
# The ranks split the box along x, through the bed.
processors * 1 1
create_box 1 box
lattice sc 0.0062
region grains block 0.003 0.057 0.003 0.057 0.003 0.03 units box
create_atoms 1 region grains
set atom * diameter {2 * RADIUS}
set atom * density {DENSITY!r}
# Random velocities of about 0.5 m/s: LAMMPS sets them from a temperature
# (in SI units, 5e18 K for grains of 0.9 g), each from its position
# (loop geom), since the ids create_atoms gives depend on the ranks.
velocity all create 5e18 4928459 dist gaussian loop geom
plugin load {PLUGIN}
pair_style pdem {LAW}
pair_coeff * *
comm_modify vel yes
neighbor 0.0006 bin
neigh_modify every 1 delay 0 check yes
fix integrate all nve/sphere
fix gravity all gravity 9.81 vector 0 0 -1
fix walls all wall/pdem xplane 0 0.06 yplane 0 0.06 zplane 0 NULL
compute loss all pdem/dissipation
thermo_style custom step c_loss[1] c_loss[2] c_loss[3] c_loss[4]
thermo 1000
timestep 4e-7
run 8000
variable n equal count(all)
variable c1 equal c_loss[1]
variable c2 equal c_loss[2]
variable c3 equal c_loss[3]
variable c4 equal c_loss[4]
print "pdem: grains ${{n}}" file values.txt
print "pdem: collision_grain ${{c1}}" append values.txt
print "pdem: friction_grain ${{c2}}" append values.txt
print "pdem: collision_wall ${{c3}}" append values.txt
print "pdem: friction_wall ${{c4}}" append values.txt
"""


def check_bed():
    one, two = lammps(BED, 1), lammps(BED, 2)
    # Without Newton's third law across ranks each rank computes the pairs it shares, and books half.
    two_off = lammps(BED.replace("units si\n", "units si\nnewton off\n"), 2)
    print("bed account | 1 rank, J | 2 ranks, J | 2 ranks, newton off, J | largest relative difference")
    for key in ("collision_grain", "friction_grain", "collision_wall", "friction_wall"):
        difference = max(abs(other[key] - one[key]) for other in (two, two_off)) / abs(one[key]) if one[key] else 1.0
        print(f"{key} | {one[key]:.12e} | {two[key]:.12e} | {two_off[key]:.12e} | {difference:.1e}")
        if not (one[key] > 0 and difference < 1e-9):
            failures.append(f"bed {key}: {one[key]} J on 1 rank, {two[key]} and {two_off[key]} J on 2")
    print(f"grains: {one['grains']:g}")


check_collisions()
check_bed()
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("lammps plugin: all checks passed")
