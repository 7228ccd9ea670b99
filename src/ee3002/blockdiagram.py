"""The lecture's "Simulink" models as block diagrams: drawn and simulated
from one description.

The slides build the pendulum, the satellite and the cruise control from
integrator blocks (``1/s``), gains and a summing junction.  Here each
diagram is a :class:`Diagram`: a list of :class:`Block` s, each with its
input and output signal names, its value as a sympy expression in the
model's parameters and its place on a grid.  From that one description

- :func:`interconnect` builds the python-control system (gains and
  integrators :func:`control.tf`, sums :func:`control.summing_junction`,
  the pendulum's ``sin`` a :func:`control.nlsys`), wired by signal name
  with :func:`control.interconnect` and simulated by :func:`simulate`;
- :func:`draw` draws the block diagram with schemdraw (boxes, a summing
  junction, arrows labelled with the signals), as an SVG figure whose
  ``wires`` list what it drew, so a test checks that drawing and system
  have the same blocks and wiring.

Parameter values come from the model (``model.values(**params)``,
validated), so the diagram and the model describe the same system; the
tests check that both give the same response.

Examples
--------
>>> import ee3002
>>> from ee3002 import blockdiagram
>>> loop = blockdiagram.pendulum_loop(ee3002.model("pendulum"), linear=False)
>>> resp = blockdiagram.simulate(loop, t_final=10.0, amplitude=1.0)
>>> round(float(resp.outputs.max()), 3)
0.205
>>> diagram = blockdiagram.cruise_control_diagram(ee3002.model("cruise_control"))
>>> [block.name for block in diagram.blocks]
['input_gain', 'sum', 'integrator_v', 'friction', 'integrator_x']
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

__all__ = ["Block", "Diagram", "pendulum_diagram", "satellite_diagram",
           "cruise_control_diagram", "interconnect", "draw", "wiring", "pendulum_loop",
           "satellite_double_integrator", "cruise_control_loop", "simulate", "integrator",
           "gain", "response_figure", "SOLVER"]

#: Integrator settings of :func:`simulate`: an 8th-order Runge-Kutta method
#: with tolerances tight enough to agree with the exact linear solution to
#: better than 1e-6.
SOLVER = {"solve_ivp_method": "DOP853",
          "solve_ivp_kwargs": {"rtol": 1e-11, "atol": 1e-12}}

#: The input of a function block, in its expression (``-g/l sin(u)``).
U = sp.Symbol("u")


@dataclass(frozen=True)
class Block:
    """One block of a diagram.

    Parameters
    ----------
    name : str
        Block (python-control subsystem) name.
    kind : {"gain", "integrator", "sum", "function"}
        What it computes: ``value * u``, the integral of ``u``, the signed
        sum of its inputs, or ``value`` with :data:`U` replaced by ``u``.
    inputs : tuple of str
        Input signal names (a sum has several).
    output : str
        Output signal name.
    value : sympy.Expr, optional
        Gain, or function of :data:`U`, in the model's parameter symbols.
    signs : tuple of str, optional
        ``"+"`` or ``"-"`` per input of a sum.
    at : tuple of float
        ``(column, row)`` on the drawing grid; row 0 is the forward path,
        row 1 below it.
    flip : bool, optional
        Drawn right to left (a feedback path).
    """

    name: str
    kind: str
    inputs: tuple
    output: str
    value: object = None
    signs: tuple = ()
    at: tuple = (0, 0)
    flip: bool = False


@dataclass(repr=False)
class Diagram:
    """A block diagram: blocks wired by signal name.

    Parameters
    ----------
    name : str
        Name of the python-control system.
    model : ee3002.system.Model
        The model it rebuilds (symbols, parameter values).
    blocks : list of Block
        The blocks.
    inputs, outputs : tuple of str
        External signals.
    values : dict
        ``{parameter name: float}`` the numbers are taken at.
    labels : dict
        ``{signal name: LaTeX}`` for the wires.
    title : str
        What it shows, for captions.
    """

    name: str
    model: object
    blocks: list
    inputs: tuple
    outputs: tuple
    values: dict
    labels: dict = field(default_factory=dict)
    title: str = ""

    def __repr__(self):
        return (f"<ee3002 block diagram {self.name!r}: {len(self.blocks)} blocks, "
                f"inputs {', '.join(self.inputs)}, outputs {', '.join(self.outputs)}>")

    def _repr_svg_(self):
        """A notebook shows a diagram as its drawing (:func:`draw`)."""
        return draw(self).to_svg()

    def block(self, name):
        """The block called `name`."""
        for b in self.blocks:
            if b.name == name:
                return b
        raise ValueError(f"no block {name!r} in diagram {self.name!r}; blocks: "
                         + ", ".join(b.name for b in self.blocks))

    def source(self, signal):
        """The block whose output is `signal`, or ``None`` for an input."""
        for b in self.blocks:
            if b.output == signal:
                return b
        if signal in self.inputs:
            return None
        raise ValueError(f"signal {signal!r} of diagram {self.name!r} has no source")

    @property
    def caption(self):
        """A caption that calls the figure a block diagram."""
        return f"Block diagram of {self.title}."

    @property
    def alt(self):
        """Alt text: every block and where its output goes."""
        parts = []
        rank = {p.symbol: k for k, p in enumerate(self.model.parameters.values())}
        for b in self.blocks:
            ins = " and ".join(_plain(self, s) for s in b.inputs)
            if b.kind == "gain":
                what = f"multiplies {ins} by {_plain_expr(b.value, rank)}"
            elif b.kind == "integrator":
                what = f"integrates {ins}"
            elif b.kind == "sum":
                what = "adds " + " and ".join(("minus " if sign == "-" else "") + _plain(self, s)
                                              for s, sign in zip(b.inputs, b.signs))
            else:
                what = f"computes {_plain_expr(b.value.subs(U, sp.Symbol(ins)), rank)}"
            parts.append(f"a block that {what}, giving {_plain(self, b.output)}")
        return (f"Block diagram of {self.title}: " + "; ".join(parts) + ". Outputs: "
                + ", ".join(_plain(self, s) for s in self.outputs) + ".")


def _plain(diagram, signal):
    """A signal's name in words for alt text (theta_ddot -> θ̈)."""
    from ee3002.printing import symbol_parts

    model = diagram.model
    if signal in model.signals:
        base, sub = symbol_parts(model.signals[signal].symbol)
        return base + sub
    base, _, kind = signal.rpartition("_")
    if base in model.signals and kind in ("dot", "ddot"):
        b, sub = symbol_parts(model.signals[base].symbol)
        return b + ("\u0307" if kind == "dot" else "\u0308") + sub
    return signal.replace("_", " ")


