"""The explorer spec: everything a static page needs to redraw a step response.

:func:`explorer_spec` turns a :class:`ee3002.system.Model` into a
JSON-serialisable dict: slider ranges, labels, and the model's numerics as
JavaScript source printed by sympy's :class:`JavascriptCodePrinter` from the
same symbolic state space that python simulates.  The runtime
(``explorer.js``) evaluates that source in the browser.

Linear curves carry ``A, B, C, D`` restricted to one input column and one
output row.  Parameters allowed to be zero change the structure when they are
zero (``La = 0`` drops the armature current state), so there is one code
variant per set of zero parameters whose form differs; ``select`` maps each
set (its names joined by ``","`` in declaration order) to a variant.
"""

from __future__ import annotations

import html
import itertools
import json
import math

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter

from ee3002.explorer import controls, split_curve
from ee3002.printing import html_symbol, symbol_parts
from ee3002.system import N_TIMEPTS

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


def _html_label(symbol, unit):
    text = html_symbol(symbol)
    return f"{text} [{html.escape(unit)}]" if unit else text


def _signal(model, name):
    sig = model.signals[name]
    return {"name": name, "unit": sig.unit, "description": sig.description,
            "symbol": list(symbol_parts(sig.symbol)), "label": _html_label(sig.symbol, sig.unit)}


def _slider(control):
    """A slider of :func:`ee3002.explorer.controls` as the runtime reads it."""
    keys = ("name", "unit", "description", "default", "min", "max", "scale", "min_positive")
    slider = {k: control[k] for k in keys}
    slider["symbol"] = list(control["symbol"])
    slider["label"] = (f"{control['html']} [{html.escape(control['unit'])}]"
                       if control["unit"] else control["html"])
    return slider


def _restricted(model, zeros, o, i):
    form = model._state_space_form(frozenset(zeros))
    n = form.A.shape[0]
    return (form.A, form.B[:, i] if n else sp.zeros(0, 1),
            form.C[o, :] if n else sp.zeros(1, 0), form.D[o, i])


def _same(mats, other, zero_rules):
    if any(a.shape != b.shape for a, b in zip(mats[:3], other[:3])):
        return False
    pairs = [(a, b) for ma, mb in zip(mats[:3], other[:3]) for a, b in zip(ma, mb)]
    pairs.append((mats[3], other[3]))
    return all(sp.simplify(sp.sympify(b).subs(zero_rules) - a) == 0 for a, b in pairs)


def _linear_numerics(model, output, input):
    """Code variants for ``A, B, C, D`` of one output row and input column."""
    o, i = model.outputs.index(output), model.inputs.index(input)
    printer = _Printer({p.symbol: f"p[{json.dumps(name)}]" for name, p in model.parameters.items()})
    js = printer.doprint
    allow_zero = [n for n, p in model.parameters.items() if p.allow_zero]
    variants, select = [], {}
    for r in range(len(allow_zero) + 1):
        for zeros in itertools.combinations(allow_zero, r):
            mats = _restricted(model, zeros, o, i)
            for k, var in enumerate(variants):
                if set(var["zeros"]) <= set(zeros):
                    rules = {model.parameters[n].symbol: 0 for n in zeros}
                    if _same(mats, var["_mats"], rules):
                        select[",".join(zeros)] = k
                        break
            else:
                a, b, c, d = mats
                n = a.shape[0]
                rows = ", ".join("[" + ", ".join(js(a[r_, c_]) for c_ in range(n)) + "]"
                                 for r_ in range(n))
                code = (f"return [[{rows}], [{', '.join(js(v) for v in b)}], "
                        f"[{', '.join(js(v) for v in c)}], {js(d)}];")
                select[",".join(zeros)] = len(variants)
                variants.append({"zeros": list(zeros), "n_states": n, "code": code,
                                 "_mats": mats})
    for var in variants:
        del var["_mats"]
    return {"allow_zero": allow_zero, "variants": variants, "select": select}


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


def _nonlinear_numerics(model, output, input):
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
    signal_names = model._names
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
        "output": f"return {js(form.outputs[model.outputs.index(output)])};",
        "initial": "return [[" + ", ".join(js(sp.sympify(v)) for v in x0) + "], ["
                   + ", ".join(js(sp.sympify(v)) for v in u0) + "]];",
    }


def explorer_spec(model, output=None, input=None, curves=None, t_final=None, amplitude=None):
    """Describe a step-response explorer for the in-page JavaScript runtime.

    Parameters
    ----------
    model : ee3002.system.Model
        The lecture model.
    output, input : str, optional
        Signal names; default to the model's main output and input.
    curves : dict, optional
        ``{label: overrides}``, one plotted curve each.  ``overrides`` maps
        parameter names to values (in their units) that replace the slider
        values for that curve, e.g. ``{"La": 0.0}``; the key ``"linear"``
        set to ``False`` integrates the nonlinear equations (nonlinear
        models only; linear models ignore it).  Default
        ``{"step response": {}}``.
    t_final : float, optional
        Duration [s]; default ``model.t_final``.
    amplitude : float, optional
        Default step size, in the input's unit; default
        ``model.step_amplitude``.  The sliders are those of
        :func:`ee3002.explorer.controls`.

    Returns
    -------
    dict
        JSON-serialisable: ``model``, ``title``, ``output`` and ``input``
        (name, unit, description, HTML ``label``, ``symbol`` parts),
        ``t_final`` [s], ``n_points`` (uniform from 0 to ``t_final``),
        ``amplitude`` and ``parameters`` (sliders: name, HTML label with
        unit, unit, default, min, max, ``scale`` and ``min_positive``), ``curves`` (label,
        ``linear``, overrides), ``linear`` (JavaScript code variants) and
        ``nonlinear`` (JavaScript code, or ``None`` for a linear model).

    Raises
    ------
    ValueError
        For an unknown signal or parameter, a non-physical override, or a
        non-positive `t_final`.

    Examples
    --------
    >>> import ee3002
    >>> spec = explorer_spec(ee3002.model("dc_motor"), curves={"La": {}, "La = 0": {"La": 0.0}})
    >>> [p["label"] for p in spec["parameters"]][:2]
    ['J<sub>m</sub> [kg·m²]', 'b [N·m·s/rad]']
    >>> sorted(spec["linear"]["select"].items())
    [('', 0), ('La', 1), ('b', 0), ('b,La', 1)]
    """
    output = model._check_signal(output, "output")
    input = model._check_signal(input, "input")
    t_final = float(model.default_timepts(t_final)[-1])
    amplitude = float(model.step_amplitude if amplitude is None else amplitude)
    if not math.isfinite(amplitude):
        raise ValueError(f"amplitude = {amplitude!r} must be finite")
    curves = {"step response": {}} if curves is None else curves
    curve_list = []
    for label, overrides in curves.items():
        linear, changed = split_curve(overrides)
        values = model.values(**changed)  # validates names and values
        curve_list.append({"label": str(label), "linear": linear or model.is_linear,
                           "overrides": {n: values[n] for n in changed}})
    sliders = [_slider(c) for c in controls(model, amplitude)]
    return {
        "version": 3,  # 2: nonlinear "constants", "rhs" into an array; 3: its "tableau"
        "model": model.name,
        "title": model.title,
        "output": _signal(model, output),
        "input": _signal(model, input),
        "t_final": t_final,
        "n_points": N_TIMEPTS,
        "amplitude": sliders[-1],
        "parameters": sliders[:-1],
        "curves": curve_list,
        "linear": _linear_numerics(model, output, input),
        "nonlinear": None if all(c["linear"] for c in curve_list)
        else _nonlinear_numerics(model, output, input),
    }
