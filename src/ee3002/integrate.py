"""Integration of a model's nonlinear equations (the pendulum), by scipy.

:meth:`ee3002.Model.step` with ``linear=False`` integrates ``x' = f(x, u)``
for a constant (step) input with ``scipy.integrate.odeint`` (LSODA: Adams
up to order 12, switching to BDF where the problem turns stiff), calling a
right-hand side that sympy prints from the model's equations
(:func:`lambdify_system`).

Why LSODA through ``odeint``: its stepping loop is compiled, so a step costs
little more than its right-hand-side calls (about 1 µs each from Python),
and it returns every sample in one call.  Measured on the 2-core machine,
nonlinear pendulum over 10 s at rtol 1e-11, atol 1e-14, 1001 samples (best
of 5, error against DOP853 at rtol 1e-13; ``python benchmarks/nonlinear.py``
repeats the comparison):

=========================  =======================  ======================
integrator                 defaults (1 N·m)         15 N·m (over the top)
=========================  =======================  ======================
``odeint`` (LSODA)         4.4 ms, 1413 calls       19 ms, 8554 calls
``odeint`` + Jacobian      6.1 ms, 1402 calls       24 ms, 8554 calls
``ode("dop853")``          50 ms (a call a sample)  58 ms
``solve_ivp`` DOP853       48 ms, 2216 calls        228 ms, 15449 calls
``solve_ivp`` LSODA + jac  31 ms, 1288 calls        114 ms, 8649 calls
``solve_ivp`` Radau + jac  2409 ms, 43855 calls     6622 ms
=========================  =======================  ======================

Errors: ``odeint`` 6e-11 rad (defaults) and 7e-8 rad (15 N·m, 722 rad
travelled), inside the 1e-6 rad the tests require.  The model asks for rtol
1e-12 with steps of at most half a sample interval (:data:`HMAX_PER_SAMPLE`,
:data:`ee3002.system.NONLINEAR_RTOL`): 2e-13 and 1.4e-8 rad, 2400 and 10000
calls.  The analytic Jacobian (sympy's) does not help: the problem is not
stiff, Adams steps never use it.  ``solve_ivp`` takes its steps in Python (30 to 100 µs each), so it
only serves the short event search of :meth:`Integrator.simulate`.

A pendulum that spins many turns within ``t_final`` needs right-hand-side
calls in proportion (about 30 a turn): the sliders' fastest corner (m = l
= 0.1, g = 25, a 20 N·m step) travels 10^6 rad in 10 s, 5 million calls, 10
to 20 s.  Explorers therefore stop such a curve where it leaves a bound
(``stop`` of :meth:`Integrator.simulate`, the model's
:attr:`ee3002.Model.explorer_stop`), a few turns in.

:func:`dop853_tableau` gives the in-page explorer (:mod:`ee3002.web.spec`)
the Dormand–Prince 8(5,3) coefficients for its JavaScript integrator.
"""

from __future__ import annotations

import functools
import warnings
from typing import NamedTuple

import numpy as np
import sympy as sp

__all__ = ["Integrator", "Simulation", "dop853_tableau", "lambdify_system"]

#: Most internal steps between two samples (``odeint``'s ``mxstep``).
MAX_STEPS = 5_000_000
#: Longest step, as a fraction of the shortest sample interval (``odeint``'s
#: ``hmax``).  Unbounded, LSODA's Adams steps on a slow oscillation grow past
#: the sample interval and its global error wanders with the tolerance
#: (``python benchmarks/nonlinear.py``, theta over 10 s of the default
#: pendulum: 6.3e-11 rad at rtol 1e-11, 8.1e-12 at 1e-12, 2.8e-13 at 1e-13);
#: half an interval gives 5.7e-14, 1.7e-13 and 6.4e-14 rad, for 2392, 2922
#: and 2346 evaluations instead of 1413, 2521 and 1862.
HMAX_PER_SAMPLE = 0.5
#: Samples in the first piece of a stopping integration; each next piece is
#: twice as long (see :meth:`Integrator.simulate`).
FIRST_PIECE = 16


