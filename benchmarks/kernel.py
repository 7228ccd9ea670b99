"""Kernel-side slider update, the JupyterLab path.

For each model, the notebook's explorer (``ee3002.explorer.Explorer``, with
the notebook's curves) takes a series of slider moves, cycling through the
sliders with positions spread over each range.  Each move is measured three
ways, side by side in the same loop:

(a) compute: ``Explorer.responses()`` at the new values (every curve, key
    numbers included);
(b) compute + redraw: setting the slider's value, which runs
    ``Explorer.update``: responses, key numbers, the figure redrawn into the
    ``Image`` widget's PNG; with the step view (and poles map) and, as a
    separate explorer, with every view (step, poles, Bode);
(c) naive: what a notebook does without ee3002's machinery: ``.subs`` of the
    values into ``model.transfer_function()``, ``sp.fraction``/``Poly`` to
    ``control.tf``, ``control.step_response``, and a new pyplot figure saved
    to PNG and closed; the pendulum's nonlinear curve is the substituted
    equation lambdified and integrated by ``solve_ivp`` (LSODA, the same
    tolerances).
"""

from __future__ import annotations

import io
import time

import numpy as np
from common import Row, median, ms, quantile

COMPUTE_GOAL = 5e-3
#: With a nonlinear curve (the pendulum: scipy's LSODA, ee3002.integrate).
NONLINEAR_COMPUTE_GOAL = 20e-3
REDRAW_GOAL = 30e-3
ALL_VIEWS_GOAL = 50e-3
SPEEDUP_GOAL = 5.0
MOVES = 40
WARMUP = 4
CURVES = {"pendulum": {"linearised": {}, "nonlinear": {"linear": False}},
          "dc_motor": {"with La": {}, "La = 0": {"La": 0.0}}}


def slider_value(slider, fraction):
    """The value a fraction of the way along an ipywidgets slider."""
    if hasattr(slider, "options"):  # SelectionSlider ("log0": La)
        options = slider.options
        return options[round(fraction * (len(options) - 1))][1]
    if hasattr(slider, "base"):  # FloatLogSlider
        return slider.base ** (slider.min + fraction * (slider.max - slider.min))
    return slider.min + fraction * (slider.max - slider.min)


