"""The nonlinear pendulum: first step, slider moves, the sliders' corners.

The nonlinear pendulum is integrated by scipy's ``odeint`` (LSODA) on a
right-hand side that sympy lambdifies (``ee3002.integrate``); nothing is
compiled or cached on disk.  Measured: (a) the first ``step(linear=False)``
in a fresh process with an empty ``HOME`` and cache folder, after
``import ee3002``, ``import control`` (which any first step, linear too,
pays) and the derivation (``nonlinear_form``, the linearisation), which have
their own rows; (b) the explorer's nonlinear curve
(``step(linear=False, stop=model.explorer_stop)``) over slider moves across
every range (the kernel benchmark's moves); (c) the pendulum explorer's
update (compute + redraw) over those moves and at every corner of the
sliders (m, l, g at their bounds, the step at 0 and 20 N·m); (d) for
information, the full ``step(linear=False)`` without a stop at the fastest
corner, where the pendulum spins 10^6 rad in 10 s.
"""

from __future__ import annotations

import itertools
import json
import os
import subprocess
import tempfile
import time

from common import PYTHON, ROOT, Row, median, ms, quantile

FIRST_GOAL = 1.0
CURVE_GOAL = 20e-3
UPDATE_MAX_GOAL = 200e-3
REDRAW_GOAL = 30e-3
MOVES = 60

_FIRST = """
import json, time
t0 = time.perf_counter()
import ee3002
import control  # what every step() imports first, linear or not (0.5 to 1 s)
pend = ee3002.model("pendulum")
t1 = time.perf_counter()
pend.nonlinear_form, pend.linear.operating_point
t2 = time.perf_counter()
pend.step(linear=False)
t3 = time.perf_counter()
pend.step(linear=False)
t4 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "derive": t2 - t1, "first": t3 - t2, "second": t4 - t3}))
"""


def first_step(repeats=3):
    """Seconds of the first nonlinear step in fresh processes (median of `repeats`)."""
    runs = []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory(prefix="ee3002-bench-empty-") as empty:
            env = {**os.environ, "HOME": empty, "XDG_CACHE_HOME": empty,
                   "MPLCONFIGDIR": empty}
            done = subprocess.run([str(PYTHON), "-c", _FIRST], cwd=ROOT, env=env,
                                  capture_output=True, text=True, check=True)
            runs.append(json.loads(done.stdout.strip().splitlines()[-1]))
    return {k: median([r[k] for r in runs]) for k in runs[0]}


def corners(explorer):
    """Every corner of the pendulum's sliders: ``[{name: value}]``."""
    ranges = [(n, (s.min, s.max) if not hasattr(s, "base") else
               (s.base ** s.min, s.base ** s.max)) for n, s in explorer.sliders.items()]
    return [dict(zip([n for n, _ in ranges], values))
            for values in itertools.product(*[r for _, r in ranges])]


def run(log=print, count=MOVES):
    import matplotlib

    matplotlib.use("Agg")
    import ee3002
    from ee3002.explorer import Explorer
    from kernel import CURVES, _CountingEvaluations, moves

    rows, notes = [], []
    first = first_step()
    log(f"nonlinear: first step {ms(first['first'])} (import {ms(first['import'])}, "
        f"derivation {ms(first['derive'])}, second step {ms(first['second'])})")
    rows.append(Row("6a", "first `step(linear=False)`, fresh process, empty caches (import "
                    "and derivation excluded)", "pendulum",
                    f"{ms(first['first'])} (then {ms(first['second'])}; import "
                    f"{ms(first['import'])}, derivation {ms(first['derive'])})",
                    "≤ 1 s", first["first"] <= FIRST_GOAL))

    pend = ee3002.model("pendulum")
    explorer = Explorer(pend, curves=CURVES["pendulum"])
    # The same moves on an explorer of the linearised curve alone, side by
    # side: the difference is what the nonlinear curve adds to an update.
    alone = Explorer(pend)
    curve, update, baseline, counter = [], [], [], _CountingEvaluations()
    for k, (slider, value) in enumerate(moves(explorer, count + 4)):
        if slider.value == value:
            continue
        start = time.perf_counter()
        slider.value = value  # Explorer.update: both curves, numbers, PNG
        updated = time.perf_counter()
        with counter:
            values = explorer.values
            pend.step(timepts=explorer.result["time"], amplitude=values["Tc"], linear=False,
                      stop=pend.explorer_stop,
                      **{n: v for n, v in values.items() if n in pend.parameters})
        computed = time.perf_counter()
        name = next(n for n, s in explorer.sliders.items() if s is slider)
        alone.sliders[name].value = value
        linear_only = time.perf_counter() - computed
        if k >= 4:
            update.append(updated - start)
            curve.append(computed - updated)
            baseline.append(linear_only)
    explorer.reset()
    corner_update, worst = [], None
    for corner in corners(explorer):
        for name, value in corner.items():
            explorer.sliders[name].value = value
        start = time.perf_counter()
        explorer.update()
        corner_update.append(time.perf_counter() - start)
        if corner_update[-1] == max(corner_update):
            worst = corner
    explorer.reset()
    log(f"nonlinear: curve median {ms(median(curve))}, update median {ms(median(update))}, "
        f"max over moves {ms(max(update))}, over corners {ms(max(corner_update))}")
    rows.append(Row("6b", "explorer's nonlinear curve: `step(linear=False, stop=explorer_stop)`, "
                    f"{len(curve)} moves across every slider", "pendulum",
                    f"{ms(median(curve))} (p90 {ms(quantile(curve, 0.9))}, max {ms(max(curve))}; "
                    f"{median(counter.calls):.0f} right-hand-side calls, at most "
                    f"{max(counter.calls)})",
                    "≤ 20 ms", median(curve) <= CURVE_GOAL))
    rows.append(Row("6c", "pendulum explorer update (both curves + redraw), the moves", "pendulum",
                    f"{ms(median(update))} (p90 {ms(quantile(update, 0.9))}); the linearised "
                    f"curve alone, same moves: {ms(median(baseline))}", "≤ 30 ms",
                    median(update) <= REDRAW_GOAL))
    slowest = max(max(update), max(corner_update))
    rows.append(Row("6d", "slowest explorer update: the moves and all "
                    f"{len(corner_update)} slider corners", "pendulum",
                    f"{ms(slowest)} (corners: median {ms(median(corner_update))}, slowest at "
                    + ", ".join(f"{n} = {v:g}" for n, v in worst.items()) + ")",
                    "≤ 200 ms", slowest <= UPDATE_MAX_GOAL))

    fastest = dict(m=0.1, l=0.1, g=25.0)
    start = time.perf_counter()
    full = pend.step(amplitude=20.0, linear=False, **fastest)
    seconds = time.perf_counter() - start
    stopped = pend.step(amplitude=20.0, linear=False, stop=pend.explorer_stop, **fastest)
    rows.append(Row("6e", "full `step(linear=False)` at the fastest corner (m = l = 0.1, "
                    "g = 25, 20 N·m), no stop", "pendulum",
                    f"{seconds:.1f} s for {float(abs(full.outputs).max()):.3g} rad; the "
                    f"explorer's curve stops at t = {stopped.stopped:.3g} s (two turns)"))
    notes.append("nonlinear: the explorer's nonlinear curve stops where |theta| reaches two "
                 "turns (ee3002.Model.explorer_stop, an event): over the top the pendulum "
                 "never turns back, and integrating 10^6 rad takes seconds; "
                 "`step(linear=False)` itself integrates the whole window.")
    return rows, notes