@functools.cache
def dop853_tableau():
    """The Dormand–Prince 8(5,3) coefficients, scipy's (``scipy.integrate.DOP853``).

    Returns
    -------
    a : numpy.ndarray
        ``(12, 12)``: row ``s`` combines the stages before stage ``s``.
    b : numpy.ndarray
        ``(12,)``: the 8th-order solution.
    e3, e5 : numpy.ndarray
        ``(13,)``: the 3rd- and 5th-order error estimates (the last entry,
        for the derivative at the new state, is 0).

    The in-page explorer (:mod:`ee3002.web.spec`) integrates with these.
    """
    from scipy.integrate import DOP853

    stages = DOP853.n_stages
    return tuple(np.ascontiguousarray(m) for m in
                 (DOP853.A[:stages, :stages], DOP853.B, DOP853.E3, DOP853.E5))


class Simulation(NamedTuple):
    """What :meth:`Integrator.simulate` returns."""

    #: ``(len(times), n_states)``; NaN after a stop.
    states: np.ndarray
    #: ``(len(times), n_outputs)``; NaN after a stop.
    outputs: np.ndarray
    #: Right-hand-side evaluations used.
    evaluations: int
    #: Time [s] at which the stopping output reached its bound, else ``None``.
    stopped: float | None


class Integrator:
    """``x' = f(x, u; p)`` with outputs ``y = h(x, u; p)``, as Python functions.

    Built by :func:`lambdify_system`; call :meth:`simulate`.
    """

    def __init__(self, rhs, constants, outputs, n_states, n_outputs):
        self._rhs, self._constants, self._outputs = rhs, constants, outputs
        self.n_states, self.n_outputs = n_states, n_outputs

    def outputs(self, states, u, p):
        """Every output at every state: ``(len(states), n_outputs)``."""
        states = np.asarray(states, dtype=float)
        values = self._outputs(states.T, u, p)
        return np.column_stack([np.broadcast_to(np.asarray(v, dtype=float), states.shape[:1])
                                for v in values]) if values else np.empty((len(states), 0))

    def _odeint(self, x0, times, args, rtol, atol):
        from scipy.integrate import odeint

        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # failures are reported through `info`
            try:
                states, info = odeint(self._rhs, x0, times, args=args, tfirst=True, rtol=rtol,
                                      atol=atol, mxstep=MAX_STEPS, full_output=True,
                                      hmax=HMAX_PER_SAMPLE * float(np.min(np.diff(times))))
            except (ArithmeticError, ValueError) as exc:  # e.g. math.sin(inf)
                raise RuntimeError(f"integration failed: {exc}") from None
        evaluations = int(info["nfe"][-1]) if len(info["nfe"]) else 0
        if info["message"] != "Integration successful." or not np.all(np.isfinite(states)):
            reached = float(info["tcur"][-1]) if len(info["tcur"]) else float(times[0])
            raise RuntimeError(f"integration failed at t = {reached:.6g} s after "
                               f"{evaluations} evaluations ({info['message']}): the solution "
                               "left the finite numbers or needed more than "
                               f"{MAX_STEPS} steps between two samples")
        return states, evaluations

    def simulate(self, x0, u, p, times, rtol, atol, stop=None):
        """States and outputs at `times`, from `x0` at ``times[0]``.

        Parameters
        ----------
        x0 : array_like
            Initial state (the model's state units).
        u : array_like
            Constant inputs (the inputs' units).
        p : array_like
            Parameter values, in the order given to :func:`lambdify_system`.
        times : array_like
            Increasing sample times [s], at least two.
        rtol, atol : float
            Relative and absolute local error tolerances of each step.
        stop : tuple of (int, float), optional
            ``(k, bound)``: stop where ``|y_k|`` first reaches ``bound`` (in
            output ``k``'s unit); the samples after that time are NaN.  The
            integration runs in pieces of :data:`FIRST_PIECE`, then twice as
            many samples each, so it goes at most about twice as far as the
            stop; the time itself is found by ``solve_ivp`` (DOP853, same
            tolerances) with an event within its sample interval.

        Returns
        -------
        Simulation
            ``states``, ``outputs``, ``evaluations`` and ``stopped`` (the
            stop's time [s], or ``None``).

        Raises
        ------
        RuntimeError
            When the integration fails (non-finite values, or more than
            ``MAX_STEPS`` steps between two samples).
        """
        times = np.ascontiguousarray(times, dtype=float)
        x0 = np.array(x0, dtype=float).reshape(-1)
        u, p = (np.asarray(v, dtype=float).reshape(-1) for v in (u, p))
        args = (*self._constants(u.tolist(), p.tolist()), *u.tolist(), *p.tolist())
        rtol, atol = float(rtol), float(atol)
        if stop is None:
            states, evaluations = self._odeint(x0, times, args, rtol, atol)
            return Simulation(states, self.outputs(states, u, p), evaluations, None)
        k, bound = int(stop[0]), abs(float(stop[1]))
        states = np.full((len(times), self.n_states), np.nan)
        states[0] = x0
        start, size, evaluations = 0, FIRST_PIECE, 0
        while start < len(times) - 1:
            end = min(start + size, len(times) - 1)
            piece, n = self._odeint(states[start], times[start:end + 1], args, rtol, atol)
            evaluations += n
            outside = np.flatnonzero(np.abs(self.outputs(piece, u, p)[:, k]) >= bound)
            if outside.size:
                first = start + int(outside[0])  # > start unless it starts outside
                if first == 0:
                    return self._finish(states, u, p, evaluations, float(times[0]))
                states[start:first] = piece[:first - start]
                when, n = self._stop_time(states[first - 1], times[first - 1], times[first],
                                          args, k, bound, u, p, rtol, atol)
                return self._finish(states, u, p, evaluations + n, when)
            states[start:end + 1] = piece
            start, size = end, 2 * size
        return self._finish(states, u, p, evaluations, None)

    def _finish(self, states, u, p, evaluations, stopped):
        outputs = self.outputs(states, u, p)
        outputs[~np.all(np.isfinite(states), axis=1)] = np.nan
        return Simulation(states, outputs, evaluations, stopped)

    def _stop_time(self, x, t0, t1, args, k, bound, u, p, rtol, atol):
        """When ``|y_k|`` reaches `bound` between samples ``t0`` and ``t1``."""
        from scipy.integrate import solve_ivp

        def event(_t, state, *_args):
            return abs(float(self.outputs(state[None, :], u, p)[0, k])) - bound

        event.terminal, event.direction = True, 1.0
        solution = solve_ivp(self._rhs, (t0, t1), x, method="DOP853", args=args, rtol=rtol,
                             atol=atol, events=event)
        crossings = solution.t_events[0]
        return (float(crossings[0]) if crossings.size else float(t1)), int(solution.nfev)