def _plain_expr(expr, rank=None):
    """An expression in plain text for alt text: ``1/(m l²)``, factors in
    the model's parameter order (`rank`)."""
    import re

    from ee3002.printing import _arrange, symbol_parts

    num, den = sp.fraction(sp.together(expr))
    if den != 1 and not num.has(U) and not any(isinstance(a, sp.Function)
                                               for a in num.atoms(sp.Function)):
        bottom = _plain_expr(den, rank)
        bottom = f"({bottom})" if isinstance(den, (sp.Mul, sp.Add)) else bottom
        return f"{_plain_expr(num, rank)}/{bottom}"
    expr = _arrange(expr, rank or {})
    names = {sym: sp.Symbol("".join(symbol_parts(sym))) for sym in expr.free_symbols}
    text = sp.sstr(expr.xreplace(names), order="none")
    text = re.sub(r"\*\*2\b", "²", text).replace("*", " ")
    return text.replace("-", "−")


def _label_tex(diagram, b):
    from ee3002.printing import _arrange, latex

    rank = {p.symbol: k for k, p in enumerate(diagram.model.parameters.values())}
    if b.kind == "integrator":
        return r"\frac{1}{s}"
    if b.kind == "sum":
        return ""
    value = _arrange(sp.together(b.value), rank) if b.kind == "gain" else b.value
    if b.kind == "function":
        negative = value.could_extract_minus_sign()
        inner = -value if negative else value
        k, rest = inner.as_independent(U)
        text = latex(_arrange(sp.together(k), rank), order="none")
        text += " " + latex(rest).replace("u", r"\cdot")
        return ("-" if negative else "") + text
    num, den = sp.fraction(value)
    if den != 1:
        sign = "-" if num.could_extract_minus_sign() else ""
        num = -num if sign else num
        return (sign + r"\frac{" + latex(_arrange(num, rank), order="none") + "}{"
                + latex(_arrange(den, rank), order="none") + "}")
    return latex(value, order="none")


