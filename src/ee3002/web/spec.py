"""The explorer spec: everything a static page needs to redraw a step response.

:func:`explorer_spec` turns a :class:`ee3002.system.Model` into a
JSON-serialisable dict: slider ranges, labels, and the model's numerics as
JavaScript source printed by sympy's :class:`JavascriptCodePrinter` from the
same symbolic state space that python simulates.  The runtime
(``explorer.js``) evaluates that source in the browser.

The spec is the UI-neutral description of
:func:`ee3002.explorer_description.describe` plus numerics.  Linear curves
carry ``A``, ``B`` (every input's column), ``C`` and ``D`` (the shown
outputs' rows); the key numbers need each shown output's transfer function
from every input (``tf``: numerator and denominator coefficients).
Parameters allowed to be zero change the structure when they are zero
(``La = 0`` drops the armature current state), so there is one code variant
per set of zero parameters whose form differs; ``select`` maps each set (its
names joined by ``","`` in declaration order) to a variant.
"""

from __future__ import annotations

import itertools
import json
import math

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter

from ee3002.explorer_description import describe

__all__ = ["explorer_spec"]

class _Printer(JavascriptCodePrinter):
    """JavaScript printer that writes known symbols as given JS text."""

    def __init__(self, names):
        super().__init__()
        self._names = names

    def _print_Symbol(self, expr):
        if expr not in self._names:
            raise ValueError(f"symbol {expr} has no JavaScript name")
        return self._names[expr]

    _print_Dummy = _print_Symbol


def _restricted(model, zeros, rows):
    form = model.symbolic_state_space(zeros)
    n, m = form.A.shape[0], len(model.inputs)
    return (form.A, form.B if n else sp.zeros(0, m),
            form.C.extract(rows, list(range(n))) if n else sp.zeros(len(rows), 0),
            form.D.extract(rows, list(range(m))))


def _same(mats, other, zero_rules):
    if any(a.shape != b.shape for a, b in zip(mats, other)):
        return False
    pairs = [(a, b) for ma, mb in zip(mats, other) for a, b in zip(ma, mb)]
    return all(sp.simplify(sp.sympify(b).subs(zero_rules) - a) == 0 for a, b in pairs)


def _matrix_js(js, m):
    return "[" + ", ".join("[" + ", ".join(js(m[r, c]) for c in range(m.shape[1])) + "]"
                           for r in range(m.shape[0])) + "]"


def _linear_numerics(model, outputs):
    """Code variants for ``A``, ``B`` (all inputs), ``C``, ``D`` (the shown outputs)."""
    rows = [model.outputs.index(o) for o in outputs]
    printer = _Printer({p.symbol: f"p[{json.dumps(name)}]" for name, p in model.parameters.items()})
    js = printer.doprint
    allow_zero = [n for n, p in model.parameters.items() if p.allow_zero]
    variants, select = [], {}
    for r in range(len(allow_zero) + 1):
        for zeros in itertools.combinations(allow_zero, r):
            mats = _restricted(model, zeros, rows)
            for k, var in enumerate(variants):
                if set(var["zeros"]) <= set(zeros):
                    rules = {model.parameters[n].symbol: 0 for n in zeros}
                    if _same(mats, var["_mats"], rules):
                        select[",".join(zeros)] = k
                        break
            else:
                a, b, c, d = mats
                n = a.shape[0]
                code = (f"return [{_matrix_js(js, a)}, {_matrix_js(js, b)}, "
                        f"{_matrix_js(js, c)}, {_matrix_js(js, d)}];")
                select[",".join(zeros)] = len(variants)
                variants.append({"zeros": list(zeros), "n_states": n, "code": code,
                                 "_mats": mats})
    for var in variants:
        del var["_mats"]
    return {"allow_zero": allow_zero, "variants": variants, "select": select}


def _tf_numerics(model, outputs):
    """Code, per set of zero parameters, for every shown output's transfer
    functions from every input: ``[[[num], [den]] per input] per output``,
    the coefficients :meth:`ee3002.system.Model.tf` evaluates (before it
    makes the denominator monic)."""
    js = _Printer({p.symbol: f"p[{json.dumps(name)}]"
                   for name, p in model.parameters.items()}).doprint
    allow_zero = [n for n, p in model.parameters.items() if p.allow_zero]
    code = {}
    for r in range(len(allow_zero) + 1):
        for zeros in itertools.combinations(allow_zero, r):
            per_output = []
            for o in outputs:
                per_input = []
                for i in model.inputs:
                    num, den = model.transfer_function_coefficients(o, i, frozenset(zeros))
                    per_input.append("[[" + ", ".join(js(v) for v in num) + "], ["
                                     + ", ".join(js(v) for v in den) + "]]")
                per_output.append("[" + ", ".join(per_input) + "]")
            code[",".join(zeros)] = "return [" + ", ".join(per_output) + "];"
    return {"allow_zero": allow_zero, "code": code}


def _split_constants(exprs, states):
    """`exprs` with their state-free parts replaced by symbols ``c_k``.

    The parts made of parameters and inputs alone are then computed once per
    response instead of at every right-hand-side evaluation (the integrator
    makes 10^4 to 10^6 of them).

    Returns
    -------
    (list, dict)
        The rewritten expressions and ``{symbol: state-free expression}`` in
        order of appearance.
    """
    states = set(states)
    constants = {}

    def constant(e):
        if e.is_Number or e.is_Symbol or not isinstance(e, sp.Expr):
            return e
        if e not in constants:
            constants[e] = sp.Dummy(f"c{len(constants)}")
        return constants[e]

    def walk(e):
        if not e.free_symbols & states:
            return constant(e)
        if e.is_Add or e.is_Mul:
            free = [a for a in e.args if not a.free_symbols & states]
            rest = [walk(a) for a in e.args if a.free_symbols & states]
            return e.func(*([constant(e.func(*free))] if free else []), *rest)
        return e.func(*map(walk, e.args)) if e.args else e

    rewritten = [walk(e) for e in exprs]
    return rewritten, {c: e for e, c in constants.items()}


