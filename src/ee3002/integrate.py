"""Compiled integration of a model's nonlinear equations (the pendulum).

:meth:`ee3002.Model.step` with ``linear=False`` integrates ``x' = f(x, u)``
for a constant (step) input with the adaptive Dormand–Prince 8(5,3) method
(Hairer, Nørsett and Wanner, *Solving Ordinary Differential Equations I*,
§II.10; the coefficients are scipy's, ``scipy.integrate.DOP853``), every
step ending on a sample time so that samples are never interpolated.

Why compiled: a slider move must answer within a few milliseconds, and a
pendulum that swings or spins many times within ``t_final`` needs 10^4 to
10^6 right-hand-side evaluations at the tolerance used here.  Called from
Python (LSODA through ``scipy.integrate.odeint``) each evaluation costs
about a microsecond; compiled with numba together with the integrator it
costs a few tens of nanoseconds.

The right-hand side is printed from the sympy equations into a small module
together with the integrator's source (numba does not cache on disk a
function that receives another compiled function as an argument, so the
integrator calls the right-hand side as a global of its own file).  The module is
written once under a name that hashes its text, in :func:`cache_dir`, so the
compilation (a few seconds) happens once per machine and later processes
load it in a fraction of a second.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import inspect
import os
import sys
import tempfile
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["Integrator", "cache_dir", "compile_system", "dop853_tableau"]

#: Most steps one integration may take (about 0.5 µs each for the pendulum).
MAX_STEPS = 20_000_000


def cache_dir():
    """Folder for the generated modules and numba's compiled code.

    Returns
    -------
    pathlib.Path
        ``$EE3002_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/ee3002`` (by
        default ``~/.cache/ee3002``); a fresh temporary folder when that
        cannot be written (nothing is then kept between processes).
    """
    explicit = os.environ.get("EE3002_CACHE_DIR")
    if explicit:
        folder = Path(explicit)
    else:
        base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
        folder = Path(base) / "ee3002"
    folder = folder / "nonlinear"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder):  # can we write here?
            pass
    except OSError:
        folder = Path(tempfile.mkdtemp(prefix="ee3002-nonlinear-"))
    return folder


def _dop853(x, u, p, times, rtol, atol, a, b, e3, e5, states):
    """Integrate ``x' = rhs(x, u, p)`` from ``times[0]`` through every sample.

    Copied into each generated module, where ``rhs`` is that module's
    right-hand side, and compiled there by numba (nopython).  Writes the
    state at ``times[i]`` into ``states[i]`` and returns the number of
    right-hand-side evaluations, or minus that number when the step size
    collapsed (non-finite values) or ``MAX_STEPS`` ran out.
    """
    n = x.shape[0]
    k = np.empty((13, n))
    stage = np.empty(n)
    new = np.empty(n)
    rhs(x, u, p, k[0])  # noqa: F821 (the generated module's)
    states[0, :] = x
    t = times[0]
    h = (times[1] - times[0]) / 4.0 if times.shape[0] > 1 else 0.0
    evaluations, steps = 1, 0
    for i in range(1, times.shape[0]):
        while t < times[i]:
            steps += 1
            if steps > MAX_STEPS:
                return -evaluations
            last = t + h >= times[i]
            hs = times[i] - t if last else h
            for s in range(1, 12):
                for c in range(n):
                    v = 0.0
                    for j in range(s):
                        v += a[s, j] * k[j, c]
                    stage[c] = x[c] + hs * v
                rhs(stage, u, p, k[s])  # noqa: F821
            for c in range(n):
                v = 0.0
                for j in range(12):
                    v += b[j] * k[j, c]
                new[c] = x[c] + hs * v
            rhs(new, u, p, k[12])  # noqa: F821
            evaluations += 12
            # scipy's DOP853 error norm: the 5th-order estimate, damped by
            # the 3rd-order one, over atol + rtol * max(|x|, |x_new|).
            err5, err3 = 0.0, 0.0
            for c in range(n):
                scale = atol + rtol * max(abs(x[c]), abs(new[c]))
                d5, d3 = 0.0, 0.0
                for j in range(13):
                    d5 += e5[j] * k[j, c]
                    d3 += e3[j] * k[j, c]
                err5 += (d5 / scale) ** 2
                err3 += (d3 / scale) ** 2
            if err5 == 0.0 and err3 == 0.0:
                error = 0.0
            else:
                error = hs * err5 / np.sqrt((err5 + 0.01 * err3) * n)
            if not error <= 1.0:  # rejected (or NaN): shrink and retry
                factor = 0.2
                if np.isfinite(error):
                    factor = max(0.2, 0.9 * error ** -0.125)
                h = hs * factor
                if not h > 1e-14 * max(abs(t), abs(times[i])):
                    return -evaluations
                continue
            grow = 10.0 if error == 0.0 else min(10.0, 0.9 * error ** -0.125)
            x[:] = new
            k[0, :] = k[12]
            if last:
                t = times[i]
                h = max(h, hs * grow)
            else:
                t = t + hs
                h = hs * grow
        states[i, :] = x
    return evaluations


def _outputs(states, u, p, y):
    """Every output at every sample: ``y[i] = output(states[i], u, p)``."""
    for i in range(states.shape[0]):
        output(states[i], u, p, y[i])  # noqa: F821 (the generated module's)


_MODULE = '''\
"""Generated by ee3002.integrate; do not edit (the name hashes the text)."""
import math

import numba
import numpy as np

MAX_STEPS = {max_steps}


@numba.njit(cache=True)
def rhs(x, u, p, out):
{rhs}


@numba.njit(cache=True)
def output(x, u, p, out):
{output}


@numba.njit(cache=True)
{dop853}

@numba.njit(cache=True)
{outputs}
'''


class _Printer(PythonCodePrinter):
    """Python code whose functions are ``math``'s (numba compiles those)."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": True, "standard": "python3"})


