"""The lecture's "Simulink" models, rebuilt as python-control block diagrams.

The slides build the pendulum and the satellite from integrator blocks
(``1/s``), gains and a summing junction.  Here each block is a small
python-control system (:func:`control.tf` for gains and integrators,
:func:`control.nlsys` for the pendulum's ``sin``), wired by signal name
with :func:`control.interconnect`, and simulated with
:func:`control.input_output_response`.  Parameter values come from the
model (``model.values(**params)``, validated), so the block diagram and the
model describe the same system; the tests check that both give the same
response.

Examples
--------
>>> import ee3002
>>> from ee3002 import blockdiagram
>>> loop = blockdiagram.pendulum_loop(ee3002.model("pendulum"), linear=False)
>>> resp = blockdiagram.simulate(loop, t_final=10.0, amplitude=1.0)
>>> round(float(resp.outputs.max()), 3)
0.205
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["pendulum_loop", "satellite_double_integrator", "simulate", "integrator", "gain",
           "response_figure", "SOLVER"]

#: Integrator settings of :func:`simulate`: an 8th-order Runge-Kutta method
#: with tolerances tight enough to agree with the exact linear solution to
#: better than 1e-6.
SOLVER = {"solve_ivp_method": "DOP853",
          "solve_ivp_kwargs": {"rtol": 1e-11, "atol": 1e-12}}


def _check_model(model, name):
    from ee3002.catalog import model as lookup

    if isinstance(model, str):
        model = lookup(model)
    if model.name != name:
        raise ValueError(f"expected the {name!r} model, got {model.name!r}")
    return model


def integrator(input, output, name=None):
    """An integrator block ``1/s``.

    Parameters
    ----------
    input, output : str
        Signal names.
    name : str, optional
        Block name.

    Returns
    -------
    control.TransferFunction
        ``1/s`` with named input and output.
    """
    import control

    return control.tf([1.0], [1.0, 0.0], inputs=input, outputs=output, name=name)


def gain(k, input, output, name=None):
    """A static gain block.

    Parameters
    ----------
    k : float
        Gain, in output units per input unit.
    input, output : str
        Signal names.
    name : str, optional
        Block name.

    Returns
    -------
    control.TransferFunction
        The constant ``k`` with named input and output.
    """
    import control

    return control.tf([float(k)], [1.0], inputs=input, outputs=output, name=name)


def pendulum_loop(model, linear=True, **params):
    """The pendulum as two integrators in a loop (the slide's Simulink model).

    ::

        Tc --[1/(m l^2)]--(+)-- theta'' --[1/s]-- theta' --[1/s]--+-- theta
                           ^                                       |
                           +------[ -(g/l) sin(theta) ]------------+

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``pendulum`` model (or its name).
    linear : bool, optional
        ``True`` (default): the feedback block is the gain ``-(g/l)``, the
        linearisation about theta = 0; ``False``: the nonlinearity
        ``-(g/l) sin(theta)``.
    **params : float
        ``m`` [kg], ``l`` [m], ``g`` [m/s²]; the model's defaults fill the
        rest.

    Returns
    -------
    control.InterconnectedSystem
        Input ``Tc`` [N·m], output ``theta`` [rad]; internal signals
        ``Tc_scaled`` and ``gravity`` [rad/s²], ``theta_ddot``
        [rad/s²], ``theta_dot`` [rad/s].  With ``linear=True`` it is a
        linear state-space system.

    Raises
    ------
    ValueError
        For another model, an unknown parameter or a non-physical value.
    """
    import control

    model = _check_model(model, "pendulum")
    v = model.values(**params)
    m, l, g = v["m"], v["l"], v["g"]
    if linear:
        feedback = gain(-g / l, "theta", "gravity", name="gravity")
    else:
        feedback = control.nlsys(
            None, lambda _t, _x, u, _params: np.array([-(g / l) * np.sin(u[0])]),
            inputs="theta", outputs="gravity", name="gravity")
    blocks = [
        gain(1.0 / (m * l**2), "Tc", "Tc_scaled", name="input_gain"),
        control.summing_junction(inputs=["Tc_scaled", "gravity"], output="theta_ddot",
                                 name="sum"),
        integrator("theta_ddot", "theta_dot", name="integrator_1"),
        integrator("theta_dot", "theta", name="integrator_2"),
        feedback,
    ]
    return control.interconnect(
        blocks, inputs="Tc", outputs="theta",
        name="pendulum_loop_linear" if linear else "pendulum_loop_nonlinear")


def satellite_double_integrator(model, **params):
    """The satellite as two integrators in series.

    ::

        Fc --[d/I]--(+)-- theta'' --[1/s]-- theta' --[1/s]-- theta
        Md --[1/I]---^

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``satellite`` model (or its name).
    **params : float
        ``I`` [kg·m²], ``d`` [m]; the model's defaults fill the rest.

    Returns
    -------
    control.StateSpace
        Inputs ``Fc`` [N] and ``Md`` [N·m], output ``theta`` [rad].

    Raises
    ------
    ValueError
        For another model, an unknown parameter or a non-physical value.
    """
    import control

    model = _check_model(model, "satellite")
    v = model.values(**params)
    blocks = [
        gain(v["d"] / v["I"], "Fc", "thruster_acc", name="thruster_gain"),
        gain(1.0 / v["I"], "Md", "disturbance_acc", name="disturbance_gain"),
        control.summing_junction(inputs=["thruster_acc", "disturbance_acc"],
                                 output="theta_ddot", name="sum"),
        integrator("theta_ddot", "theta_dot", name="integrator_1"),
        integrator("theta_dot", "theta", name="integrator_2"),
    ]
    return control.interconnect(blocks, inputs=["Fc", "Md"], outputs="theta",
                                name="satellite_double_integrator")


def simulate(system, timepts=None, t_final=10.0, amplitude=1.0, input=None):
    """Step response of a block diagram from rest.

    Parameters
    ----------
    system : control.InputOutputSystem
        E.g. from :func:`pendulum_loop`.
    timepts : array_like, optional
        Evenly spaced times [s] from 0; default 1001 points up to
        `t_final`.
    t_final : float, optional
        End time [s] when `timepts` is not given.
    amplitude : float or dict, optional
        Size of the step in `input`, in its unit (N·m for a torque), or
        ``{input name: size}`` for steps in several inputs at once.
    input : str, optional
        Input that steps (default: the first); ignored when `amplitude`
        is a dict.

    Returns
    -------
    control.TimeResponseData
        ``.time`` [s], ``.outputs`` (1-D for a single output).

    Raises
    ------
    ValueError
        For an unknown input, a non-finite amplitude or a bad time grid.
    """
    import control

    from ee3002.system import N_TIMEPTS

    if timepts is None:
        t_final = float(t_final)
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final = {t_final!r} s must be finite and > 0 s")
        timepts = np.linspace(0.0, t_final, N_TIMEPTS)
    timepts = np.asarray(timepts, dtype=float)
    if timepts.ndim != 1 or timepts.size < 2 or timepts[0] != 0 \
            or not np.all(np.isfinite(timepts)) or np.any(np.diff(timepts) <= 0) \
            or not np.allclose(np.diff(timepts), timepts[1] - timepts[0]):
        raise ValueError("timepts must be finite, evenly spaced, start at 0 s and have at "
                         "least 2 points [s]")
    names = list(system.input_labels)
    steps = dict(amplitude) if isinstance(amplitude, dict) else \
        {names[0] if input is None else input: amplitude}
    u = np.zeros((len(names), timepts.size))
    for name, size in steps.items():
        if name not in names:
            raise ValueError(f"unknown input {name!r} of {system.name}; valid inputs: "
                             + ", ".join(names))
        size = float(size)
        if not math.isfinite(size):
            raise ValueError(f"step size in {name} = {size!r} must be finite")
        u[names.index(name)] = size
    return control.input_output_response(system, timepts, u,
                                         squeeze=True if system.noutputs == 1 else None,
                                         **SOLVER)


def response_figure(responses, title=None, ylabel=None, styles=None):
    """Several time responses on one set of axes.

    Parameters
    ----------
    responses : dict
        ``{label: response}``, each a :class:`control.TimeResponseData`
        with one output, or a ``(time, values)`` pair.
    title, ylabel : str, optional
        Axes title and y label (with unit); the x axis is time [s].
    styles : dict, optional
        ``{label: matplotlib line keywords}``, e.g. ``{"block diagram":
        {"ls": "--"}}``.

    Returns
    -------
    matplotlib.figure.Figure
        Not registered with pyplot.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 3.4), dpi=96, layout="constrained")
    ax = fig.add_subplot()
    for label, resp in responses.items():
        time, values = (resp.time, resp.outputs) if hasattr(resp, "time") else resp
        ax.plot(np.asarray(time), np.ravel(values), label=label,
                **(styles or {}).get(label, {}))
    ax.set_xlabel("time t [s]")
    if ylabel:
        ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return fig