def _nonlinear_numerics(model, outputs, input):
    """Code for ``x' = f(x, u, p)``, ``y = g(x, u, p)`` and the starting point.

    ``constants`` is the body of ``function (u, p)`` returning the array
    ``c`` of the right-hand side's state-free parts; ``rhs`` the body of
    ``function (x, c, out, o)`` storing ``x'`` in ``out[o]``, ``out[o + 1]``,
    ... (no array per evaluation); ``output`` and ``initial`` return values.
    ``tableau`` is the integrator's, python's own
    (:func:`ee3002.integrate.dop853_tableau`): ``a[s - 1]`` combines the
    stages before stage ``s`` (the last row, the 8th-order solution), ``e5``
    and ``e3`` the error estimates.
    """
    from ee3002.integrate import dop853_tableau

    form = model.nonlinear_form
    if any(form.rhs.has(r) for r in form.input_rates):
        raise NotImplementedError(f"{model.name}: input rates in a nonlinear model")
    names = {p.symbol: f"p[{json.dumps(name)}]" for name, p in model.parameters.items()}
    names.update({x: f"x[{k}]" for k, x in enumerate(form.states)})
    names.update({u: f"u[{k}]" for k, u in enumerate(form.inputs)})
    js = _Printer(names).doprint
    rhs, constants = _split_constants(list(form.rhs), form.states)
    js_rhs = _Printer({**names, **{c: f"c[{k}]" for k, c in enumerate(constants)}}).doprint
    op = model.linear.operating_point
    signal_names = model.signal_names
    x0 = [op.get(signal_names.get(sig, ""), 0) for sig in form.state_signals]
    u0 = [op.get(n, 0) for n in model.inputs]
    a, b, e3, e5 = dop853_tableau()
    stages = len(b)
    return {
        "tableau": {"a": [a[s, :s].tolist() for s in range(1, stages)] + [b.tolist()],
                    "e5": e5[:stages].tolist(), "e3": e3[:stages].tolist()},
        "n_states": len(form.states),
        "input_index": model.inputs.index(input),
        "constants": "return [" + ", ".join(js(e) for e in constants.values()) + "];",
        "rhs": "\n".join(f"out[o + {k}] = {js_rhs(e)};" for k, e in enumerate(rhs)),
        "outputs": "return [" + ", ".join(js(form.outputs[model.outputs.index(o)])
                                          for o in outputs) + "];",
        "initial": "return [[" + ", ".join(js(sp.sympify(v)) for v in x0) + "], ["
                   + ", ".join(js(sp.sympify(v)) for v in u0) + "]];",
    }


def explorer_spec(model, outputs=None, curves=None, t_final=None, steps=None, views=None,
                  rails=None, tie=None, output=None, amplitude=None, description=None):
    """Describe a step-response explorer for the in-page JavaScript runtime.

    Parameters
    ----------
    model : ee3002.system.Model
        The lecture model.
    outputs, curves, t_final, steps, views, rails, tie
        As for :func:`ee3002.explorer_description.describe`.
    output : str, optional
        One output (as ``outputs=output``).
    amplitude : float, optional
        The main input's default step (as ``steps={main: amplitude}``).
    description : dict, optional
        A description already made (the other arguments are then ignored).

    Returns
    -------
    dict
        The description (``model``, ``title``, ``outputs``, ``inputs``,
        ``plots``, ``sliders``, ``curves``, ``views``, ``rails``, ``tie``,
        ``t_final``, ``model_t_final``, ``n_points``) plus ``version``,
        ``linear`` (JavaScript code variants of ``A, B, C, D``), ``tf``
        (code of the transfer functions' coefficients) and ``nonlinear``
        (JavaScript code, or ``None`` when every curve is linear).

    Raises
    ------
    ValueError
        For an unknown signal, parameter, input or view, a non-physical
        override, or a non-positive `t_final`.

    Examples
    --------
    >>> import ee3002
    >>> spec = explorer_spec(ee3002.model("dc_motor"), curves={"La": {}, "La = 0": {"La": 0.0}})
    >>> [s["html"] for s in spec["sliders"]][:2]
    ['J<sub>m</sub>', 'b']
    >>> sorted(spec["linear"]["select"].items())
    [('', 0), ('La', 1), ('b', 0), ('b,La', 1)]
    """
    if description is None:
        if output is not None and outputs is None:
            outputs = output
        if amplitude is not None:
            amplitude = float(amplitude)
            if not math.isfinite(amplitude):
                raise ValueError(f"amplitude = {amplitude!r} must be finite")
            steps = {model.inputs[0]: amplitude, **(steps or {})}
        description = describe(model, outputs=outputs, curves=curves, t_final=t_final,
                               steps=steps, views=views, rails=rails, tie=tie)
    names = [o["name"] for o in description["outputs"]]
    linear = all(c["linear"] for c in description["curves"])
    return {
        **description,
        "version": 4,  # 4: every input and several outputs, tf, views, the window
        "linear": _linear_numerics(model, names),
        "tf": _tf_numerics(model, names),
        "nonlinear": None if linear else _nonlinear_numerics(model, names, model.inputs[0]),
    }
