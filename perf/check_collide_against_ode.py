#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checks `pdem collide` against an independent solution of the same two-body
problem: the relative motion and the spins in the collision plane, with the
contact law of docs/physics.md, The contact law, integrated by scipy's DOP853 (rtol 1e-11)
to the instant the overlap returns to zero. Prints, for a grid of impact
speeds, tangential speeds, damping constants and the clamp, the relative
differences in e_n, w_out, t_contact, E_coll and E_fric.
Usage: check_collide_against_ode.py PDEM   (Debian's /usr/bin/python3 with python3-scipy)"""
import json
import subprocess
import sys

import numpy as np
from scipy.integrate import solve_ivp

KN, MASS, RADIUS, MU = 4.02e9, 9.08e-4, 0.003, 0.3
INERTIA = 0.4 * MASS * RADIUS**2


def reference(v0, vt, gamma_n, gamma_t, clamp, wall):
    """State: relative x, z; relative vx, vz; spins of 1 and 2 about y; D_coll; D_fric."""

    def contact(y):
        x, z, vx, vz, w1, w2 = y[:6]
        if wall:
            n, overlap = np.array([0.0, 0.0, 1.0]), RADIUS - z
        else:
            d = np.hypot(x, z)
            n, overlap = np.array([x / d, 0.0, z / d]), 2 * RADIUS - d
        if overlap <= 0:
            return None
        spin = np.array([0.0, RADIUS * (w1 + (0.0 if wall else w2)), 0.0])
        vc = np.array([vx, 0.0, vz]) - np.cross(spin, n)
        vn = vc @ n
        tangential = vc - vn * n
        elastic = KN * overlap**1.5
        normal = elastic - gamma_n * np.sqrt(overlap) * vn
        if clamp:
            normal = max(normal, 0.0)
        speed = np.linalg.norm(tangential)
        viscous, coulomb = gamma_t * np.sqrt(overlap) * speed, MU * abs(normal)
        ft = -(coulomb / speed if viscous > coulomb else gamma_t * np.sqrt(overlap)) * tangential
        torque = -RADIUS * np.cross(n, ft)
        return normal * n + ft, torque[1], (normal - elastic) * (-vn), -(ft @ tangential)

    def rhs(t, y):
        c = contact(y)
        if c is None:
            return [y[2], y[3], 0, 0, 0, 0, 0, 0]
        force, torque, p_coll, p_fric = c
        inverse_mass = 1 / MASS if wall else 2 / MASS
        return [y[2], y[3], force[0] * inverse_mass, force[2] * inverse_mass, torque / INERTIA,
                0.0 if wall else torque / INERTIA, p_coll, p_fric]

    def separated(t, y):
        if t < 1e-9:
            return 1.0
        return RADIUS - y[1] if wall else 2 * RADIUS - np.hypot(y[0], y[1])

    separated.terminal, separated.direction = True, -1
    z0 = RADIUS if wall else 2 * RADIUS
    s = solve_ivp(rhs, [0, 1e-2], [0, z0, vt, -v0, 0, 0, 0, 0], events=separated, rtol=1e-11, atol=1e-16,
                  method="DOP853", max_step=1e-7)
    x, z, vx, vz, w1, _, d_coll, d_fric = s.y_events[0][0]
    n = np.array([0.0, 1.0]) if wall else np.array([x, z]) / np.hypot(x, z)
    return {"e_n": (vx * n[0] + vz * n[1]) / v0, "w_out": w1, "t_contact": s.t_events[0][0], "E_coll": d_coll,
            "E_fric": d_fric}


def main(pdem):
    worst = 0.0
    print(f"{'case':44s} {'e_n':>9s} {'w_out':>9s} {'t_contact':>9s} {'E_coll':>9s} {'E_fric':>9s}")
    for wall in (False, True):
        for clamp in (True, False):
            for v0, vt, gamma_n, gamma_t in [(0.1, 0.3, 3660, 10980), (1, 3, 3660, 10980), (2, 0.5, 1e4, 10980),
                                             (0.5, 2, 1000, 5000), (5, 5, 1e4, 1e4)]:
                ref = reference(v0, vt, gamma_n, gamma_t, clamp, wall)
                args = [pdem, "collide", "--v0", str(v0), "--vt", str(vt), "--json", "--set",
                        f"contact.gamma_n={gamma_n}", "--set", f"contact.gamma_t={gamma_t}", "--set",
                        f"contact.clamp={'true' if clamp else 'false'}"] + (["--wall"] if wall else [])
                out = json.loads(subprocess.check_output(args))
                errors = [abs(out[k] - ref[k]) / abs(ref[k]) for k in ("e_n", "w_out", "t_contact", "E_coll", "E_fric")]
                worst = max(worst, *errors)
                case = f"{'wall' if wall else 'pair'} clamp={clamp!s:5s} v0={v0} vt={vt} gn={gamma_n:g} gt={gamma_t:g}"
                print(f"{case:44s} " + " ".join(f"{e:9.1e}" for e in errors))
    print(f"largest relative difference: {worst:.1e}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
