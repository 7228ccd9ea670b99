"""Static figures for the notebooks and the book: step, poles and zeros, Bode.

Each function returns a new :class:`matplotlib.figure.Figure` that is not
registered with pyplot, so nothing piles up; a notebook shows it as the
last expression of a cell.
"""

from __future__ import annotations

import numpy as np

__all__ = ["step_figure", "pole_zero_figure", "bode_figure"]


def _figure(width=6.4, height=3.4):
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), dpi=96, layout="constrained")


def step_figure(model, output=None, input=None, amplitude=None, curves=None, t_final=None,
                **params):
    """Step response(s) of a model as a figure.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    output, input : str, optional
        Signals; default to the model's main pair.
    amplitude : float, optional
        Step size in the input's unit; defaults to ``model.step_amplitude``.
    curves : dict, optional
        ``{label: overrides}`` as for :func:`ee3002.explorer.step_explorer`.
    t_final : float, optional
        Duration [s]; defaults to ``model.t_final``.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    matplotlib.figure.Figure
    """
    output = model._check_signal(output, "output")
    input = model._check_signal(input, "input")
    amplitude = model.step_amplitude if amplitude is None else amplitude
    fig = _figure()
    ax = fig.add_subplot()
    from ee3002.explorer import split_curve

    for label, overrides in (curves or {None: {}}).items():
        linear, changed = split_curve(overrides)
        resp = model.step(output=output, input=input, amplitude=amplitude, t_final=t_final,
                          linear=linear, **{**params, **changed})
        ax.plot(resp.time, resp.outputs, label=label)
    out, inp = model.signals[output], model.signals[input]
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(f"{out.name} [{out.unit}]")
    ax.set_title(f"{model.title}: {output} after a {amplitude:g} {inp.unit} step in {input}")
    ax.grid(True, alpha=0.3)
    if curves:
        ax.legend(loc="best")
    return fig


def pole_zero_figure(model, output=None, input=None, **params):
    """Poles (x) and zeros (o) of one transfer function in the s-plane.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    output, input : str, optional
        Signals; default to the model's main pair.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    matplotlib.figure.Figure
    """
    g = model.tf(output, input, **params)
    poles, zeros = g.poles(), g.zeros()
    fig = _figure(5.0, 3.6)
    ax = fig.add_subplot()
    ax.axhline(0, color="0.6", lw=0.8)
    ax.axvline(0, color="0.6", lw=0.8)
    ax.plot(poles.real, poles.imag, "x", ms=10, mew=2, label=f"poles ({len(poles)})")
    if len(zeros):
        ax.plot(zeros.real, zeros.imag, "o", ms=9, mfc="none", mew=2,
                label=f"zeros ({len(zeros)})")
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    ax.set_title(f"{model.title}: poles and zeros of {g.output_labels[0]}/{g.input_labels[0]}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return fig


def _phase(g, omega, response):
    """Unwrapped phase [deg], on the branch set by the low-frequency form.

    At low frequency ``G(jω) ~ K / (jω)^n`` with ``n`` the excess of poles
    over zeros at the origin, so the phase starts at ``-90 n`` degrees, plus
    180 when ``K < 0``; ``np.unwrap`` alone starts wherever ``np.angle``
    happens to land (+180 for a double integrator instead of -180).
    """
    tiny = 1e-9 * max(1.0, float(omega[0]))
    n = int(np.sum(np.abs(g.poles()) < tiny)) - int(np.sum(np.abs(g.zeros()) < tiny))
    low = response[0] * (1j * omega[0]) ** n
    start = -90.0 * n + (180.0 if low.real < 0 else 0.0)
    phase = np.degrees(np.unwrap(np.angle(response)))
    return phase + 360.0 * np.round((start - phase[0]) / 360.0)


def bode_figure(model, pairs=None, omega=None, curves=None, **params):
    """Bode magnitude (and phase) of one or more transfer functions.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    pairs : sequence of (output, input), optional
        Transfer functions to plot; default the main pair.
    omega : array_like, optional
        Frequencies [rad/s]; default spans two decades beyond the poles.
    curves : dict, optional
        ``{label: overrides}`` of parameter values, one curve per label
        and pair.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    matplotlib.figure.Figure
    """
    pairs = pairs or [(None, None)]
    curves = curves or {"": {}}
    systems = [(f"{label} " if label else "", model.tf(o, i, **{**params, **over}))
               for label, over in curves.items() for o, i in pairs]
    if omega is None:
        poles = np.concatenate([np.abs(g.poles()) for _, g in systems] + [np.array([])])
        poles = poles[poles > 0]
        low, high = (poles.min(), poles.max()) if poles.size else (1.0, 1.0)
        omega = np.logspace(np.log10(low) - 2, np.log10(high) + 2, 2000)
    omega = np.asarray(omega, dtype=float)
    fig = _figure(6.4, 5.0)
    mag_ax, phase_ax = fig.subplots(2, 1, sharex=True)
    for label, g in systems:
        response = g(1j * omega)
        name = f"{label}{g.output_labels[0]}/{g.input_labels[0]}"
        mag_ax.loglog(omega, np.abs(response), label=name)
        phase_ax.semilogx(omega, _phase(g, omega, response), label=name)
    mag_ax.set_ylabel("magnitude |G(jω)|")
    phase_ax.set_ylabel("phase [deg]")
    phase_ax.set_xlabel("frequency ω [rad/s]")
    mag_ax.set_title(f"{model.title}: frequency response")
    for ax in (mag_ax, phase_ax):
        ax.grid(True, which="both", alpha=0.3)
    mag_ax.legend(loc="best")
    return fig
