#!/usr/bin/python3
"""Why restitution and the ledger converge slower than dt^2, and what a
correction at the start of a contact would buy: a model, not pdem.

The head-on collision of two of the paper's grains at 1 m/s (k_n = 4.02e9
N m^-3/2, gamma_n = 3660 kg m^-1/2 s^-1, m = 9.08e-4 kg) in the relative
coordinate, integrated as pdem's kernel does: velocity Verlet, the forces at
the drifted positions with the predicted velocity, the normal force clamped
at zero, and the collisional work booked as the trapezoid of F_n - F_el
along the step's displacement. Eight impact phases within the step, as
pdem's time-step advice.

The damping force gamma_n sqrt(a) da/dt switches on as sqrt(t) where a
contact starts, and the trapezoid rule is only O(dt^1.5) there. (Where it
ends, the clamp makes the force cross zero linearly, so that end is
second order.) The "corrected" rows give the start step the impulse of
the onset's integral, F_el (tau/2.5 - dt/2) + F_c (tau/1.5 - dt/2) with
tau = a / (da/dt) the time since the contact began, and book F_c's part
of it in the collisional account. pdem does not do this yet.

    /usr/bin/python3 perf/contact_onset_model.py
"""
import math

KN, GAMMA_N, MASS = 4.02e9, 3660.0, 9.08e-4
M_EFF = MASS / 2.0
SPEED = 1.0
PHASES = 8


def force(overlap, approach):
    """Normal force (clamped at 0), its elastic part, and its collisional part F_n - F_el."""
    if overlap <= 0.0:
        return 0.0, 0.0, 0.0
    elastic = KN * overlap**1.5
    normal = max(0.0, elastic + GAMMA_N * math.sqrt(overlap) * approach)
    return normal, elastic, normal - elastic


def collide(dt, phase, corrected):
    """(e_n, ledger residual / impact energy) of one collision."""
    overlap, approach = -SPEED * phase * dt, SPEED  # approach = da/dt
    normal, collisional, dissipated = 0.0, 0.0, 0.0
    energy = 0.5 * M_EFF * SPEED**2
    while True:
        acceleration = -normal / M_EFF
        drifted = overlap + dt * (approach + 0.5 * dt * acceleration)
        predicted = approach + dt * acceleration
        new_normal, elastic, new_collisional = force(drifted, predicted)
        kick = 0.5 * dt * (-(new_normal - normal) / M_EFF)
        onset = 0.0
        if corrected and overlap <= 0.0 < drifted and predicted > 0.0:
            tau = min(drifted / predicted, dt)
            onset = new_collisional * (tau / 1.5 - 0.5 * dt)
            kick -= (elastic * (tau / 2.5 - 0.5 * dt) + onset) / M_EFF
        dissipated += (0.5 * (collisional + new_collisional) + onset / dt) * (drifted - overlap)
        approach = predicted + kick
        overlap, normal, collisional = drifted, new_normal, new_collisional
        if overlap < 0.0 and approach < 0.0:
            return -approach / SPEED, (0.5 * M_EFF * approach**2 - energy + dissipated) / energy


def main():
    contact_time = 2.87 * (M_EFF**2 / (KN**2 * SPEED)) ** 0.2
    reference, _ = collide(contact_time / 20000.0, 0.0, False)
    print(f"t_c = {contact_time:.4g} s, e_n = {reference:.6f} (at t_c/20000)")
    print("| dt | e_n error | corrected | residual | corrected |")
    print("|---|---|---|---|---|")
    for division in (25, 50, 100, 200):
        dt = contact_time / division
        row = []
        for corrected in (False, True):
            runs = [collide(dt, k / PHASES, corrected) for k in range(PHASES)]
            row.append((max(abs(e - reference) for e, _ in runs), max(abs(r) for _, r in runs)))
        print(f"| t_c/{division} | {row[0][0]:.2g} | {row[1][0]:.2g} | {row[0][1]:.2g} | {row[1][1]:.2g} |")


if __name__ == "__main__":
    main()