def _check_model(model, name):
    from ee3002.catalog import model as lookup

    if isinstance(model, str):
        model = lookup(model)
    if model.name != name:
        raise ValueError(f"expected the {name!r} model, got {model.name!r}")
    return model


def _signal_labels(model, *names):
    from ee3002.printing import latex

    labels = {}
    for name in names:
        base, _, kind = name.rpartition("_")
        if name in model.signals:
            labels[name] = latex(model.signals[name].symbol)
        elif kind in ("dot", "ddot") and base in model.signals:
            n = 1 if kind == "dot" else 2
            labels[name] = latex(sp.Derivative(model.signals[base].symbol,
                                               (model.signals[base].symbol.args[0], n)))
    return labels


# ----------------------------------------------------------------- diagrams
def pendulum_diagram(model, linear=False, **params):
    """The pendulum as two integrators in a loop (the slide's Simulink model).

    ::

        Tc --[1/(m l^2)]--(+)-- theta'' --[1/s]-- theta' --[1/s]--+-- theta
                           ^                                       |
                           +------[ -(g/l) sin(.) ]----------------+

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``pendulum`` model (or its name).
    linear : bool, optional
        ``True``: the feedback block is the gain ``-(g/l)``, the
        linearisation about theta = 0; ``False`` (default): the
        nonlinearity ``-(g/l) sin(theta)``.
    **params : float
        ``m`` [kg], ``l`` [m], ``g`` [m/s²]; the model's defaults fill the
        rest.

    Returns
    -------
    Diagram
        Input ``Tc`` [N·m], output ``theta`` [rad]; internal signals
        ``Tc_scaled`` and ``gravity`` [rad/s²], ``theta_ddot`` [rad/s²],
        ``theta_dot`` [rad/s].

    Raises
    ------
    ValueError
        For another model, an unknown parameter or a non-physical value.
    """
    model = _check_model(model, "pendulum")
    values = model.values(**params)
    m, l, g = (model.parameters[n].symbol for n in ("m", "l", "g"))
    feedback = -(g / l) * (U if linear else sp.sin(U))
    blocks = [
        Block("input_gain", "gain", ("Tc",), "Tc_scaled", 1 / (m * l**2), at=(0, 0)),
        Block("sum", "sum", ("Tc_scaled", "gravity"), "theta_ddot", signs=("+", "+"),
              at=(1, 0)),
        Block("integrator_1", "integrator", ("theta_ddot",), "theta_dot", at=(2, 0)),
        Block("integrator_2", "integrator", ("theta_dot",), "theta", at=(3, 0)),
        Block("gravity", "gain" if linear else "function", ("theta",), "gravity",
              -(g / l) if linear else feedback, at=(2.5, 1), flip=True),
    ]
    labels = _signal_labels(model, "Tc", "theta", "theta_dot", "theta_ddot")
    return Diagram("pendulum_loop_linear" if linear else "pendulum_loop_nonlinear", model,
                   blocks, ("Tc",), ("theta",), values, labels,
                   "the pendulum " + ("linearised about θ = 0" if linear else
                                      "(nonlinear)") + ": two integrators in a loop")