def moves(explorer, count):
    """``[(slider, value)]``: cycle through the sliders, positions spread by
    the golden ratio so that every part of each range is visited."""
    model = explorer.model  # parameters and the main input's step (as the naive way)
    names = [n for n in explorer.sliders if n in model.parameters or n == model.inputs[0]]
    result = []
    for k in range(count):
        slider = explorer.sliders[names[k % len(names)]]
        fraction = (0.15 + 0.6180339887 * (k // len(names)) + 0.37 * k) % 1.0
        result.append((slider, slider_value(slider, fraction)))
    return result


def _naive_nonlinear(model, subs, amplitude, timepts, output):
    import sympy as sp
    from scipy.integrate import solve_ivp

    form = model.nonlinear_form
    given = {**subs, **dict.fromkeys(form.inputs, 0.0), **dict.fromkeys(form.input_rates, 0.0)}
    given[form.inputs[0]] = amplitude
    rhs = sp.lambdify([form.states], list(form.rhs.subs(given)), "numpy")
    out = sp.lambdify([form.states], form.outputs[model.outputs.index(output)].subs(given),
                      "numpy")
    sol = solve_ivp(lambda _t, x: rhs(x), (0.0, timepts[-1]), [0.0] * len(form.states),
                    method="LSODA", t_eval=timepts, rtol=1e-11, atol=1e-14)
    return np.asarray(out(sol.y), dtype=float) * np.ones_like(timepts)


def naive_move(model, explorer):
    """One slider move the naive way; returns (compute seconds, total seconds, curves)."""
    import control
    import sympy as sp
    from matplotlib import pyplot as plt

    start = time.perf_counter()
    values = {n: v for n, v in explorer.values.items() if n in model.parameters}
    amplitude = explorer.values[model.inputs[0]]
    timepts = explorer.result["time"]
    g = model.transfer_function(explorer.output, model.inputs[0])
    s = sp.Symbol("s")
    ys = []
    for overrides in explorer.curves.values():
        p = {**values, **{k: v for k, v in overrides.items() if k != "linear"}}
        subs = {model.parameters[n].symbol: v for n, v in p.items()}
        if overrides.get("linear", True) is False:
            ys.append(_naive_nonlinear(model, subs, amplitude, timepts,
                                       explorer.output))
            continue
        num, den = sp.fraction(sp.together(g.subs(subs)))
        system = control.tf([float(c) for c in sp.Poly(num, s).all_coeffs()],
                            [float(c) for c in sp.Poly(den, s).all_coeffs()])
        response = control.step_response(system, T=timepts)
        ys.append(amplitude * np.asarray(response.outputs, dtype=float))
    rails = explorer.description["rails"].get(explorer.output)
    if rails:   # the op-amps' supply rails clip the explorer's curve: clip these the same
        ys = [np.clip(y, *rails) for y in ys]
    computed = time.perf_counter()
    figure = plt.figure(figsize=(7.0, 3.6), dpi=96)
    for label, y in zip(explorer.curves, ys):
        plt.plot(timepts, y, label=label)
    out = model.signals[explorer.output]
    plt.xlabel("time t [s]")
    plt.ylabel(f"{out.name} [{out.unit}]")
    plt.grid(True, alpha=0.3)
    if len(ys) > 1:
        plt.legend(loc="best")
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    plt.close(figure)
    return computed - start, time.perf_counter() - start, ys


class _CountingEvaluations:
    """Wraps ``ee3002.integrate.Integrator.simulate`` to record the
    right-hand-side evaluations of each nonlinear response."""

    def __init__(self):
        from ee3002.integrate import Integrator

        self.cls, self.original, self.calls = Integrator, Integrator.simulate, []

    def __enter__(self):
        original, calls = self.original, self.calls

        def simulate(integrator, *args, **kwargs):
            result = original(integrator, *args, **kwargs)
            calls.append(int(result[2]))
            return result

        self.cls.simulate = simulate
        return self

    def __exit__(self, *exc):
        self.cls.simulate = self.original


def measure_model(name, count=MOVES, log=print, views=("step",)):
    import ee3002
    from ee3002.explorer import Explorer

    model = ee3002.model(name)
    # the main input's step and the parameters (the naive way has one input)
    explorer = Explorer(model, curves=CURVES.get(name), views=views, outputs=model.outputs[0])
    explorer.curves = {c["label"]: {**c["overrides"], "linear": c["linear"]}
                       for c in explorer.description["curves"]}
    compute, redraw, naive_compute, naive_total, mismatch = [], [], [], [], 0.0
    plan = moves(explorer, count + WARMUP)
    with _CountingEvaluations() as counter:
        for k, (slider, value) in enumerate(plan):
            if slider.value == value:
                continue
            start = time.perf_counter()
            slider.value = value          # runs Explorer.update: compute + redraw
            redrawn = time.perf_counter()
            responses = explorer.responses()["y"]
            computed = time.perf_counter()
            n_compute, n_total, ys = naive_move(model, explorer)
            if k < WARMUP:
                continue
            redraw.append(redrawn - start)
            compute.append(computed - redrawn)
            naive_compute.append(n_compute)
            naive_total.append(n_total)
            for response, y in zip(responses, ys):
                ours = np.asarray(response[0], dtype=float)
                scale = max(np.max(np.abs(ours)), 1e-300)
                mismatch = max(mismatch, float(np.max(np.abs(ours - y)) / scale))
        explorer.reset()
    result = {"compute": compute, "redraw": redraw, "naive_compute": naive_compute,
              "naive_total": naive_total, "mismatch": mismatch, "rhs_calls": counter.calls,
              "curves": list(explorer.curves)}
    log(f"kernel: {name}: compute {ms(median(compute))}, compute+redraw {ms(median(redraw))}, "
        f"naive {ms(median(naive_compute))} / {ms(median(naive_total))}, "
        f"curves agree to {mismatch:.1e} (relative)")
    return result


def run(log=print, count=MOVES):
    import matplotlib

    matplotlib.use("Agg")
    import ee3002

    rows, notes, agreement = [], [], {}
    for name in ee3002.models():
        every = measure_model(name, max(count // 2, 8), log, views=("step", "poles", "bode"))
        r = measure_model(name, count, log)
        c, d = median(r["compute"]), median(r["redraw"])
        nc, nt = median(r["naive_compute"]), median(r["naive_total"])
        speedup = median([a / b for a, b in zip(r["naive_compute"], r["compute"])])
        curves = " + ".join(r["curves"]) if len(r["curves"]) > 1 else ""
        label = f"{name} ({curves})" if curves else name
        goal = NONLINEAR_COMPUTE_GOAL if r["rhs_calls"] else COMPUTE_GOAL
        rows.append(Row("1a", "kernel compute: `Explorer.responses()`", label,
                        f"{ms(c)} (p90 {ms(quantile(r['compute'], 0.9))})", f"≤ {ms(goal)}",
                        c <= goal))
        rows.append(Row("1b", "kernel compute + redraw: slider → `Image` PNG", label,
                        f"{ms(d)} (p90 {ms(quantile(r['redraw'], 0.9))})", "≤ 30 ms",
                        d <= REDRAW_GOAL))
        e = median(every["redraw"])
        rows.append(Row("1d", "kernel compute + redraw, every view (step, poles, Bode)", label,
                        f"{ms(e)} (p90 {ms(quantile(every['redraw'], 0.9))})", "≤ 50 ms",
                        e <= ALL_VIEWS_GOAL))
        rows.append(Row("1c", "naive: `.subs` → `control.tf` → `step_response` (+ new "
                        "pyplot PNG)", label,
                        f"{ms(nc)}, with the new figure {ms(nt)}: ours computes "
                        f"{speedup:.0f}× faster",
                        "compute ≥ 5× faster", speedup >= SPEEDUP_GOAL))
        if r["rhs_calls"]:
            calls = median(r["rhs_calls"])
            notes.append(f"{name}, nonlinear curve: scipy's odeint (LSODA, rtol 1e-12, "
                         f"ee3002.integrate) evaluated the right-hand side {calls:.0f} times "
                         "per response (median; "
                         f"{min(r['rhs_calls'])} to {max(r['rhs_calls'])} over the moves: "
                         "the faster the pendulum swings or spins within t_final, the more "
                         f"steps); compute median {ms(c)}, p90 "
                         f"{ms(quantile(r['compute'], 0.9))}, max {ms(max(r['compute']))}.")
        agreement[name] = r["mismatch"]
    worst = max(agreement, key=agreement.get)
    notes.append(f"kernel: the naive and the ee3002 curves agree to {agreement[worst]:.1e} "
                 f"(largest relative difference over every move, in {worst}).")
    return rows, notes