def _assignments(target, expressions, names):
    printer = _Printer()
    lines = [f"    {target}[{i}] = {printer.doprint(e.xreplace(names))}"
             for i, e in enumerate(expressions)]
    return "\n".join(lines) or "    pass"


@functools.cache
def _load(text):
    digest = hashlib.sha256(text.encode()).hexdigest()[:20]
    path = cache_dir() / f"system_{digest}.py"
    if not path.exists():
        partial = path.with_suffix(f".{os.getpid()}.tmp")
        partial.write_text(text, encoding="utf-8")
        os.replace(partial, path)  # atomic: concurrent processes see all or nothing
    spec = importlib.util.spec_from_file_location(f"ee3002_generated_{digest}", path)
    module = importlib.util.module_from_spec(spec)
    # Registered before it runs: numba's cached code re-imports its module by name.
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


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

    Both this module and the in-page explorer (:mod:`ee3002.web.spec`) use
    these, so that python and the page take the same steps.
    """
    from scipy.integrate import DOP853

    stages = DOP853.n_stages
    return tuple(np.ascontiguousarray(m) for m in
                 (DOP853.A[:stages, :stages], DOP853.B, DOP853.E3, DOP853.E5))


class Integrator:
    """A compiled ``x' = f(x, u; p)`` with outputs ``y = h(x, u; p)``.

    Built by :func:`compile_system`; call :meth:`simulate`.
    """

    def __init__(self, module, n_states, n_outputs):
        self._module, self.n_states, self.n_outputs = module, n_states, n_outputs

    def simulate(self, x0, u, p, times, rtol, atol):
        """States and outputs at `times`, from `x0` at ``times[0]``.

        Parameters
        ----------
        x0 : array_like
            Initial state (the model's state units).
        u : array_like
            Constant inputs (the inputs' units).
        p : array_like
            Parameter values, in the order given to :func:`compile_system`.
        times : array_like
            Increasing sample times [s].
        rtol, atol : float
            Relative and absolute local error tolerances of each step.

        Returns
        -------
        states : numpy.ndarray
            ``(len(times), n_states)``.
        outputs : numpy.ndarray
            ``(len(times), n_outputs)``.
        evaluations : int
            Right-hand-side evaluations used.

        Raises
        ------
        RuntimeError
            When the integration fails (non-finite values, or more than
            ``MAX_STEPS`` steps).
        """
        times = np.ascontiguousarray(times, dtype=float)
        x = np.array(x0, dtype=float)
        u = np.array(u, dtype=float).reshape(-1)
        p = np.array(p, dtype=float).reshape(-1)
        states = np.empty((len(times), self.n_states))
        evaluations = self._module._dop853(x, u, p, times, float(rtol), float(atol),
                                           *dop853_tableau(), states)
        if evaluations < 0:
            raise RuntimeError(f"integration failed after {-evaluations} evaluations: "
                               "the solution left the finite numbers or needed more than "
                               f"{MAX_STEPS} steps")
        outputs = np.empty((len(times), self.n_outputs))
        self._module._outputs(states, u, p, outputs)
        return states, outputs, evaluations


def compile_system(rhs, outputs, states, inputs, parameters):
    """Compile a first-order system for :meth:`Integrator.simulate`.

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
        Compiled on first use on this machine (a few seconds), loaded from
        :func:`cache_dir` afterwards; the same object for the same system
        within a process.
    """
    names = {}
    for array, symbols in (("x", states), ("u", inputs), ("p", parameters)):
        names.update({s: sp.Symbol(f"{array}[{i}]") for i, s in enumerate(symbols)})
    free = set().union(*(sp.sympify(e).free_symbols for e in [*rhs, *outputs])) - set(names)
    if free:
        raise ValueError(f"compile_system: symbols {sorted(map(str, free))} are neither "
                         "states, inputs nor parameters")
    text = _MODULE.format(
        max_steps=MAX_STEPS,
        rhs=_assignments("out", rhs, names),
        output=_assignments("out", outputs, names),
        dop853=inspect.getsource(_dop853),
        outputs=inspect.getsource(_outputs))
    return Integrator(_load(text), len(states), len(outputs))