def satellite_diagram(model, **params):
    """The satellite as two integrators in series.

    ::

        Fc --[d]--(+)-- U --[1/I]-- theta'' --[1/s]-- theta' --[1/s]-- theta
        Md -------^

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``satellite`` model (or its name).
    **params : float
        ``I`` [kg·m²], ``d`` [m]; the model's defaults fill the rest.

    Returns
    -------
    Diagram
        Inputs ``Fc`` [N] and ``Md`` [N·m], output ``theta`` [rad];
        internal ``thruster_moment`` and ``moment`` [N·m],
        ``theta_ddot``, ``theta_dot``.
    """
    model = _check_model(model, "satellite")
    values = model.values(**params)
    inertia, arm = (model.parameters[n].symbol for n in ("I", "d"))
    blocks = [
        Block("thruster_arm", "gain", ("Fc",), "thruster_moment", arm, at=(0, 0)),
        Block("sum", "sum", ("thruster_moment", "Md"), "moment", signs=("+", "+"),
              at=(1, 0)),
        Block("inertia", "gain", ("moment",), "theta_ddot", 1 / inertia, at=(2, 0)),
        Block("integrator_1", "integrator", ("theta_ddot",), "theta_dot", at=(3, 0)),
        Block("integrator_2", "integrator", ("theta_dot",), "theta", at=(4, 0)),
    ]
    labels = _signal_labels(model, "Fc", "Md", "theta", "theta_dot", "theta_ddot")
    labels["moment"] = "U"
    return Diagram("satellite_double_integrator", model, blocks, ("Fc", "Md"), ("theta",),
                   values, labels, "the satellite: two integrators in series")


def cruise_control_diagram(model, **params):
    """The cruise control: one integrator with friction feedback.

    ::

        u --[1/m]--(+)-- v' --[1/s]--+-- v --[1/s]-- x
                    ^ -              |
                    +----[ b/m ]-----+

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``cruise_control`` model (or its name).
    **params : float
        ``m`` [kg], ``b`` [N·s/m]; the model's defaults fill the rest.

    Returns
    -------
    Diagram
        Input ``u`` [N], outputs ``v`` [m/s] and ``x`` [m]; internal
        ``u_scaled`` and ``friction`` [m/s²], ``v_dot`` [m/s²].
    """
    model = _check_model(model, "cruise_control")
    values = model.values(**params)
    m, b = (model.parameters[n].symbol for n in ("m", "b"))
    blocks = [
        Block("input_gain", "gain", ("u",), "u_scaled", 1 / m, at=(0, 0)),
        Block("sum", "sum", ("u_scaled", "friction"), "v_dot", signs=("+", "-"), at=(1, 0)),
        Block("integrator_v", "integrator", ("v_dot",), "v", at=(2, 0)),
        Block("friction", "gain", ("v",), "friction", b / m, at=(2, 1), flip=True),
        Block("integrator_x", "integrator", ("v",), "x", at=(3.3, 0)),
    ]
    labels = _signal_labels(model, "u", "v", "x", "v_dot")
    return Diagram("cruise_control_loop", model, blocks, ("u",), ("v", "x"), values, labels,
                   "the cruise control: an integrator with friction feedback")


# ------------------------------------------------------------- simulation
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


