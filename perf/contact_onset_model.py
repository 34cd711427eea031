#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Why restitution and the ledger converge slower than dt^2, and what the
correction at the start of a contact buys: a model, not pdem.

The head-on collision of two of the paper's grains at 1 m/s (k_n = 4.02e9
N m^-3/2, gamma_n = 3660 kg m^-1/2 s^-1, m = 9.08e-4 kg) in the relative
coordinate, integrated as pdem's kernel does: velocity Verlet, the forces at
the drifted positions with the predicted velocity, the normal force clamped
at zero, and the collisional work booked as the trapezoid of F_n - F_el
along the step's displacement. The largest errors over sixteen impact
phases within the step (pdem's time-step advice takes eight).

The damping force gamma_n sqrt(a) da/dt switches on as sqrt(t) where a
contact starts, and the trapezoid rule is only O(dt^1.5) there. (Where it
ends, the clamp makes the force cross zero linearly, so that end is
second order.) The corrected columns give a contact younger than one or
two steps the impulse the trapezoid misses: the integral over the step of
the onset, F_el ~ s^1.5 and F_c ~ s^0.5 with s the time since the contact
began, estimated as tau = a / (da/dt), minus the trapezoid of the same
onset; and book F_c's part of it in the collisional account. pdem does
this with two steps (kernel/include/pdem/contact_law.hpp, onset_impulse).

    /usr/bin/python3 perf/contact_onset_model.py
"""
import math

KN, GAMMA_N, MASS = 4.02e9, 3660.0, 9.08e-4
M_EFF = MASS / 2.0
SPEED = 1.0
PHASES = 16


def force(overlap, approach):
    """Normal force (clamped at 0), its elastic part, and its collisional part F_n - F_el."""
    if overlap <= 0.0:
        return 0.0, 0.0, 0.0
    elastic = KN * overlap**1.5
    normal = max(0.0, elastic + GAMMA_N * math.sqrt(overlap) * approach)
    return normal, elastic, normal - elastic


def onset_error(amplitude, power, start, end, dt):
    """Integral of amplitude s^power over [start, end] minus the trapezoid of the same over dt."""
    return amplitude * ((end ** (power + 1) - start ** (power + 1)) / (power + 1) - 0.5 * dt * (start**power + end**power))


def collide(dt, phase, onset_steps):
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
        if drifted > 0.0 and predicted > 0.0 and drifted < onset_steps * predicted * dt:
            tau = drifted / predicted
            start = max(tau - dt, 0.0)
            # F_el = k_n (u s)^1.5, F_c = gamma_n (u s)^0.5 u: amplitudes k_n u^1.5 and gamma_n u^1.5.
            onset = onset_error(GAMMA_N * predicted**1.5, 0.5, start, tau, dt)
            kick -= (onset_error(KN * predicted**1.5, 1.5, start, tau, dt) + onset) / M_EFF
        dissipated += (0.5 * (collisional + new_collisional) + onset / dt) * (drifted - overlap)
        approach = predicted + kick
        overlap, normal, collisional = drifted, new_normal, new_collisional
        if overlap < 0.0 and approach < 0.0:
            return -approach / SPEED, (0.5 * M_EFF * approach**2 - energy + dissipated) / energy


def main():
    contact_time = 2.87 * (M_EFF**2 / (KN**2 * SPEED)) ** 0.2
    reference, _ = collide(contact_time / 20000.0, 0.0, 0)
    print(f"t_c = {contact_time:.4g} s, e_n = {reference:.6f} (at t_c/20000)")
    print("| dt | e_n error: plain | one step | two steps | residual: plain | one step | two steps |")
    print("|---|---|---|---|---|---|---|")
    for division in (25, 50, 100, 200):
        dt = contact_time / division
        errors, residuals = [], []
        for onset_steps in (0, 1, 2):
            runs = [collide(dt, k / PHASES, onset_steps) for k in range(PHASES)]
            errors.append(max(abs(e - reference) for e, _ in runs))
            residuals.append(max(abs(r) for _, r in runs))
        cells = " | ".join(f"{x:.2g}" for x in errors + residuals)
        print(f"| t_c/{division} | {cells} |")


if __name__ == "__main__":
    main()
