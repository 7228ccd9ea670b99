"""Symbolic derivations: Laplace transform, transfer functions, state space.

Everything here works on the time-domain equations of a model, written as
sympy ``Eq`` objects in undefined functions of :data:`t` (``x(t)``,
``Derivative(x(t), (t, 2))``).  Nothing is typed in by hand: transfer
functions come from the Laplace transform of the equations (zero initial
conditions) solved as a linear system in :data:`s`; state space comes from
solving the same equations for their highest derivatives.

The functions are pure (no caching, no numbers); :class:`ee3002.system.Model`
caches their results.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.polys.matrices import DomainMatrix
from sympy.polys.matrices.exceptions import DMNonInvertibleMatrixError

__all__ = [
    "t",
    "s",
    "residuals",
    "laplace",
    "laplace_equations",
    "transfer_matrix",
    "FirstOrderForm",
    "first_order_form",
    "state_space",
    "linearize_equations",
]

#: Time [s], the independent variable of every model.
t = sp.Symbol("t", real=True)
#: Laplace variable [1/s].
s = sp.Symbol("s")


def residuals(equations):
    """Return ``lhs - rhs`` of each equation.

    Parameters
    ----------
    equations : sequence of sympy.Eq
        Time-domain equations.

    Returns
    -------
    list of sympy.Expr
    """
    return [sp.expand(eq.lhs - eq.rhs) for eq in equations]


def _transform(f):
    """Laplace-domain counterpart of the signal ``f(t)``: ``F(s)``."""
    name = f.func.__name__
    return sp.Function(name[0].upper() + name[1:])(s)


def _derivatives_of(expr, f):
    """Orders ``n >= 1`` with which ``f`` appears differentiated in `expr`."""
    return {
        d.derivative_count
        for d in expr.atoms(sp.Derivative)
        if d.expr == f
    }


def laplace(expr, signals):
    """Laplace transform of a linear time-domain expression, zero initial state.

    Uses :math:`\\mathcal{L}\\{f^{(n)}(t)\\} = s^n F(s)`, which holds when
    ``f`` and its first ``n - 1`` derivatives are zero at ``t = 0``.

    Parameters
    ----------
    expr : sympy.Expr or sympy.Eq
        Linear combination of the signals and their derivatives.
    signals : sequence of sympy.Function
        The signals ``f(t)`` to transform (unknowns and inputs).

    Returns
    -------
    sympy.Expr or sympy.Eq
        The same expression in ``F(s)``.
    """
    if isinstance(expr, sp.Equality):
        # evaluate=False: an equation stays an equation (and sympy's attempt
        # to decide lhs == rhs was most of the cost of a transform).
        return sp.Eq(laplace(expr.lhs, signals), laplace(expr.rhs, signals), evaluate=False)
    rules = {}
    for f in signals:
        big = _transform(f)
        for n in _derivatives_of(expr, f):
            rules[sp.Derivative(f, (t, n))] = s**n * big
    # Exact node replacement: every derivative that occurs has its rule.
    expr = expr.xreplace(rules)
    return expr.xreplace({f: _transform(f) for f in signals})


def laplace_equations(equations, signals):
    """Laplace transform of each equation (zero initial conditions).

    Parameters
    ----------
    equations : sequence of sympy.Eq
        Linear time-domain equations.
    signals : sequence of sympy.Function
        All signals ``f(t)`` that appear in them.

    Returns
    -------
    list of sympy.Eq
        The equations in ``F(s)``.
    """
    return [laplace(eq, signals) for eq in equations]


def transfer_matrix(equations, unknowns, inputs):
    """Solve the Laplace-transformed equations for every unknown.

    Parameters
    ----------
    equations : sequence of sympy.Eq
        Linear time-domain equations, as many as `unknowns`.
    unknowns : sequence of sympy.Function
        Output and internal signals ``y(t)``.
    inputs : sequence of sympy.Function
        Input signals ``u(t)``.

    Returns
    -------
    sympy.Matrix
        ``G[i, j] = Y_i(s) / U_j(s)`` with the other inputs zero, each entry
        cancelled and factored.

    Raises
    ------
    ValueError
        If the equations do not determine the unknowns.
    """
    signals = list(unknowns) + list(inputs)
    eqs = laplace_equations(equations, signals)
    big_y = [_transform(f) for f in unknowns]
    big_u = [_transform(f) for f in inputs]
    ys = sp.symbols(f"_y0:{len(big_y)}")
    us = sp.symbols(f"_u0:{len(big_u)}")
    plain = dict(zip(big_y + big_u, ys + us))
    exprs = [(eq.lhs - eq.rhs).subs(plain) for eq in eqs]
    m, rhs = sp.linear_eq_to_matrix(exprs, ys)
    if m.shape[0] != m.shape[1]:
        raise ValueError("the equations do not determine every unknown signal")
    # G = M^-1 dB/du, solved exactly in the field of rational functions of s
    # and the parameters (sympy's polys), much faster than on expressions.
    both = DomainMatrix.from_Matrix(m.row_join(rhs.jacobian(us) if us else sp.zeros(len(ys), 0)))
    both = both.convert_to(both.domain.get_field())
    n = m.shape[1]
    try:
        solution = both[:, :n].lu_solve(both[:, n:]).to_Matrix()
    except DMNonInvertibleMatrixError:
        raise ValueError("the equations do not determine every unknown signal") from None
    g = sp.zeros(len(ys), len(us))
    for i in range(len(ys)):
        for j in range(len(us)):
            g[i, j] = sp.factor(sp.cancel(solution[i, j]))
    return g


def _symbol_for(f, n):
    """Plain symbol standing for ``f^{(n)}(t)``."""
    return sp.Symbol(f"{f.func.__name__}__d{n}")


def _state_name(name, n):
    return name + "_" + "d" * n + "ot" if n else name


@dataclass(frozen=True)
class FirstOrderForm:
    """Equations solved for their highest derivatives: ``x' = f(x, u)``.

    Attributes
    ----------
    states : tuple of sympy.Symbol
        State variables, plain symbols.
    state_signals : tuple of sympy.Expr
        What each state is, in the signals (``theta(t)``,
        ``Derivative(theta(t), t)``, ...).
    state_names : tuple of str
        Names of the states (``"theta"``, ``"theta_dot"``, ...).
    inputs : tuple of sympy.Symbol
        Inputs, plain symbols.
    input_rates : tuple of sympy.Symbol
        First derivatives of the inputs, plain symbols; they appear in `rhs`
        only for models with direct feed-through of an input rate (the
        bridged tee's capacitor from input to output).
    rhs : sympy.Matrix
        ``f(x, u, u')``, the state derivatives.
    outputs : sympy.Matrix
        Every unknown signal in terms of states and inputs.
    """

    states: tuple
    state_signals: tuple
    state_names: tuple
    inputs: tuple
    input_rates: tuple
    rhs: sp.Matrix
    outputs: sp.Matrix


def _eliminate_constraints(exprs, unknowns):
    """Remove algebraic constraints between differentiated unknowns.

    An equation without derivatives that ties together signals which are
    differentiated elsewhere (the gear's ``theta_m = N theta_L``) is solved
    for the last such unknown in `unknowns` (the least important one), and
    that unknown is substituted everywhere.

    Returns
    -------
    exprs : list
        The remaining residuals.
    unknowns : list
        The remaining unknowns.
    eliminated : dict
        ``{f(t): expression in the remaining unknowns}``.
    """
    exprs, unknowns, eliminated = list(exprs), list(unknowns), {}
    changed = True
    while changed:
        changed = False
        for k, expr in enumerate(exprs):
            if expr.atoms(sp.Derivative):
                continue
            candidates = [
                f for f in unknowns
                if expr.has(f) and any(_derivatives_of(e, f) for e in exprs)
            ]
            if not candidates:
                continue
            f = candidates[-1]
            (solution,) = sp.solve(expr, f)
            rest = exprs[:k] + exprs[k + 1:]
            exprs = [sp.expand(e.subs(f, solution).doit()) for e in rest]
            eliminated = {g: sp.expand(v.subs(f, solution)) for g, v in eliminated.items()}
            eliminated[f] = solution
            unknowns.remove(f)
            changed = True
            break
    return exprs, unknowns, eliminated


def first_order_form(equations, unknowns, inputs, names):
    """Solve the equations for their highest derivatives.

    Parameters
    ----------
    equations : sequence of sympy.Eq
        Time-domain equations (may be nonlinear in the signals, must be
        linear in the highest derivatives and the algebraic unknowns).
    unknowns : sequence of sympy.Function
        Output and internal signals, most important first.
    inputs : sequence of sympy.Function
        Input signals.
    names : dict
        ``{f(t): name}`` for every signal, used to name the states.

    Returns
    -------
    FirstOrderForm

    Raises
    ------
    ValueError
        If the equations cannot be solved for the highest derivatives.
    """
    exprs, remaining, eliminated = _eliminate_constraints(residuals(equations), unknowns)
    orders = {f: max(set().union(*(_derivatives_of(e, f) for e in exprs)), default=0)
              for f in remaining}
    plain = {}
    states, state_signals, state_names, targets = [], [], [], []
    for f in remaining:
        n = orders[f]
        for k in range(n):
            symbol = _symbol_for(f, k)
            states.append(symbol)
            state_signals.append(f if k == 0 else sp.Derivative(f, (t, k)))
            state_names.append(_state_name(names[f], k))
        targets.append(_symbol_for(f, n))
        for k in range(n + 1):
            plain[sp.Derivative(f, (t, k)) if k else f] = _symbol_for(f, k)
    input_syms = tuple(_symbol_for(u, 0) for u in inputs)
    input_rates = tuple(_symbol_for(u, 1) for u in inputs)
    for u, u0, u1 in zip(inputs, input_syms, input_rates):
        if any(n > 1 for e in exprs for n in _derivatives_of(e, u)):
            raise NotImplementedError("second derivatives of inputs are not supported")
        plain[sp.Derivative(u, t)] = u1
        plain[u] = u0
    # Substitute highest derivatives first so that f(t) inside them survives.
    ordered = sorted(plain.items(), key=lambda kv: -_order(kv[0]))
    flat = [e.subs(ordered) for e in exprs]
    m, rhs = sp.linear_eq_to_matrix(flat, targets)
    if m.shape[0] != m.shape[1] or sp.simplify(m.det()) == 0:
        raise ValueError("the equations cannot be solved for their highest derivatives")
    solved = dict(zip(targets, [sp.simplify(v) for v in m.LUsolve(rhs)]))
    rate = []
    for f in remaining:
        n = orders[f]
        for k in range(1, n + 1):
            rate.append(solved[_symbol_for(f, k)] if k == n else _symbol_for(f, k))
    outputs = []
    for f in unknowns:
        expr = eliminated.get(f, f)
        expr = expr.subs(ordered)
        outputs.append(expr.subs(solved))
    return FirstOrderForm(
        states=tuple(states),
        state_signals=tuple(state_signals),
        state_names=tuple(state_names),
        inputs=input_syms,
        input_rates=input_rates,
        rhs=sp.Matrix(rate),
        outputs=sp.Matrix(outputs),
    )


def _order(expr):
    return expr.derivative_count if isinstance(expr, sp.Derivative) else 0


@dataclass(frozen=True)
class StateSpaceForm:
    """Symbolic linear state space ``x' = A x + B u``, ``y = C x + D u``.

    Attributes
    ----------
    A, B, C, D : sympy.Matrix
        System matrices, symbolic in the parameters.
    state_names : tuple of str
        Name of each state.
    state_signals : tuple of sympy.Expr
        Each state in terms of the signals (e.g. ``v3(t) - vi(t)``).
    """

    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    state_names: tuple
    state_signals: tuple


def state_space(form, input_signals, input_names):
    """Linear state space from a linear :class:`FirstOrderForm`.

    Where an input's rate feeds a state derivative directly
    (``x' = A x + B u + E u'``), the state is shifted to ``z = x - E u``,
    giving ``z' = A z + (A E + B) u`` and ``y = C z + (C E + D) u``; for
    the bridged tee this makes the state the voltage across the bridging
    capacitor.

    Parameters
    ----------
    form : FirstOrderForm
        First-order form of a linear model.
    input_signals : sequence of sympy.Function
        The input signals ``u(t)``, in the order of ``form.inputs``.
    input_names : sequence of str
        Their names, used to name shifted states.

    Returns
    -------
    StateSpaceForm

    Raises
    ------
    ValueError
        If the form is not linear in the states and inputs, or an output
        depends on the rate of an input.
    """
    x, u, du = sp.Matrix(form.states), sp.Matrix(form.inputs), sp.Matrix(form.input_rates)
    f, y = form.rhs, form.outputs

    def jac(expr, v):
        if len(v) == 0 or len(expr) == 0:
            return sp.zeros(len(expr), len(v))
        return expr.jacobian(v)

    a, b, e = jac(f, x), jac(f, u), jac(f, du)
    c, d = jac(y, x), jac(y, u)
    everything = list(form.states) + list(form.inputs) + list(form.input_rates)
    if any(entry.has(*everything) for matrix in (a, b, e, c, d) for entry in matrix):
        raise ValueError("the model is not linear; linearise it first")
    if any(entry != 0 for entry in jac(y, du)):
        raise ValueError("an output depends on the rate of an input")
    names, signals = list(form.state_names), list(form.state_signals)
    if any(entry != 0 for entry in e):
        b, d = a * e + b, c * e + d
        named = [sp.Symbol(n) for n in input_names]
        for i in range(len(names)):
            shift = (e[i, :] * sp.Matrix(named))[0]
            if shift != 0:
                names[i] = f"{names[i]} - {shift}" if not shift.is_Add else f"{names[i]} - ({shift})"
                signals[i] = signals[i] - (e[i, :] * sp.Matrix(input_signals))[0]
    return StateSpaceForm(A=sp.simplify(a), B=sp.simplify(b), C=sp.simplify(c),
                          D=sp.simplify(d), state_names=tuple(names),
                          state_signals=tuple(signals))


def linearize_equations(equations, signals, inputs, operating_point):
    """First-order Taylor expansion of the equations about an equilibrium.

    Each residual ``F(q, q', q'', u)`` becomes
    ``sum(dF/dz |op * delta z)``, the symbolic Jacobian with respect to
    every signal and derivative, evaluated at the operating point (all
    derivatives zero).  The signals of the result stand for deviations from
    the operating point.

    Parameters
    ----------
    equations : sequence of sympy.Eq
        Nonlinear time-domain equations.
    signals : sequence of sympy.Function
        Every signal ``f(t)`` in them.
    inputs : sequence of sympy.Function
        The input signals among them, moved to the right-hand side.
    operating_point : dict
        ``{f(t): value}`` for every signal (values may be symbolic).

    Returns
    -------
    list of sympy.Eq
        Linear equations ``Eq(linear expression, 0)`` in the deviations,
        with inputs moved to the right-hand side.
    """
    result = []
    for expr in residuals(equations):
        variables = sorted(
            [d for d in expr.atoms(sp.Derivative)] + [f for f in signals if expr.has(f)],
            key=lambda v: (-_order(v), str(v)),
        )
        stand_ins = sp.symbols(f"_z0:{len(variables)}")
        flat = expr.subs(list(zip(variables, stand_ins)))
        at_op = {z: (operating_point[v] if not isinstance(v, sp.Derivative) else 0)
                 for z, v in zip(stand_ins, variables)}
        linear = sum((sp.diff(flat, z).subs(at_op) * v for z, v in zip(stand_ins, variables)),
                     sp.S.Zero)
        linear = sp.expand(sp.simplify(linear))
        forcing = sum((term for term in sp.Add.make_args(linear) if term.has(*inputs)), sp.S.Zero)
        result.append(sp.Eq(linear - forcing, -forcing))
    return result