def _subsystem(diagram, b):
    import control

    subs = {diagram.model.parameters[n].symbol: v for n, v in diagram.values.items()}
    if b.kind == "gain":
        return gain(float(sp.sympify(b.value).subs(subs)), b.inputs[0], b.output, b.name)
    if b.kind == "integrator":
        return integrator(b.inputs[0], b.output, b.name)
    if b.kind == "sum":
        return control.summing_junction(
            inputs=[("-" if sign == "-" else "") + s for s, sign in zip(b.inputs, b.signs)],
            output=b.output, name=b.name)
    if b.kind == "function":
        f = sp.lambdify(U, sp.sympify(b.value).subs(subs), "numpy")
        return control.nlsys(None, lambda _t, _x, u, _p: np.array([f(u[0])]),
                             inputs=b.inputs[0], outputs=b.output, name=b.name)
    raise ValueError(f"block {b.name!r}: unknown kind {b.kind!r}; valid kinds: gain, "
                     "integrator, sum, function")


def interconnect(diagram):
    """The python-control system of a diagram.

    Parameters
    ----------
    diagram : Diagram
        E.g. from :func:`pendulum_diagram`.

    Returns
    -------
    control.InterconnectedSystem
        Wired by signal name, with the diagram's inputs and outputs; a
        linear state-space system when every block is linear.  Do not print
        it on a page: :func:`draw` shows the diagram.
    """
    import control

    return control.interconnect([_subsystem(diagram, b) for b in diagram.blocks],
                                inputs=list(diagram.inputs), outputs=list(diagram.outputs),
                                name=diagram.name)


def wiring(system):
    """Which block feeds which, read from a python-control interconnection.

    Parameters
    ----------
    system : control.InterconnectedSystem
        From :func:`interconnect`.

    Returns
    -------
    set of tuple
        ``(source, target)`` block names, ``source`` an external input's
        name for a wire from outside.
    """
    pairs = set()
    offsets_in, offsets_out = [], []
    n_in = n_out = 0
    for sub in system.syslist:
        offsets_in.append(n_in)
        offsets_out.append(n_out)
        n_in += sub.ninputs
        n_out += sub.noutputs
    owner_in = [sub.name for sub in system.syslist for _ in range(sub.ninputs)]
    owner_out = [sub.name for sub in system.syslist for _ in range(sub.noutputs)]
    cmap = np.asarray(system.connect_map)
    for i, j in zip(*np.nonzero(cmap)):
        pairs.add((owner_out[j], owner_in[i]))
    imap = np.asarray(system.input_map)
    for i, j in zip(*np.nonzero(imap)):
        pairs.add((system.input_labels[j], owner_in[i]))
    return pairs


def pendulum_loop(model, linear=True, **params):
    """The pendulum's block diagram as a python-control system.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``pendulum`` model (or its name).
    linear : bool, optional
        ``True`` (default): the linearised feedback gain ``-(g/l)``;
        ``False``: ``-(g/l) sin(theta)``.
    **params : float
        ``m`` [kg], ``l`` [m], ``g`` [m/s²].

    Returns
    -------
    control.InterconnectedSystem
        :func:`interconnect` of :func:`pendulum_diagram`: input ``Tc``
        [N·m], output ``theta`` [rad].

    Raises
    ------
    ValueError
        For another model, an unknown parameter or a non-physical value.
    """
    return interconnect(pendulum_diagram(model, linear=linear, **params))


def satellite_double_integrator(model, **params):
    """The satellite's block diagram as a python-control system.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``satellite`` model (or its name).
    **params : float
        ``I`` [kg·m²], ``d`` [m].

    Returns
    -------
    control.StateSpace
        :func:`interconnect` of :func:`satellite_diagram`: inputs ``Fc``
        [N] and ``Md`` [N·m], output ``theta`` [rad].
    """
    return interconnect(satellite_diagram(model, **params))


def cruise_control_loop(model, **params):
    """The cruise control's block diagram as a python-control system.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The ``cruise_control`` model (or its name).
    **params : float
        ``m`` [kg], ``b`` [N·s/m].

    Returns
    -------
    control.StateSpace
        :func:`interconnect` of :func:`cruise_control_diagram`: input
        ``u`` [N], outputs ``v`` [m/s] and ``x`` [m].
    """
    return interconnect(cruise_control_diagram(model, **params))