def lambdify_system(rhs, outputs, states, inputs, parameters):
    """Python functions of a first-order system for :meth:`Integrator.simulate`.

    Parameters
    ----------
    rhs : sequence of sympy.Expr
        ``f(x, u; p)``, one expression a state; no explicit time.
    outputs : sequence of sympy.Expr
        ``h(x, u; p)``, one expression an output.
    states, inputs, parameters : sequence of sympy.Symbol
        The symbols, in the order of the arrays given to ``simulate``.

    Returns
    -------
    Integrator
        The right-hand side printed by ``sympy.lambdify`` with ``math``
        functions (``odeint`` calls it one state at a time, about 1 µs a
        call), the outputs with numpy's (evaluated on every sample at once).

    Raises
    ------
    ValueError
        When an expression holds a symbol that is neither a state, an input
        nor a parameter.
    """
    rhs, outputs = [sp.sympify(e) for e in rhs], [sp.sympify(e) for e in outputs]
    states, inputs, parameters = list(states), list(inputs), list(parameters)
    free = set().union(*(e.free_symbols for e in [*rhs, *outputs])) \
        - set(states) - set(inputs) - set(parameters)
    if free:
        raise ValueError(f"lambdify_system: symbols {sorted(map(str, free))} are neither "
                         "states, inputs nor parameters")
    from ee3002.web.spec import _split_constants

    # The parts of f made of inputs and parameters alone are computed once per
    # simulation (``constants``), and the state reaches f as Python floats
    # (``tolist``): numpy scalars make each call slower.  Measured on the
    # 15 N·m pendulum, 10085 calls, median of 15 runs interleaved
    # (loaded machine): plain
    # lambdify 38 ms, constants split 34 ms, split and floats 24 ms.
    split, constants = _split_constants(rhs, states)
    time = sp.Dummy("t")
    names = list(constants)
    flat = sp.lambdify([time, *states, *names, *inputs, *parameters], split, "math")

    def f(t, x, *args):
        return flat(t, *x.tolist(), *args)

    c = sp.lambdify([inputs, parameters], list(constants.values()), "math")
    h = sp.lambdify([states, inputs, parameters], list(outputs), "numpy")
    return Integrator(f, c, h, len(states), len(outputs))
