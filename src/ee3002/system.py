"""The :class:`Model`: a lecture example's equations plus everything derived.

A model is declared by its physics only: parameters, signals and the
time-domain equations as the slides write them.  Transfer functions, state
space and linearisations are derived from those equations by sympy
(:mod:`ee3002.derive`) on first use and cached; numbers are substituted
through lambdified functions, so a slider move costs microseconds, not a
symbolic substitution.
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np
import sympy as sp

from ee3002 import derive
from ee3002 import printing
from ee3002.blas import single_threaded
from ee3002.expm import step_samples
from ee3002.printing import latex

__all__ = ["Model", "Stop"]

#: Default number of time points in a step response.
N_TIMEPTS = 1001
#: Fastest pole times sample interval beyond which a structural parameter
#: (e.g. ``La``) counts as zero in :meth:`Model.step`.
STIFF_LIMIT = 1e8
#: Tolerances of each step of the nonlinear integration (:mod:`ee3002.integrate`).
#: At 1e-12 (steps at most half a sample interval) theta is within 8.7e-12 rad
#: of DOP853 at rtol 1e-13 where it swings near the top (m = 0.5, l = 0.3, g =
#: 20, 2 N·m) and 1.4e-8 rad at 15 N·m (722 rad); at 1e-11 the first was
#: 3.5e-10 rad, too far for the in-page integrator's 1e-8 relative agreement
#: near theta = 0 (``python benchmarks/nonlinear.py``).
NONLINEAR_RTOL = 1e-12
NONLINEAR_ATOL = 1e-15


class Model:
    """A lecture model: equations of motion plus metadata.

    Parameters
    ----------
    name : str
        Registry name, e.g. ``"quarter_car"``.
    title : str
        Human-readable title.
    parameters : sequence of Parameter
        Physical parameters, in the order sliders show them.
    inputs : sequence of Signal
        Input signals, main input first.
    outputs : sequence of Signal
        Output signals, main output first.
    equations : sequence of sympy.Eq
        Time-domain equations as the lecture writes them.
    t_final : float
        Default duration of a step response [s].
    internal : sequence of Signal, optional
        Unknown signals that are neither inputs nor outputs (e.g. a gear's
        mesh torque).
    operating_point : dict, optional
        ``{signal name: value}`` about which :meth:`tf`, :meth:`ss` and
        :meth:`step` linearise a nonlinear model (default: all zero).
    step_amplitude : float, optional
        Typical step size for plots and explorers, in the main input's unit
        (e.g. 500 N for the cruise control).
    step_bounds : tuple of float, optional
        Range of the explorers' step-size slider; default
        ``(0, 4 * step_amplitude)``.
    """

    def __init__(self, name, title, parameters, inputs, outputs, equations, t_final,
                 internal=(), operating_point=None, step_amplitude=1.0, step_bounds=None):
        self.name = name
        self.title = title
        self.parameters = {p.name: p for p in parameters}
        self.signals = {sig.name: sig for sig in (*inputs, *outputs, *internal)}
        self.inputs = tuple(sig.name for sig in inputs)
        self.outputs = tuple(sig.name for sig in outputs)
        self.internal = tuple(sig.name for sig in internal)
        #: The equations as the model file declares them (built under
        #: ``sympy.evaluate(False)``: the slide's term and factor order), for
        #: printing; :attr:`equations` is the same, evaluated, for computing.
        self.declared_equations = list(equations)
        self.equations = [printing.evaluated(eq) for eq in equations]
        #: ``True`` for a linearisation about a non-zero equilibrium: its
        #: signals are deviations and print as ``\\delta x``.
        self.deviations = False
        self.t_final = float(t_final)
        self.operating_point = dict(operating_point or {})
        self.step_amplitude = float(step_amplitude)
        self.step_bounds = tuple(float(v) for v in (step_bounds or (0.0, 4 * step_amplitude)))
        if len(self.equations) != len(self.outputs) + len(self.internal):
            raise ValueError(f"{name}: need one equation per output or internal signal")

    def __repr__(self):
        return f"<ee3002 model {self.name!r}: {self.title}>"

    # ------------------------------------------------------------------ signals
    @property
    def _unknowns(self):
        return [self.signals[n].symbol for n in (*self.outputs, *self.internal)]

    @property
    def _input_symbols(self):
        return [self.signals[n].symbol for n in self.inputs]

    @property
    def _all_signals(self):
        return self._unknowns + self._input_symbols

    @property
    def _names(self):
        return {sig.symbol: name for name, sig in self.signals.items()}

    def _check_signal(self, name, kind):
        valid = self.outputs if kind == "output" else self.inputs
        if name is None:
            return valid[0]
        if name not in valid:
            raise ValueError(
                f"unknown {kind} {name!r} of model {self.name!r}; valid {kind}s: "
                + ", ".join(repr(v) for v in valid)
            )
        return name

    # --------------------------------------------------------------- parameters
    def values(self, **params):
        """Validated parameter values, defaults filling the rest.

        Parameters
        ----------
        **params : float
            Parameter values by name, in each parameter's unit.

        Returns
        -------
        dict
            ``{name: float}`` for every parameter, in declaration order.

        Raises
        ------
        ValueError
            For an unknown name or a non-physical value.
        """
        unknown = set(params) - set(self.parameters)
        if unknown:
            raise ValueError(
                f"unknown parameter {sorted(unknown)[0]!r} of model {self.name!r}; "
                "valid parameters: " + ", ".join(self.parameters)
            )
        return {
            name: p.validate(params[name]) if name in params else p.default
            for name, p in self.parameters.items()
        }

    @property
    def _symbols(self):
        return [p.symbol for p in self.parameters.values()]

    def _zeros(self, values):
        return frozenset(n for n, v in values.items() if v == 0.0)

    # --------------------------------------------------------------- linearity
    @functools.cached_property
    def is_linear(self):
        """``True`` when every equation is linear in the signals."""
        residuals = derive.residuals(self.equations)
        flat = {}
        for k, expr in enumerate(sorted(set().union(*(r.atoms(sp.Derivative) for r in residuals)),
                                        key=lambda d: -d.derivative_count)):
            flat[expr] = sp.Symbol(f"_d{k}")
        for k, f in enumerate(self._all_signals):
            flat[f] = sp.Symbol(f"_f{k}")
        # Every signal and derivative becomes a plain symbol (exact node
        # replacement); linear means every second derivative is zero.
        exprs = [r.xreplace(flat) for r in residuals]
        zs = list(flat.values())

        def linear(expr):
            for a in zs:
                first = sp.diff(expr, a)
                if first != 0 and any(sp.diff(first, b) != 0 for b in zs):
                    return False
            return True

        return all(linear(e) for e in exprs)

    @functools.cached_property
    def linear(self):
        """The model itself if linear, else its linearisation about the
        default operating point."""
        return self if self.is_linear else self.linearize()

    def linearize(self, **operating_point):
        """Linear model about an equilibrium, by a symbolic Jacobian.

        Parameters
        ----------
        **operating_point : float or sympy.Expr
            Values of signals at the equilibrium, by name, e.g.
            ``theta=math.pi``.  Unnamed signals are solved from the
            equations with all derivatives zero (e.g. the holding torque
            ``Tc = m g l sin(theta)``); unnamed states default to the model's
            operating point, else zero.

        Returns
        -------
        Model
            Linear model whose signals are deviations from the operating
            point; its ``operating_point`` holds the full equilibrium.

        Raises
        ------
        ValueError
            For an unknown signal name, a non-finite value, or a point that
            is not an equilibrium.
        """
        for name, value in operating_point.items():
            if name not in self.signals:
                raise ValueError(
                    f"unknown signal {name!r} of model {self.name!r}; valid signals: "
                    + ", ".join(self.signals))
            if not math.isfinite(float(value)):
                raise ValueError(f"operating point {name} = {value!r} must be finite")
        point = {**self.operating_point, **operating_point}
        op = {}
        for name, value in point.items():
            op[self.signals[name].symbol] = sp.nsimplify(value, [sp.pi])
        static = [r.subs({d: 0 for d in r.atoms(sp.Derivative)}) for r in
                  derive.residuals(self.equations)]
        static = [r.subs(op) for r in static]
        free = [f for f in self._all_signals if f not in op]
        # States (differentiated signals) default to zero; inputs and algebraic
        # unknowns are solved for.
        differentiated = {d.expr for r in derive.residuals(self.equations)
                          for d in r.atoms(sp.Derivative)}
        for f in free:
            if f in differentiated and f not in self._input_symbols:
                op[f] = sp.S.Zero
        static = [sp.simplify(r.subs(op)) for r in static]
        free = [f for f in self._all_signals if f not in op]
        if free:
            solution = sp.solve(static, free, dict=True)
            if not solution:
                raise ValueError(f"no equilibrium of {self.name!r} at {operating_point}")
            op.update(solution[0])
        residual = [sp.simplify(r.subs(op)) for r in static]
        if any(r != 0 for r in residual):
            raise ValueError(
                f"{operating_point} is not an equilibrium of {self.name!r}: "
                f"the equations leave {residual}")
        equations = derive.linearize_equations(
            self.equations, self._all_signals, self._input_symbols, op)
        names = self._names
        where = ", ".join(f"{names[f]} = {sp.sstr(v)}" for f, v in op.items())
        model = Model(
            name=self.name, title=f"{self.title}, linearised about {where}",
            parameters=self.parameters.values(),
            inputs=[self.signals[n] for n in self.inputs],
            outputs=[self.signals[n] for n in self.outputs],
            internal=[self.signals[n] for n in self.internal],
            equations=equations, t_final=self.t_final, step_amplitude=self.step_amplitude,
            step_bounds=self.step_bounds)
        model.operating_point = {names[f]: v for f, v in op.items()}
        model.nonlinear = self
        model.deviations = any(v != 0 for v in op.values())
        return model

    # ----------------------------------------------------------- derivations
    def _equations_with_zeros(self, zeros):
        eqs = self.linear.equations
        if zeros:
            rules = {self.parameters[n].symbol: 0 for n in zeros}
            eqs = [sp.Eq(eq.lhs.subs(rules), eq.rhs.subs(rules)) for eq in eqs]
        return eqs

    @functools.cache
    def _transfer_matrix(self, zeros=frozenset()):
        lin = self.linear
        return derive.transfer_matrix(self._equations_with_zeros(zeros), lin._unknowns,
                                      lin._input_symbols)

    def transfer_function(self, output=None, input=None):
        """Symbolic transfer function ``Y(s)/U(s)``, derived from the equations.

        Parameters
        ----------
        output, input : str, optional
            Signal names; default to the model's main output and input.

        Returns
        -------
        sympy.Expr
            Rational function of :data:`ee3002.derive.s`, symbolic in the
            parameters, other inputs zero, zero initial conditions.  A
            nonlinear model gives its linearisation about the default
            operating point.
        """
        output = self._check_signal(output, "output")
        input = self._check_signal(input, "input")
        return self._transfer_matrix()[self.outputs.index(output), self.inputs.index(input)]

    @functools.cache
    def _tf_coefficients(self, zeros, output, input):
        g = self._transfer_matrix(zeros)[self.outputs.index(output), self.inputs.index(input)]
        num, den = sp.fraction(sp.cancel(g))
        coeffs = [sp.Poly(num, derive.s).all_coeffs(), sp.Poly(den, derive.s).all_coeffs()]
        return sp.lambdify(self._symbols, coeffs, "numpy")

    def tf(self, output=None, input=None, **params):
        """Numeric transfer function at the given parameter values.

        Parameters
        ----------
        output, input : str, optional
            Signal names; default to the main output and input.
        **params : float
            Parameter values by name (in their units); defaults fill the rest.

        Returns
        -------
        control.TransferFunction
            With a monic denominator.  Parameters equal to zero (``La=0``,
            ``b=0``) are substituted before the derivation, so the order
            drops as on the slides.
        """
        import control

        output = self._check_signal(output, "output")
        input = self._check_signal(input, "input")
        values = self.values(**params)
        num, den = (np.atleast_1d(np.asarray(c, dtype=float)) for c in
                    self._tf_coefficients(self._zeros(values), output, input)(*values.values()))
        lead = den[0]
        return control.tf(num / lead, den / lead, inputs=input, outputs=output,
                          name=f"{self.name}:{output}/{input}")

    @functools.cache
    def _state_space_form(self, zeros=frozenset()):
        lin = self.linear
        form = derive.first_order_form(self._equations_with_zeros(zeros), lin._unknowns,
                                       lin._input_symbols, lin._names)
        return derive.state_space(form, lin._input_symbols, list(lin.inputs))

    def state_space(self, **params):
        """Symbolic state-space form ``x' = A x + B u``, ``y = C x + D u``.

        Parameters
        ----------
        **params : float
            Only whether each is zero matters: zero parameters are
            substituted before the derivation (``La=0`` drops the current
            state of the DC motor).

        Returns
        -------
        ee3002.derive.StateSpaceForm
            Matrices symbolic in the parameters; ``C`` and ``D`` have a row
            per output, then per internal signal.
        """
        return self._state_space_form(self._zeros(self.values(**params)))

    # ---------------------------------------------- what explorers need
    # (public API for ee3002.explorer_description and ee3002.web)
    def signal(self, name=None, kind="output"):
        """Name of an output or input, checked; the main one by default.

        Parameters
        ----------
        name : str, optional
            Signal name; ``None`` gives the main output (or input).
        kind : {"output", "input"}
            Which list `name` must belong to.

        Returns
        -------
        str

        Raises
        ------
        ValueError
            For a name that is not one of the model's outputs (inputs);
            the message lists the valid ones.
        """
        return self._check_signal(name, kind)

    @property
    def signal_names(self):
        """``{sympy signal f(t): name}`` for every signal of the model."""
        return self._names

    def symbolic_state_space(self, zeros=()):
        """Symbolic ``A, B, C, D`` with the parameters in `zeros` set to 0.

        Parameters
        ----------
        zeros : iterable of str, optional
            Names of parameters (``allow_zero`` ones) substituted by zero
            before the derivation (``{"La"}`` drops the DC motor's current
            state).

        Returns
        -------
        ee3002.derive.StateSpaceForm
            Matrices symbolic in the parameters; ``C`` and ``D`` have a row
            per output, then per internal signal; ``B`` a column per input.
        """
        return self._state_space_form(frozenset(zeros))

    @functools.cache
    def transfer_function_coefficients(self, output, input, zeros=frozenset()):
        """Symbolic numerator and denominator coefficients of ``Y(s)/U(s)``.

        Parameters
        ----------
        output, input : str
            Signal names.
        zeros : frozenset of str, optional
            Parameters substituted by zero before the derivation.

        Returns
        -------
        num, den : tuple of sympy.Expr
            Coefficients in decreasing powers of ``s`` of the cancelled
            rational function (common factors removed by ``sympy.cancel``),
            symbolic in the parameters; :meth:`tf` evaluates the same ones.
        """
        output, input = self._check_signal(output, "output"), self._check_signal(input, "input")
        g = self._transfer_matrix(frozenset(zeros))[self.outputs.index(output),
                                                    self.inputs.index(input)]
        num, den = sp.fraction(sp.cancel(g))
        return (tuple(sp.Poly(num, derive.s).all_coeffs()),
                tuple(sp.Poly(den, derive.s).all_coeffs()))

    @functools.cache
    def _ss_function(self, zeros):
        form = self._state_space_form(zeros)
        return sp.lambdify(self._symbols, [form.A, form.B, form.C, form.D], "numpy")

    def ss_matrices(self, **params):
        """Numeric ``A, B, C, D`` (outputs only) and the state names.

        Parameters
        ----------
        **params : float
            Parameter values by name; defaults fill the rest.

        Returns
        -------
        A, B, C, D : numpy.ndarray
            Float matrices; ``C`` and ``D`` have one row per output.
        states : tuple of str
            State names.
        """
        values = self.values(**params)
        zeros = self._zeros(values)
        n_out, n_in = len(self.outputs), len(self.inputs)
        # numpy scalars: a vanishing La (1e-313 H) gives inf, not OverflowError,
        # and step() then drops the mode (see _stepping_matrices).
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            a, b, c, d = self._ss_function(zeros)(*map(np.float64, values.values()))
        n = len(self._state_space_form(zeros).state_names)
        n_all = n_out + len(self.internal)
        a = np.asarray(a, dtype=float).reshape(n, n)
        b = np.asarray(b, dtype=float).reshape(n, n_in)
        c = np.asarray(c, dtype=float).reshape(n_all, n)[:n_out]
        d = np.asarray(d, dtype=float).reshape(n_all, n_in)[:n_out]
        return a, b, c, d, self._state_space_form(zeros).state_names

    def ss(self, **params):
        """Numeric state space with every input and output.

        Parameters
        ----------
        **params : float
            Parameter values by name; defaults fill the rest.

        Returns
        -------
        control.StateSpace
            Named inputs, outputs and states.  A nonlinear model gives its
            linearisation about the default operating point.
        """
        import control

        a, b, c, d, states = self.ss_matrices(**params)
        return control.ss(a, b, c, d, inputs=list(self.inputs), outputs=list(self.outputs),
                          states=list(states), name=self.name)

    # ------------------------------------------------------------ simulation
    def default_timepts(self, t_final=None):
        """Uniform time points from 0 to `t_final` [s].

        Parameters
        ----------
        t_final : float, optional
            End time [s]; defaults to the model's ``t_final``.

        Returns
        -------
        numpy.ndarray
            ``N_TIMEPTS`` points.
        """
        t_final = self.t_final if t_final is None else float(t_final)
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final = {t_final!r} s must be finite and > 0 s")
        return np.linspace(0.0, t_final, N_TIMEPTS)

    @single_threaded
    def step(self, timepts=None, t_final=None, output=None, input=None, amplitude=1.0,
             linear=True, stop=None, **params):
        """Step response from rest.

        Parameters
        ----------
        timepts : array_like, optional
            Times [s], increasing, ``>= 0``; exactly these are returned.
            The step is applied at ``t = 0`` to the system at rest.
        t_final : float, optional
            End time [s] when `timepts` is not given; defaults to the
            model's ``t_final``.
        output, input : str, optional
            Signal names; default to the main output and input.
        amplitude : float, optional
            Size of the step, in the input's unit.
        linear : bool, optional
            For a nonlinear model, ``False`` integrates the nonlinear
            equations (scipy's ``odeint``, LSODA, rtol 1e-12, atol 1e-15 a
            step, on a right-hand side printed by sympy:
            :mod:`ee3002.integrate`); ``True`` (default) uses the
            linearisation.  Linear models always use the exact route.  The
            cost grows with the motion: a few ms for the default pendulum,
            10 to 40 ms for 15 N·m (115 turns in 10 s), 10 to 20 s at the
            sliders' fastest corner (1.6e5 turns), where `stop` helps.
        stop : Stop, optional
            With ``linear=False``: end the integration where the stop's
            output first reaches its bound (e.g. :attr:`explorer_stop`, the
            pendulum's two turns); the samples after that are NaN, and the
            response's ``stopped`` is the time [s] and ``note`` says what
            happened.  Ignored for linear responses.
        **params : float
            Parameter values by name; defaults fill the rest.

        Returns
        -------
        control.TimeResponseData
            ``.time`` [s] and ``.outputs`` in the output's unit.  Linear
            responses are sampled exactly through the matrix exponential
            (:mod:`ee3002.expm`; equal to python-control's
            ``forced_response``), exact at the samples even for stiff models; an
            inductance so small that its pole is over 1e8 times faster than
            the sampling is taken as zero (singular perturbation, below
            1e-10 relative change).  Every response has ``stopped`` and
            ``note``, ``None`` unless `stop` ended it.
        """
        import control

        output = self._check_signal(output, "output")
        input = self._check_signal(input, "input")
        amplitude = float(amplitude)
        if not math.isfinite(amplitude):
            raise ValueError(f"amplitude = {amplitude!r} must be finite")
        if timepts is None:
            timepts = self.default_timepts(t_final)
        timepts = np.asarray(timepts, dtype=float)
        if timepts.ndim != 1 or timepts.size < 2 or np.any(np.diff(timepts) <= 0) \
                or not np.all(np.isfinite(timepts)) or timepts[0] < 0:
            raise ValueError("timepts must be finite, increasing from t >= 0 s (the step "
                             "is applied at t = 0 s), with at least 2 points")
        values = self.values(**params)
        if not linear and not self.is_linear:
            return self._nonlinear_step(timepts, output, input, amplitude, values, stop)
        a, b, c, d, states = self._stepping_matrices(timepts, values)
        i, o = self.inputs.index(input), self.outputs.index(output)
        x = amplitude * _exact_states(a, b[:, i], timepts)
        y = c[o] @ x + d[o, i] * amplitude
        response = control.TimeResponseData(
            timepts, y, x, np.full_like(timepts, amplitude), issiso=True,
            output_labels=[output], input_labels=[input], state_labels=list(states),
            title=f"{self.title}: step of {amplitude:g} {self.signals[input].unit} in {input}",
            sysname=self.name, params=values)
        response.stopped = response.note = None
        return response

    @functools.cache
    def structural_parameters(self, zeros=frozenset()):
        """Parameters whose zero value lowers the model's order (``La``).

        Parameters
        ----------
        zeros : frozenset of str, optional
            Parameters already zero.

        Returns
        -------
        tuple of str
        """
        order = len(self._state_space_form(zeros).state_names)
        return tuple(
            n for n, p in self.parameters.items()
            if p.allow_zero and n not in zeros
            and len(self._state_space_form(zeros | {n}).state_names) < order)

    def _stepping_matrices(self, timepts, values):
        """State space for :meth:`step`, with singular perturbation.

        A structural parameter (:meth:`structural_parameters`) so small that
        its pole is more than ``STIFF_LIMIT`` times faster than the sample
        interval is taken as zero: double precision cannot resolve that mode
        through the matrix exponential, and dropping it changes the samples
        by less than 1e-10 relative (its time constant is below 1e-8 of a
        sample interval).
        """
        a, b, c, d, states = self.ss_matrices(**values)
        structural = self.structural_parameters(self._zeros(values))
        if structural and a.size:
            dt = float(np.min(np.diff(timepts)))
            finite = np.all(np.isfinite(a)) and np.all(np.isfinite(b))
            if not finite or np.max(np.abs(np.linalg.eigvals(a))) * dt > STIFF_LIMIT:
                reduced = {**values, **{n: 0.0 for n in structural}}
                return self.ss_matrices(**reduced)
        return a, b, c, d, states

    # ----------------------------------------------------- nonlinear model
    #: Where explorers stop a nonlinear curve (:class:`Stop`, passed as
    #: :meth:`step`'s ``stop``), or ``None``: set by a lecture example whose
    #: motion can run away (the pendulum, spinning over the top).
    explorer_stop = None

    @functools.cached_property
    def nonlinear_form(self):
        """:class:`ee3002.derive.FirstOrderForm` of the full equations."""
        return derive.first_order_form(self.equations, self._unknowns, self._input_symbols,
                                       self._names)

    @functools.cached_property
    def _nonlinear_integrator(self):
        from ee3002.integrate import lambdify_system

        form = self.nonlinear_form
        return lambdify_system(list(form.rhs), list(form.outputs), form.states, form.inputs,
                               self._symbols)

    def _nonlinear_step(self, timepts, output, input, amplitude, values, stop=None):
        import control

        form = self.nonlinear_form
        base = self.linear.operating_point
        numbers = {k: float(sp.sympify(v).subs(
            {p.symbol: values[n] for n, p in self.parameters.items()})) for k, v in base.items()}
        x0 = [numbers.get(self._names.get(sig, ""), 0.0) for sig in form.state_signals]
        u = [numbers.get(n, 0.0) for n in self.inputs]
        u[self.inputs.index(input)] += amplitude
        times = np.concatenate([[0.0], timepts]) if timepts[0] > 0 else timepts
        if stop is not None:
            if not isinstance(stop, Stop):
                raise ValueError(f"stop = {stop!r} must be an ee3002.system.Stop")
            stop_output = self._check_signal(stop.output, "output")
            if not (math.isfinite(float(stop.bound)) and stop.bound > 0):
                raise ValueError(f"stop bound = {stop.bound!r} "
                                 f"{self.signals[stop_output].unit} must be finite and > 0")
            limit = (self.outputs.index(stop_output), stop.bound)
        try:
            run = self._nonlinear_integrator.simulate(
                x0, u, list(values.values()), times, NONLINEAR_RTOL, NONLINEAR_ATOL,
                stop=None if stop is None else limit)
        except RuntimeError as exc:
            raise RuntimeError(f"{self.name}: {exc}") from None
        skip = len(times) - len(timepts)
        states, y = run.states[skip:].T, run.outputs[skip:, self.outputs.index(output)]
        response = control.TimeResponseData(
            timepts, y, states, np.full_like(timepts, u[self.inputs.index(input)]),
            issiso=True, output_labels=[output], input_labels=[input],
            state_labels=list(form.state_names),
            title=f"{self.title} (nonlinear): step of {amplitude:g} "
                  f"{self.signals[input].unit} in {input}",
            sysname=self.name, params=values)
        response.stopped = run.stopped
        response.note = None if run.stopped is None else stop.describe(
            run.stopped, self.signals[stop.output].unit)
        return response

    # --------------------------------------------------------------- display
    @property
    def symbols(self):
        """``{name: sympy symbol}`` for every parameter and signal."""
        return {**{n: p.symbol for n, p in self.parameters.items()},
                **{n: sig.symbol for n, sig in self.signals.items()}}

    def laplace_equations(self):
        """The (linearised) equations, Laplace-transformed with zero initial state.

        Returns
        -------
        list of sympy.Eq
            Equations in ``X(s)``, the first step of every derivation.
        """
        lin = self.linear
        return derive.laplace_equations(lin.equations, lin._all_signals)

    def _print_settings(self):
        if not self.deviations:
            return {}
        names = set()
        for sig in self.signals.values():
            name = sig.symbol.func.__name__
            names |= {name, derive._transform(sig.symbol).func.__name__}
        return {"deviations": names}

    @property
    def _rank(self):
        return {p.symbol: k for k, p in enumerate(self.parameters.values())}

    def equations_latex(self):
        """The time-domain equations as one LaTeX ``aligned`` block.

        A declared model prints its equations as its file declares them
        (the slide's arrangement, term and factor order); a linearisation
        prints in the canonical form (unknowns on the left, highest
        derivative first, inputs on the right), its signals as deviations
        ``\\delta\\theta`` when the equilibrium is not zero.

        Returns
        -------
        str
            LaTeX, in the lecture's dot notation.
        """
        settings = self._print_settings()
        if hasattr(self, "nonlinear"):
            eqs = [printing.canonical_equation(eq, self._unknowns, self._input_symbols,
                                               self._rank) for eq in self.equations]
        else:
            eqs = self.declared_equations
        rows = []
        for eq in eqs:
            lhs = printing.equation_latex(eq.lhs, **settings)
            rows += printing._rows(lhs, printing._flatten(eq.rhs), printing.MAX_LINE,
                                   **settings)
        return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"

    def laplace_latex(self):
        """The Laplace-transformed equations in canonical form, LaTeX.

        Each equation has the unknown transforms on the left, each
        multiplied by a polynomial in ``s`` in descending powers with
        collected coefficients, and the inputs on the right.

        Returns
        -------
        str
            A LaTeX ``aligned`` block.
        """
        lin = self.linear
        big = [derive._transform(f) for f in lin._unknowns]
        inputs = [derive._transform(f) for f in lin._input_symbols]
        settings = lin._print_settings()
        rows = []
        for eq in self.laplace_equations():
            eq = printing.canonical_equation(eq, big, inputs, self._rank)
            rows += printing._rows(printing.equation_latex(eq.lhs, **settings), eq.rhs,
                                   printing.MAX_LINE, **settings)
        return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"

    def transfer_function_latex(self, output=None, input=None):
        """``Y(s)/U(s) = N(s)/D(s)`` in LaTeX, polynomials in descending powers.

        Parameters
        ----------
        output, input : str, optional
            Signal names; default to the main output and input.

        Returns
        -------
        str
            LaTeX; a result wider than the book's column is an ``aligned``
            block with ``P(s)`` and ``Q(s)`` on lines of their own.
        """
        output = self._check_signal(output, "output")
        input = self._check_signal(input, "input")
        settings = self.linear._print_settings()
        y = derive._transform(self.signals[output].symbol)
        u = derive._transform(self.signals[input].symbol)
        lhs = rf"\frac{{{latex(y, **settings)}}}{{{latex(u, **settings)}}}"
        return printing.rational_latex(self.transfer_function(output, input), lhs=lhs,
                                       rank=self._rank, **settings)


def _exact_states(a, b, timepts):
    """States after a unit step at ``t = 0``, exactly, at the given times.

    On a uniform grid from 0 the samples come from
    :func:`ee3002.expm.step_samples`; otherwise each interval is propagated
    by the exponential of the augmented system ``[[A, B], [0, 0]] dt``.
    Both are exact for a step (the input is constant between samples), as
    python-control's ``forced_response`` is.
    """
    from scipy.linalg import expm

    n = a.shape[0]
    if n == 0:
        return np.zeros((0, len(timepts)))
    dt = timepts[1] - timepts[0]
    if timepts[0] == 0 and np.allclose(np.diff(timepts), dt, rtol=1e-12, atol=0):
        return step_samples(a, b, dt, len(timepts))
    times = np.concatenate([[0.0], timepts]) if timepts[0] > 0 else timepts
    x = np.zeros((n, len(times)))
    augmented = np.zeros((n + 1, n + 1))
    augmented[:n, :n], augmented[:n, n] = a, b
    for k, h in enumerate(np.diff(times)):
        phi = expm(augmented * h)  # scipy.linalg.expm
        x[:, k + 1] = phi[:n, :n] @ x[:, k] + phi[:n, n]
    return x[:, len(times) - len(timepts):]


class Stop(NamedTuple):
    """Where a nonlinear step response stops: ``|output|`` reaching ``bound``.

    Passed as ``stop`` to :meth:`Model.step` with ``linear=False``; a
    model's :attr:`Model.explorer_stop` is the one its explorer uses.

    Parameters
    ----------
    output : str
        Output name, e.g. ``"theta"``.
    bound : float
        Bound on ``|output|``, in its unit (> 0).
    meaning : str
        What reaching it means, for the explorer's note, e.g. ``"over the
        top: it spins on, faster every turn"``.

    Examples
    --------
    >>> Stop("theta", 12.566, "over the top").describe(0.5, "rad")
    'over the top (|theta| passed 12.6 rad at t = 0.5 s; the curve stops there)'
    """

    output: str
    bound: float
    meaning: str

    def describe(self, time, unit):
        """The note for a response stopped at `time` [s]; `unit` is the output's."""
        return (f"{self.meaning} (|{self.output}| passed {self.bound:.3g} {unit} at "
                f"t = {time:.3g} s; the curve stops there)")