# ----------------------------------------------------------------- drawing
#: Grid spacing of the drawing [schemdraw units] along and across the path.
DX, DY = 2.5, 1.9
#: Block size and summing-junction radius [schemdraw units].
BOX_W, BOX_H, SUM_R = 1.3, 1.5, 0.32
#: Length of the arrows of external inputs and outputs [schemdraw units].
LEAD = 1.5
#: Label size [pt]: about 11 px when the figure is shown 360 px wide.
FONT = 17
#: Drawing scale [inch per schemdraw unit].
INCHES_PER_UNIT = 0.45


def _width(diagram, b):
    """Box width [schemdraw units] that fits the block's label."""
    from ee3002.printing import visible_length

    return max(BOX_W, 0.3 * visible_length(_label_tex(diagram, b)) + 0.5)


def _ports(b, x, y, width=BOX_W):
    left, right = (x - width / 2, y), (x + width / 2, y)
    if b.kind == "sum":
        return {"W": (x - SUM_R, y), "E": (x + SUM_R, y), "S": (x, y - SUM_R),
                "N": (x, y + SUM_R)}
    return {"in": right if b.flip else left, "out": left if b.flip else right}


def draw(diagram):
    """The block diagram, drawn by schemdraw, as an SVG figure.

    Parameters
    ----------
    diagram : Diagram
        E.g. from :func:`pendulum_diagram`.

    Returns
    -------
    ee3002.plots.SVGFigure
        A matplotlib figure (not registered with pyplot) that a notebook
        shows as SVG; ``fig.get_label()`` is the alt text
        (:attr:`Diagram.alt`), ``fig.caption`` the caption,
        ``fig.wires`` the set of ``(source, target)`` it drew (block
        names, an external input by its signal name), ``fig.blocks`` the
        ``{block name: label}`` of every block drawn, ``fig.drawing`` the
        schemdraw drawing.
    """
    import schemdraw
    import schemdraw.dsp as dsp
    import schemdraw.elements as elm

    d = schemdraw.Drawing(show=False)
    d.config(fontsize=FONT, unit=LEAD, inches_per_unit=INCHES_PER_UNIT, lw=1.6)
    where, ports, drawn = {}, {}, {}
    for b in diagram.blocks:
        x, y = b.at[0] * DX, -b.at[1] * DY
        where[b.name] = (x, y)
        width = _width(diagram, b)
        ports[b.name] = _ports(b, x, y, width)
        if b.kind == "sum":
            d += dsp.Circle(r=SUM_R).at((x, y)).anchor("center")
            drawn[b.name] = "+"
        else:
            tex = _label_tex(diagram, b)
            # \dfrac: full-size fractions, legible on a phone
            d += dsp.Box(w=width, h=BOX_H).at((x, y)).anchor("center").label(
                "$" + tex.replace(r"\frac", r"\dfrac") + "$", loc="center", fontsize=FONT)
            drawn[b.name] = tex

    def label(xy, text, **kw):
        d.add(elm.Label().at(xy).label(text, fontsize=FONT, **kw))

    consumers = {}
    for b in diagram.blocks:
        for sig in b.inputs:
            consumers.setdefault(sig, []).append(b)
    wires = set()
    taps = {}
    for b in diagram.blocks:
        for k, sig in enumerate(b.inputs):
            src = diagram.source(sig)
            here = ports[b.name]
            row_b = b.at[1]
            if b.kind == "sum":
                src_row = src.at[1] if src is not None else (1 if k else 0)
                port = "W" if k == 0 else ("S" if src_row > row_b else "N")
                target = here[port]
                sign = b.signs[k]
                off = {"W": (-0.4, 0.28), "S": (-0.28, -0.5), "N": (-0.28, 0.5)}[port]
                label((target[0] + off[0], target[1] + off[1]),
                      "$-$" if sign == "-" else "$+$")
            else:
                port, target = ("E" if b.flip else "W"), here["in"]
            if src is None:
                if port in ("S", "N"):
                    start = (target[0], target[1] + (-LEAD if port == "S" else LEAD))
                    d += elm.Arrow().at(start).to(target)
                    label((start[0], start[1] - 0.3), f"${diagram.labels.get(sig, sig)}$")
                else:
                    start = (target[0] - LEAD, target[1])
                    d += elm.Arrow().at(start).to(target)
                    label((start[0] + 0.45, start[1] + 0.35), f"${diagram.labels.get(sig, sig)}$")
                wires.add((sig, b.name))
                continue
            start = ports[src.name]["out"] if src.kind != "sum" else ports[src.name]["E"]
            same_row = src.at[1] == row_b and not b.flip and start[0] < target[0]
            if same_row:
                d += elm.Arrow().at(start).to(target)
                if sig in diagram.labels:
                    label(((start[0] + target[0]) / 2, start[1] + 0.35),
                          f"${diagram.labels[sig]}$")
            elif port in ("S", "N"):
                d += elm.Wire("-|", arrow="->").at(start).to(target)
            else:
                # a branch of a forward-path signal down into a feedback block
                tap = (start[0] + 0.55, start[1])
                taps[sig] = tap
                d += elm.Wire("|-", arrow="->").at(tap).to(target)
            wires.add((src.name, b.name))
    for sig in diagram.outputs:
        src = diagram.source(sig)
        start = ports[src.name]["out"]
        forward = [b for b in consumers.get(sig, []) if b.at[1] == src.at[1] and not b.flip]
        if forward:
            continue  # the wire to the next block carries its label
        end = (start[0] + LEAD, start[1])
        d += elm.Arrow().at(start).to(end)
        label((start[0] + 0.75, start[1] + 0.35), f"${diagram.labels.get(sig, sig)}$")
    for sig, tap in taps.items():
        d += elm.Dot(radius=0.09).at(tap)
        if sig not in diagram.outputs:
            continue
    return _render(d, diagram, wires, drawn)