def candidates(log=print):
    """The comparison behind ``ee3002.integrate``'s choice, printed (not in the table).

    ``python benchmarks/nonlinear.py``: every candidate scipy integrator on
    the pendulum (1 and 15 N·m, and m = 0.5, l = 0.3, g = 20 at 2 N·m) at
    rtol 1e-11, its time (best of 3), right-hand-side calls and largest error
    against DOP853 at rtol 1e-13; then LSODA's error for tolerances and
    largest steps (``hmax``, in sample intervals).
    """
    import math
    import warnings

    import numpy as np
    from scipy.integrate import ode, odeint, solve_ivp

    def f(_t, x, u, m, l, g):
        return [x[1], u / (m * l * l) - g / l * math.sin(x[0])]

    def jac(_t, x, u, m, l, g):
        return [[0.0, 1.0], [-g / l * math.cos(x[0]), 0.0]]

    T = np.linspace(0.0, 10.0, 1001)

    def per_sample_dop853(args, rtol):
        solver = ode(lambda t, x: f(t, x, *args)).set_integrator(
            "dop853", rtol=rtol, atol=rtol * 1e-3, nsteps=10**8)
        solver.set_initial_value([0.0, 0.0], 0.0)
        return np.array([[0.0, 0.0]] + [solver.integrate(t) for t in T[1:]]), 0

    def lsoda(args, rtol, hmax=0.0, dfun=None):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            y, info = odeint(f, [0.0, 0.0], T, args=args, tfirst=True, rtol=rtol,
                             atol=rtol * 1e-3, hmax=hmax, Dfun=dfun, mxstep=10**7,
                             full_output=True)
        return y, int(info["nfe"][-1])

    def ivp(method, **kw):
        def run(args, rtol):
            s = solve_ivp(f, (0.0, 10.0), [0.0, 0.0], method=method, t_eval=T, args=args,
                          rtol=rtol, atol=rtol * 1e-3, **kw)
            return s.y.T, int(s.nfev)
        return run

    methods = {"odeint (LSODA)": lambda a, r: lsoda(a, r),
               "odeint + Jacobian": lambda a, r: lsoda(a, r, dfun=jac),
               "ode('dop853'), a call a sample": per_sample_dop853,
               "solve_ivp DOP853": ivp("DOP853"),
               "solve_ivp LSODA + Jacobian": ivp("LSODA", jac=jac),
               "solve_ivp Radau + Jacobian": ivp("Radau", jac=jac)}
    cases = {"1 N·m": (1.0, 1.0, 1.0, 9.81), "15 N·m": (15.0, 1.0, 1.0, 9.81),
             "m=0.5 l=0.3 g=20, 2 N·m": (2.0, 0.5, 0.3, 20.0)}
    for label, args in cases.items():
        reference = solve_ivp(f, (0.0, 10.0), [0.0, 0.0], method="DOP853", t_eval=T,
                              args=args, rtol=1e-13, atol=1e-15).y.T
        for name, method in methods.items():
            best = math.inf
            for _ in range(3):
                start = time.perf_counter()
                y, calls = method(args, 1e-11)
                best = min(best, time.perf_counter() - start)
            log(f"{label}: {name}: {ms(best)}, {calls} calls, error "
                f"{np.max(np.abs(y[:, 0] - reference[:, 0])):.1e} rad")
        for rtol in (1e-11, 1e-12, 1e-13):
            for fraction in (0.0, 1.0, 0.5):
                y, calls = lsoda(args, rtol, hmax=fraction * (T[1] - T[0]))
                log(f"{label}: LSODA rtol {rtol:g}, hmax {fraction:g} sample: error "
                    f"{np.max(np.abs(y[:, 0] - reference[:, 0])):.1e} rad, {calls} calls")


if __name__ == "__main__":
    candidates()
