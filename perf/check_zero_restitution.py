#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checks `pdem model zero-restitution` against an independent, event-driven
solution of the same model (docs/paper.md, The reference models, re-implemented from the
written spec only, not from pdem's code) integrated piecewise with scipy's
solve_ivp (DOP853, rtol 1e-11, atol 1e-13, max_step T/50).

The model: an enclosure (M, on spring K and dashpot C to a base moving as
A cos(w t)) holding one point mass m_p in a clearance G; plastic impacts at the
floor and at the ceiling; after an impact the mass rides with the enclosure
while the contact force that holds it there is compressive and separates when
it would turn tensile.

State: z, z' of the enclosure; s = x - z, s' of the mass relative to the floor;
the running integrals of C (z' - z_b')^2 and of -F z_b' over the current cycle.
Three modes: free flight, riding the floor (s = 0), riding the ceiling (s = G).
Terminal events: impacts (s = 0 falling, G - s = 0 falling) in free flight,
separation (F = K (z - z_b) + C (z' - z_b') crossing 0) while riding, and the
cycle boundaries. So that no grazing contact or grazing separation is missed,
each free flight is also cut at every extremum of s (s' = 0) and each ride at
every extremum of F that could bring it to 0 (F' = 0); inside a piece the
event function is then monotone, so a sign change between steps cannot be
skipped, and at each cut the sign of s (or F) there is checked, which catches
a zero crossed and re-crossed inside the last step before the cut. A
non-terminal event on z' = 0 records the extrema of z.

Start, transient and window are pdem's: t = 0 on the linear steady state of
the M + m_p oscillator with the mass on the floor; max(100, ceil(30 (2M/C) f))
cycles discarded, then N cycles measured (default 1000). Quantities per cycle:
z_amp (half the range of z over the window), z_amp_cycle_mean, E_imp, E_dashpot,
W_base, impacts_floor/ceiling; period = smallest p <= 100 with the boundary state
(mode, z, z', s, s') repeating to 1e-6 (scaled by A, A w, G) over the last 100
boundaries, else 0. For a periodic response the averages are taken over a whole
number of periods (pdem cuts its window the same way and reports it in "cycles").
Results of 2026-12-17: perf/results/zero-restitution-vs-ode-20261217.txt.

Usage:
  /usr/bin/python3 perf/check_zero_restitution.py table  [--cycles N] [--out FILE]
      the case grid (clearances 0.04, 0.08, 0.0876 m; f = 4 ... 21 Hz) against
      `build/driver/pdem model zero-restitution ... --json`
  /usr/bin/python3 perf/check_zero_restitution.py peak   [--cycles N] [--out FILE]
      frequency of the maximum of z_amp in 13..17 Hz at G = 0.08 m (0.1 Hz grid,
      then 0.01 Hz near its maxima and its changes of period) against pdem's z_amp
      on a 0.01 Hz grid
  /usr/bin/python3 perf/check_zero_restitution.py one F G [--cycles N] [--transient N]
      one case, printed as JSON
  /usr/bin/python3 perf/check_zero_restitution.py diverge F G [--cycles N]
      an aperiodic case cycle by cycle from the common start (N cycles): where the
      two trajectories part, and whether at a grazing contact
Needs Debian's /usr/bin/python3 (numpy, scipy); run from the repository root.
"""
import argparse
import json
import math
import subprocess
import time
from multiprocessing import Pool

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

M, K, C = 2.37, 21500.0, 7.6
MP = 250 * 9.08e-4          # 0.227 kg, the bed's mass (scene paper-optimum)
MT = M + MP
MU = M * MP / MT            # reduced mass of an impact
A, GRAV = 0.0045, 9.81
RTOL, ATOL = 1e-11, 1e-13
MAX_STEP_PER_CYCLE = 50      # max_step = T / this (the monotone cuts, not max_step, guard against grazing)
FREE, FLOOR, CEIL = 0, 1, 2
PDEM = "build/driver/pdem"
SCENE = "scenes/paper-optimum.toml"


def transient_cycles(f):
    return max(100, math.ceil(30 * (2 * M / C) * f))


class Model:
    def __init__(self, f, gap):
        self.f, self.G = f, gap
        self.w = 2 * math.pi * f
        self.T = 1 / f

    # base and spring-dashpot force (tension positive: F > 0 pulls the enclosure down)
    def base(self, t):
        wt = self.w * t
        return A * math.cos(wt), -A * self.w * math.sin(wt), -A * self.w**2 * math.cos(wt)

    def force(self, t, z, zd):
        zb, zbd, _ = self.base(t)
        return K * (z - zb) + C * (zd - zbd)

    def rhs(self, t, y, mode):
        z, zd, sd = y[0], y[1], y[3]
        zb, zbd, _ = self.base(t)
        F = K * (z - zb) + C * (zd - zbd)
        if mode == FREE:
            zdd, sdd = (-F - M * GRAV) / M, F / M
        else:
            zdd, sdd = (-F - MT * GRAV) / MT, 0.0
        return [zd, zdd, sd, sdd, C * (zd - zbd) ** 2, -F * zbd]

    def fdot(self, t, y, mode):
        """dF/dt while riding (also right at a release, where F = 0 and both laws agree)."""
        zb, zbd, zbdd = self.base(t)
        F = K * (y[0] - zb) + C * (y[1] - zbd)
        zdd = (-F - MT * GRAV) / MT
        return K * (y[1] - zbd) + C * (zdd - zbdd)

    def fddot(self, t, y, mode):
        """d2F/dt2 while riding."""
        zb, zbd, zbdd = self.base(t)
        wt = self.w * t
        zbddd = A * self.w**3 * math.sin(wt)
        F = K * (y[0] - zb) + C * (y[1] - zbd)
        zdd = (-F - MT * GRAV) / MT
        Fd = K * (y[1] - zbd) + C * (zdd - zbdd)
        return K * (zdd - zbdd) + C * (-Fd / MT - zbddd)


def initial_state(md):
    """Linear steady state of the M + m_p oscillator at t = 0, mass on the floor."""
    w = md.w
    H = (K + 1j * w * C) / (K - MT * w**2 + 1j * w * C)
    z0 = -MT * GRAV / K + (H * A).real
    zd0 = (1j * w * H * A).real
    return np.array([z0, zd0, 0.0, 0.0, 0.0, 0.0])


def sgn(x):
    return 1.0 if x > 0 else -1.0


def simulate(f, gap, n_measure, n_transient=None, max_step_per_cycle=MAX_STEP_PER_CYCLE,
             start=None):
    """Runs n_transient + n_measure cycles; start = (mode, [z, z', s, s']) at t = 0
    replaces pdem's start (e.g. a cycle-boundary state of another run, to follow a
    branch)."""
    md = Model(f, gap)
    if n_transient is None:
        n_transient = transient_cycles(f)
    n_total = n_transient + n_measure
    T = md.T
    max_step = T / max_step_per_cycle

    if start is None:
        y = initial_state(md)
        mode = FLOOR if md.force(0.0, y[0], y[1]) <= 0 else FREE
    else:
        mode, y = start[0], np.concatenate([start[1], [0.0, 0.0]])
    t = 0.0
    cycle = 0
    t_next = T
    # sign that s' (free flight) or F' (riding) has just after a cut at its own zero
    carry = {}

    # per-cycle accumulators
    stats = []
    zmax = zmin = y[0]
    e_imp = 0.0
    n_floor = n_ceil = 0
    boundaries = [(mode, y[:4].copy())]
    n_segments = 0
    n_missed = 0
    caught = []             # (cycle, t, kind) of each crossing found only at a cut

    while cycle < n_total:
        t0 = t
        y0 = y.copy()
        # the sign the cut function (s' or F') has just after t0; the cut events read it at
        # t0 itself, so that a piece that starts on a zero of s' or F' does not stop at once
        if mode == FREE:
            v = y0[3]
            if 'sd' in carry:
                ps = carry['sd']
            elif abs(v) > 1e-12:
                ps = sgn(v)
            else:  # released with zero relative velocity: s'' = F/M, or F'/M if F = 0
                F = md.force(t0, y0[0], y0[1])
                ps = sgn(F) if abs(F) > 1e-9 else sgn(md.fdot(t0, y0, FLOOR))
        else:
            v = md.fdot(t0, y0, mode)
            if 'fd' in carry:
                ps = carry['fd']
            elif abs(v) > 1e-8:
                ps = sgn(v)
            else:
                ps = sgn(md.fddot(t0, y0, mode))
        carry = {}

        events = []

        def mk(fun, direction, terminal, tag):
            fun.direction, fun.terminal, fun.tag = direction, terminal, tag
            return fun

        def wrapped(fun, t0=t0, ps=ps):
            return lambda tt, yy: ps if tt == t0 else fun(tt, yy)

        if mode == FREE:
            events.append(mk(lambda tt, yy: yy[2], -1, True, 'floor'))
            events.append(mk(lambda tt, yy: md.G - yy[2], -1, True, 'ceil'))
            events.append(mk(wrapped(lambda tt, yy: yy[3]), +1, True, 'smin'))
            events.append(mk(wrapped(lambda tt, yy: yy[3]), -1, True, 'smax'))
        elif mode == FLOOR:
            events.append(mk(lambda tt, yy: md.force(tt, yy[0], yy[1]), +1, True, 'sep'))
            events.append(mk(wrapped(lambda tt, yy: md.fdot(tt, yy, mode)), -1, True, 'fmax'))
        else:
            events.append(mk(lambda tt, yy: md.force(tt, yy[0], yy[1]), -1, True, 'sep'))
            events.append(mk(wrapped(lambda tt, yy: md.fdot(tt, yy, mode)), +1, True, 'fmin'))
        events.append(mk(lambda tt, yy: yy[1], 0, False, 'zext'))

        sol = solve_ivp(lambda tt, yy: md.rhs(tt, yy, mode), (t0, t_next), y0,
                        method='DOP853', rtol=RTOL, atol=ATOL, events=events,
                        max_step=max_step, dense_output=True)
        n_segments += 1
        if sol.status < 0:
            raise RuntimeError(sol.message)

        # which terminal event, if any
        fired = None
        for ev, te, ye in zip(events, sol.t_events, sol.y_events):
            if ev.terminal and len(te):
                if fired is None or te[0] < fired[1]:
                    fired = (ev.tag, te[0], ye[0].copy())
        if fired is None:
            t_end, y_end, tag = sol.t[-1], sol.y[:, -1].copy(), 'boundary'
        else:
            tag, t_end, y_end = fired

        # check at a monotonicity cut that the gap/force did not cross zero and back
        if tag in ('smin', 'smax', 'fmax', 'fmin'):
            if tag == 'smin':
                g = lambda tt: sol.sol(tt)[2]
            elif tag == 'smax':
                g = lambda tt: md.G - sol.sol(tt)[2]
            elif tag == 'fmax':
                g = lambda tt: -md.force(tt, *sol.sol(tt)[:2])
            else:
                g = lambda tt: md.force(tt, *sol.sol(tt)[:2])
            if g(t_end) < 0:
                n_missed += 1
                caught.append((cycle, t_end, tag))
                t_end = brentq(g, t0, t_end, xtol=1e-15, rtol=4 * np.finfo(float).eps)
                y_end = sol.sol(t_end)
                tag = {'smin': 'floor', 'smax': 'ceil', 'fmax': 'sep', 'fmin': 'sep'}[tag]

        # extrema of z inside the piece
        zev = sol.t_events[-1]
        if len(zev):
            zs = sol.y_events[-1][zev <= t_end, 0]
            if len(zs):
                zmax = max(zmax, zs.max())
                zmin = min(zmin, zs.min())
        zmax = max(zmax, y_end[0])
        zmin = min(zmin, y_end[0])

        t, y = t_end, np.array(y_end, dtype=float)
        measuring = cycle >= n_transient

        # apply the event
        if tag in ('floor', 'ceil'):
            rel = y[3]
            y[1] = y[1] + MP / MT * rel
            y[3] = 0.0
            y[2] = 0.0 if tag == 'floor' else md.G
            e_imp += 0.5 * MU * rel**2
            if tag == 'floor':
                n_floor += 1
            else:
                n_ceil += 1
            F = md.force(t, y[0], y[1])
            if tag == 'floor':
                mode = FLOOR if F <= 0 else FREE
            else:
                mode = CEIL if F >= 0 else FREE
        elif tag == 'sep':
            y[2] = 0.0 if mode == FLOOR else md.G
            y[3] = 0.0
            mode = FREE
        elif tag in ('smin', 'smax'):
            carry = {'sd': +1.0 if tag == 'smin' else -1.0}
        elif tag in ('fmax', 'fmin'):
            carry = {'fd': -1.0 if tag == 'fmax' else +1.0}
        else:  # boundary
            t = t_next
            if measuring:
                stats.append((zmax, zmin, y[4], y[5], e_imp, n_floor, n_ceil))
            cycle += 1
            t_next = (cycle + 1) * T
            y[4] = y[5] = 0.0
            zmax = zmin = y[0]
            e_imp = 0.0
            n_floor = n_ceil = 0
            if cycle >= n_transient:
                boundaries.append((mode, y[:4].copy()))
            carry = {}

    return {'f': f, 'clearance': gap, 'transient_cycles': n_transient, 'model': md,
            'stats': np.array(stats), 'boundaries': boundaries[1:],
            'segments': n_segments, 'missed_crossings_caught': n_missed,
            'caught': caught}


def summarize(raw, first=0, n=None, whole_periods=True):
    """pdem's statistics over measured cycles first .. first + n - 1. For a periodic
    response (period p) the window is cut to a whole number of periods, as pdem does."""
    st, bd = raw['stats'], raw['boundaries']
    if n is None:
        n = len(st) - first
    st, bd = st[first:first + n], bd[first:first + n + 1]
    period = detect_period(bd, raw['model'])
    if whole_periods and period > 0:
        n = (n // period) * period
        st = st[:n]
    half = 0.5 * (st[:, 0] - st[:, 1])
    return {
        'f': raw['f'], 'clearance': raw['clearance'], 'cycles': n,
        'transient_cycles': raw['transient_cycles'] + first,
        'z_amp': float(0.5 * (st[:, 0].max() - st[:, 1].min())),
        'z_amp_cycle_mean': float(half.mean()),
        'E_dashpot': float(st[:, 2].mean()),
        'W_base': float(st[:, 3].mean()),
        'E_imp': float(st[:, 4].mean()),
        'impacts_floor': float(st[:, 5].mean()),
        'impacts_ceiling': float(st[:, 6].mean()),
        'period': period,
        'segments': raw['segments'],
        'missed_crossings_caught': raw['missed_crossings_caught'],
    }


def detect_period(bounds, md, pmax=100, tol=1e-6, check=100):
    """Smallest p with state(k + p) == state(k) over the last `check` boundaries."""
    modes = np.array([b[0] for b in bounds])
    Y = np.array([b[1] for b in bounds])
    scale = np.array([A, A * md.w, md.G, A * md.w])
    Y = Y / scale
    n = len(Y)
    for p in range(1, pmax + 1):
        m = min(check, n - p)
        if m < 5:
            break
        a, b = Y[n - m - p:n - p], Y[n - m:]
        if np.all(modes[n - m - p:n - p] == modes[n - m:]) and np.max(np.abs(a - b)) < tol:
            return p
    return 0


def pdem_points(freqs, gap, cycles=None, transient=None):
    cmd = [PDEM, 'model', 'zero-restitution', SCENE, '--f', ','.join(f'{f:g}' for f in freqs),
           '--clearance', f'{gap:g}', '--json']
    if cycles:
        cmd += ['--cycles', str(cycles)]
    if transient:
        cmd += ['--transient', str(transient)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return {round(p['f'], 6): p for p in json.loads(out)['points']}, ' '.join(cmd)


def _sim(args):
    """(f, G, n_measure[, windows]) -> summaries of `windows` consecutive windows of
    n_measure cycles each after pdem's transient."""
    f, gap, n = args[:3]
    windows = args[3] if len(args) > 3 else 1
    n_transient = args[4] if len(args) > 4 else None
    t0 = time.time()
    raw = simulate(f, gap, n * windows, n_transient)
    runtime = time.time() - t0
    out = [summarize(raw, j * n, n) for j in range(windows)]
    for r in out:
        r['runtime_s'] = runtime
    return out


def _early(args):
    """Transient check: one discarded cycle, then prefixes of k cycles from the start."""
    f, gap, ks = args
    raw = simulate(f, gap, max(ks), n_transient=1)
    return [summarize(raw, 0, k) for k in ks]


def rel(a, b):
    if a == b:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


FIELDS = ['z_amp', 'z_amp_cycle_mean', 'E_imp', 'W_base', 'E_dashpot',
          'impacts_floor', 'impacts_ceiling']
GAPS = [0.04, 0.08, 0.0876]
FREQS = [4, 10, 14, 14.5, 15, 15.5, 16, 19, 21]
WINDOWS = 5                    # extra statistics for aperiodic cases: 5 windows of N cycles
EARLY = [1, 2, 5, 10, 20, 50, 100, 150, 200]


def fmt_case(lines, f, g, p, r):
    lines.append('')
    lines.append(f'f = {f:g} Hz  G = {g:g} m   transient pdem {p["transient_cycles"]} / mine '
                 f'{r["transient_cycles"]}   cycles averaged pdem {p["cycles"]} / mine {r["cycles"]}'
                 f'   python {r["runtime_s"]:.1f} s, {r["segments"]} pieces, '
                 f'{r["missed_crossings_caught"]} grazing crossings caught at cuts')
    lines.append(f'  {"quantity":18s} {"pdem":>22s} {"solve_ivp":>22s} {"rel diff":>10s}')
    for q in FIELDS + ['period']:
        lines.append(f'  {q:18s} {p[q]:22.15g} {r[q]:22.15g} {rel(p[q], r[q]):10.2e}')


def table(args):
    gaps, freqs = GAPS, FREQS
    n = args.cycles
    pdem, cmds = {}, []
    for g in gaps:
        pd, cmd = pdem_points(freqs, g, n)
        cmds.append(cmd)
        for f in freqs:
            pdem[f, g] = pd[round(f, 6)]
    cases = [(f, g) for g in gaps for f in freqs]
    aperiodic = [c for c in cases if pdem[c]['period'] == 0]
    t0 = time.time()
    with Pool(args.jobs) as pool:
        # the aperiodic cases run WINDOWS times as long; their first window is the table's
        jobs = [(f, g, n, WINDOWS if (f, g) in aperiodic else 1) for f, g in cases]
        early_jobs = [(f, g, EARLY) for f, g in aperiodic]
        mine_async = pool.map_async(_sim, jobs)
        early = pool.map(_early, early_jobs)
        mine = dict(zip(cases, mine_async.get()))
    wall = time.time() - t0

    lines = ['# pdem model zero-restitution vs an independent solve_ivp solution '
             '(perf/check_zero_restitution.py)',
             f'# python: /usr/bin/python3 perf/check_zero_restitution.py table --cycles {n}'
             + (f' --out {args.out}' if args.out else ''),
             *[f'# pdem:   {c}' for c in cmds],
             f'# both: start on the M + m_p linear steady state at t = 0, transient '
             f'max(100, ceil(30 (2M/C) f)) cycles, {n} measured cycles (cut to a whole number',
             '# of periods when periodic: pdem does so, and reports it in "cycles").',
             '# solve_ivp: DOP853, rtol 1e-11, atol 1e-13, max_step T/%d, plus cuts at the extrema of the'
             % MAX_STEP_PER_CYCLE,
             '# gap and of the contact force (see the docstring); "rel diff" = |a-b|/max(|a|,|b|).']
    worst_periodic = (0.0, None)
    for f, g in cases:
        p, r = pdem[f, g], mine[f, g][0]
        fmt_case(lines, f, g, p, r)
        if p['period'] > 0 and r['period'] == p['period']:
            for q in FIELDS:
                worst_periodic = max(worst_periodic, (rel(p[q], r[q]), (f, g, q)))

    lines.append('')
    lines.append('# ---- aperiodic cases: the statistics of %d consecutive windows of %d cycles '
                 '(pdem: --transient T0 + j*%d)' % (WINDOWS, n, n))
    for (f, g), er in zip(aperiodic, early):
        t_first = pdem[f, g]['transient_cycles']
        pw = [pdem_points([f], g, n, t_first + j * n)[0][round(f, 6)] for j in range(WINDOWS)]
        mw = mine[f, g]
        lines.append('')
        lines.append(f'f = {f:g} Hz  G = {g:g} m   (mean +- standard deviation over the windows; '
                     f'diff of the means in units of their standard error)')
        lines.append(f'  {"quantity":18s} {"pdem":>24s} {"solve_ivp":>24s} {"rel diff":>9s} {"sigma":>6s}')
        for q in FIELDS:
            a = np.array([w[q] for w in pw])
            b = np.array([w[q] for w in mw])
            se = math.sqrt((a.var(ddof=1) + b.var(ddof=1)) / WINDOWS)
            z = abs(a.mean() - b.mean()) / se if se > 0 else 0.0
            lines.append(f'  {q:18s} {a.mean():13.6g} +- {a.std(ddof=1):8.2g} '
                         f'{b.mean():13.6g} +- {b.std(ddof=1):8.2g} '
                         f'{rel(a.mean(), b.mean()):9.2e} {z:6.2f}')
        lines.append(f'  periods of the windows: pdem {[w["period"] for w in pw]}, '
                     f'mine {[w["period"] for w in mw]}')
        lines.append('  same start, first k cycles after 1 discarded cycle (pdem --transient 1 '
                     '--cycles k): where the two chaotic trajectories part')
        lines.append(f'  {"k":>5s} {"pdem z_amp":>20s} {"mine z_amp":>20s} {"rel":>9s} '
                     f'{"pdem E_imp":>20s} {"mine E_imp":>20s} {"rel":>9s}')
        for k, r in zip(EARLY, er):
            p = pdem_points([f], g, k, 1)[0][round(f, 6)]
            lines.append(f'  {k:5d} {p["z_amp"]:20.14g} {r["z_amp"]:20.14g} '
                         f'{rel(p["z_amp"], r["z_amp"]):9.2e} {p["E_imp"]:20.14g} '
                         f'{r["E_imp"]:20.14g} {rel(p["E_imp"], r["E_imp"]):9.2e}')
    lines.append('')
    d, where = worst_periodic
    lines.append(f'# periodic cases (same period in both): largest relative difference {d:.2e} '
                 f'({where[2]} at f = {where[0]:g} Hz, G = {where[1]:g} m)')
    lines.append(f'# wall time of the python runs: {wall:.0f} s on {args.jobs} processes')
    emit(lines, args.out)


def emit(lines, out):
    """Prints the report and, with --out, writes it there too."""
    text = '\n'.join(lines)
    print(text)
    if out:
        with open(out, 'w') as fh:
            fh.write(text + '\n')


def peak(args):
    """Maximum of z_amp in 13..17 Hz at G = 0.08 m: 0.1 Hz grid, then 0.01 Hz within 0.1 Hz
    of the grid's maximum, of the periodic branch's maximum and of the aperiodic points'
    maximum, and across every change of period on the grid."""
    g = 0.08
    n = args.cycles
    t0 = time.time()
    res = {}
    with Pool(args.jobs) as pool:
        coarse_f = [round(13 + 0.1 * i, 2) for i in range(41)]
        for r in pool.map(_sim, [(f, g, n) for f in coarse_f]):
            res[r[0]['f']] = r[0]
        per = [f for f in coarse_f if res[f]['period'] > 0]
        aper = [f for f in coarse_f if res[f]['period'] == 0]
        centres = {max(fs, key=lambda f: res[f]['z_amp']) for fs in (coarse_f, per, aper) if fs}
        fine = {round(fc + 0.01 * j, 2) for fc in centres for j in range(-10, 11)}
        for fa, fb in zip(coarse_f, coarse_f[1:]):
            if res[fa]['period'] != res[fb]['period']:
                fine |= {round(fa + 0.01 * j, 2) for j in range(1, 10)}
        fine_f = sorted(f for f in fine - set(coarse_f) if 13 <= f <= 17)
        for r in pool.map(_sim, [(f, g, n) for f in fine_f]):
            res[r[0]['f']] = r[0]
    wall = time.time() - t0
    grid = [round(13 + 0.01 * i, 2) for i in range(401)]
    pd_all, cmd = pdem_points(grid, g, n)

    def best(d, fs, which):
        fs = [f for f in fs if which == 'all' or (d[round(f, 6)]['period'] > 0) == (which == 'periodic')]
        return max(fs, key=lambda f: d[round(f, 6)]['z_amp'])

    lines = [f'# maximum of z_amp in 13..17 Hz at G = {g} m (both with {n} measured cycles)',
             f'# python: /usr/bin/python3 perf/check_zero_restitution.py peak --cycles {n}'
             + (f' --out {args.out}' if args.out else ''),
             f'# pdem:   {cmd[:cmd.index("--f") + 4]}13:17:0.01 (401 frequencies) '
             f'{cmd[cmd.index("--clearance"):]}',
             f'# solve_ivp: 0.1 Hz grid, then 0.01 Hz around {sorted(centres)} and across the '
             f'period changes ({len(res)} frequencies)']
    for which in ('all', 'periodic', 'aperiodic'):
        m, p = best(res, list(res), which), best(pd_all, grid, which)
        lines.append(f'#   max over {which:9s} points: solve_ivp {m:.2f} Hz z_amp = '
                     f'{res[m]["z_amp"]:.12g} (period {res[m]["period"]});  pdem (0.01 Hz grid) '
                     f'{p:.2f} Hz z_amp = {pd_all[p]["z_amp"]:.12g} (period {pd_all[p]["period"]})')
    lines += ['', f'  {"f":>6s} {"pdem z_amp":>20s} {"mine z_amp":>20s} {"rel":>9s} '
              f'{"period pdem":>11s} {"mine":>5s}']
    for f in sorted(res):
        r, p = res[f], pd_all[round(f, 6)]
        lines.append(f'  {f:6.2f} {p["z_amp"]:20.14g} {r["z_amp"]:20.14g} '
                     f'{rel(p["z_amp"], r["z_amp"]):9.2e} {p["period"]:11d} {r["period"]:5d}')
    lines.append(f'# wall time of the python runs: {wall:.0f} s on {args.jobs} processes')
    emit(lines, args.out)


def diverge(args):
    """Chaotic case: cycle-by-cycle comparison from the common start. pdem's per-cycle
    E_imp and impact counts come from differences of its window means over the first
    k and k - 1 cycles (--transient 1 --cycles k)."""
    f, g = args.rest
    kmax = args.cycles
    raw = simulate(f, g, kmax, n_transient=1)
    mine_e, mine_i = raw['stats'][:, 4], raw['stats'][:, 5] + raw['stats'][:, 6]
    tot_e, tot_i, pd_e, pd_i = 0.0, 0.0, [], []
    for k in range(1, kmax + 1):
        p = pdem_points([f], g, k, 1)[0][round(f, 6)]
        if p['cycles'] != k:
            raise RuntimeError(f'pdem averaged {p["cycles"]} of {k} cycles')
        e, i = p['E_imp'] * k, (p['impacts_floor'] + p['impacts_ceiling']) * k
        pd_e.append(e - tot_e)
        pd_i.append(i - tot_i)
        tot_e, tot_i = e, i
    pd_e, pd_i = np.array(pd_e), np.round(pd_i)
    d = np.abs(pd_e - mine_e) / np.maximum(np.abs(mine_e).max(), 1e-300)
    print(f'# f = {f:g} Hz, G = {g:g} m: energy lost in impacts in cycle k (k counted after one '
          f'discarded cycle), pdem vs solve_ivp; relative to the largest per-cycle value')
    print(f'# grazing crossings that only the cuts caught (cycle counted from t = 0): '
          f'{[(c, round(t, 6), kind) for c, t, kind in raw["caught"]]}')
    for level in (1e-9, 1e-6, 1e-3, 1e-1):
        k = int(np.argmax(d > level)) + 1 if np.any(d > level) else None
        print(f'#   first cycle with difference > {level:g}: {k}')
    k = int(np.argmax(pd_i != mine_i)) + 1 if np.any(pd_i != mine_i) else None
    print(f'#   first cycle with a different number of impacts: {k}')
    print(f'  {"k":>5s} {"pdem E_imp(k)":>20s} {"mine E_imp(k)":>20s} {"rel":>9s} {"imp pdem":>8s} {"mine":>5s}')
    k_apart = int(np.argmax(d > 0.1)) + 1 if np.any(d > 0.1) else kmax
    for k in range(1, kmax + 1):
        if k <= k_apart + 5 or k % 20 == 0:
            j = k - 1
            print(f'  {k:5d} {pd_e[j]:20.14g} {mine_e[j]:20.14g} {d[j]:9.2e} {int(pd_i[j]):8d} '
                  f'{int(mine_i[j]):5d}')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('what', choices=['table', 'peak', 'one', 'diverge'])
    ap.add_argument('rest', nargs='*', type=float)
    ap.add_argument('--cycles', type=int, default=1000)
    ap.add_argument('--transient', type=int, help="'one': cycles discarded (default pdem's rule)")
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--out')
    args = ap.parse_args()
    if args.what == 'table':
        table(args)
    elif args.what == 'peak':
        peak(args)
    elif args.what == 'diverge':
        diverge(args)
    else:
        f, g = args.rest
        print(json.dumps(_sim((f, g, args.cycles, 1, args.transient))[0], indent=1))


if __name__ == '__main__':
    main()