def _render(drawing, diagram, wires, drawn):
    from ee3002.drawings.circuits import render

    fig = render(drawing, inches_per_unit=INCHES_PER_UNIT, margin=0.25)
    fig.set_label(diagram.alt)
    fig.caption = diagram.caption
    fig.wires = wires
    fig.blocks = drawn
    return fig


def simulate(system, timepts=None, t_final=10.0, amplitude=1.0, input=None):
    """Step response of a block diagram from rest.

    Parameters
    ----------
    system : control.InputOutputSystem or Diagram
        E.g. from :func:`pendulum_loop`; a :class:`Diagram` is first built
        by :func:`interconnect`.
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

    if isinstance(system, Diagram):
        system = interconnect(system)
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
        Axes title and y label (with unit; mathtext such as
        ``"$\\theta$ [rad]"`` is typeset); the time axis is labelled with
        an SI prefix (ms, µs) fitted to the duration.
    styles : dict, optional
        ``{label: matplotlib line keywords}``, e.g. ``{"block diagram":
        {"ls": "--"}}``.

    Returns
    -------
    ee3002.plots.SVGFigure
        Not registered with pyplot.
    """
    from ee3002.plots import new_figure, style_axes, time_axis

    fig = new_figure(6.4, 3.6)
    ax = fig.add_subplot()
    pairs = [(label, (r.time, r.outputs) if hasattr(r, "time") else r)
             for label, r in responses.items()]
    t_end = max(float(np.max(np.asarray(tv[0]))) for _, tv in pairs)
    scale = time_axis(ax, t_end)
    for label, (time, values) in pairs:
        ax.plot(np.asarray(time) / scale, np.ravel(values), label=label,
                **(styles or {}).get(label, {}))
    if ylabel:
        ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    style_axes(ax)
    ax.legend(loc="best")
    return fig
