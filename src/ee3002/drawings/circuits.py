"""Circuit schematics of the lecture's electrical models, drawn by schemdraw.

One function per model name, each taking the :class:`~ee3002.system.Model`
and labelling every part with the model's own symbols (``R_1``, ``C_2``,
``v_i``...), so a renamed symbol in a model shows up in its picture.

The schematic is laid out with schemdraw and rendered onto a
:class:`matplotlib.figure.Figure` that is *not* registered with pyplot
(schemdraw's own matplotlib backend would call ``pyplot.figure()`` outside
Jupyter, and every sketch would then stay alive in pyplot's registry).  A
notebook shows the returned figure as an image, exactly like the figures
of :mod:`ee3002.plots`, so myst-nb applies a code cell's caption and alt
text to it; matplotlib's mathtext renders the labels' LaTeX.

>>> import ee3002
>>> from ee3002.drawings import circuits
>>> fig = circuits.bridged_tee(ee3002.model("bridged_tee"))
>>> "$R_{1}$" in circuits.labels(fig)
True
"""

from __future__ import annotations

import sympy as sp

from ee3002.derive import t
from ee3002.printing import latex

__all__ = ["bridged_tee", "opamp_summer", "opamp_integrator", "dc_motor", "render", "labels"]

#: Drawing scale [inch per schemdraw unit]; schemdraw's default.
INCHES_PER_UNIT = 0.5
#: Label font size [pt].
FONTSIZE = 14
#: Font size of the node numbers [pt].
NODE_FONTSIZE = 11
#: Colour of node numbers and mechanical annotations.
NOTE_COLOR = "#1f4e9c"
#: White space around the drawing [schemdraw units].
MARGIN = 0.4


def _symbol(model, name):
    """The sympy symbol of a parameter or signal of `model`, by name."""
    if name in model.parameters:
        return model.parameters[name].symbol
    if name in model.signals:
        return model.signals[name].symbol
    raise ValueError(f"model {model.name!r} has no parameter or signal {name!r}; "
                     f"it has: {', '.join([*model.parameters, *model.signals])}")


def _math(expr):
    """``$...$`` label of a sympy expression, in the lecture's notation."""
    return f"${latex(expr)}$"


def _label(model, name):
    """``$...$`` label of a parameter or signal of `model`, e.g. ``$R_{1}$``."""
    return _math(_symbol(model, name))


def _check(model, name):
    if getattr(model, "name", None) != name:
        raise ValueError(f"this schematic draws model {name!r}; got "
                         f"{getattr(model, 'name', model)!r}")


def _drawing():
    import schemdraw

    drawing = schemdraw.Drawing(show=False)
    drawing.config(fontsize=FONTSIZE, unit=3.0, inches_per_unit=INCHES_PER_UNIT)
    return drawing


def render(drawing, alt=None):
    """Render a schemdraw drawing onto a figure not registered with pyplot.

    Parameters
    ----------
    drawing : schemdraw.Drawing
        A finished drawing.
    alt : str, optional
        A one-sentence description of the picture for readers who cannot
        see it, kept as the figure's label (``fig.get_label()``), as the
        mechanical sketches do.  The book's alt text itself is the
        notebook cell's ``mystnb.image.alt`` metadata.

    Returns
    -------
    matplotlib.figure.Figure
        Sized at ``INCHES_PER_UNIT`` inch per schemdraw unit, axes hidden;
        the drawing itself is kept as ``fig.drawing``.
    """
    from matplotlib.figure import Figure

    fig = Figure(dpi=96)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    drawing.draw(canvas=ax, show=False)
    box = drawing.get_bbox()
    x0, x1 = box.xmin - MARGIN, box.xmax + MARGIN
    y0, y1 = box.ymin - MARGIN, box.ymax + MARGIN
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.set_size_inches(INCHES_PER_UNIT * (x1 - x0), INCHES_PER_UNIT * (y1 - y0))
    fig.drawing = drawing
    if alt:
        fig.set_label(alt)
    return fig


def labels(fig):
    """Every text shown in a rendered schematic.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        As returned by one of the schematic functions.

    Returns
    -------
    list of str
        The texts, LaTeX included (``"$R_{1}$"``).
    """
    from matplotlib.text import Text

    return [a.get_text() for a in fig.findobj(Text) if a.get_text()]


def _text(xy, text, color=None, fontsize=None):
    """A free text centred at `xy` (drawing coordinates)."""
    import schemdraw.elements as elm

    return elm.Label(theta=0).at(xy).label(text, loc="center", halign="center",
                                           valign="center", color=color, fontsize=fontsize)


def _node(element, number, loc):
    """Label a :class:`schemdraw.elements.Dot` with its node number."""
    offsets = {"bottom": (0.0, -0.15), "top": (0.0, 0.15), "left": (-0.15, 0.0),
               "right": (0.2, -0.2)}
    return element.label(str(number), loc=loc, ofst=offsets.get(loc),
                         fontsize=NODE_FONTSIZE, color=NOTE_COLOR)


# ------------------------------------------------------------------ bridged tee
def bridged_tee(model):
    """Schematic of the bridged-tee RC network, nodes numbered as on the slide.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``"bridged_tee"`` model (for its symbols).

    Returns
    -------
    matplotlib.figure.Figure
        Source ``v_i`` between ground (node 4) and node 1; ``R_1`` from
        node 1 to 2, ``R_2`` from 2 to 3, ``C_1`` from node 2 to ground,
        ``C_2`` bridging nodes 1 and 3; output ``v_3`` at node 3.

    Raises
    ------
    ValueError
        If `model` is not the bridged-tee model.
    """
    import schemdraw.elements as elm

    _check(model, "bridged_tee")
    drawing = _drawing()
    with drawing:
        source = elm.SourceV().up().label(_label(model, "vi"), loc="bottom")
        elm.Line().right(1.0)
        node1 = _node(elm.Dot(), 1, "bottom")
        elm.Resistor().right().label(_label(model, "R1"))
        node2 = _node(elm.Dot(), 2, "top")
        elm.Resistor().right().label(_label(model, "R2"))
        node3 = _node(elm.Dot(), 3, "bottom")
        elm.Line().right(1.5)
        out = elm.Dot(open=True)
        elm.Capacitor().at(node2.center).down().toy(source.start).label(_label(model, "C1"))
        node4 = _node(elm.Dot(), 4, "right")
        elm.Line().at(source.start).tox(out.center)
        ground_out = elm.Dot(open=True)
        elm.Gap().at(out.center).to(ground_out.center).label(
            ["+", _label(model, "v3"), "−"], loc="bottom")
        elm.Line().at(node1.center).up(2.0)
        elm.Capacitor().right().tox(node3.center).label(_label(model, "C2"))
        elm.Line().down().toy(node3.center)
        elm.Ground().at(node4.center)
    return render(drawing)


# -------------------------------------------------------------------- op-amps
def _inverting_stage(model, feedback, inputs, output):
    """An inverting op-amp stage: input resistors into the ``-`` node,
    a feedback element from output to ``-``, ``+`` grounded.

    `feedback` is ``(element class, parameter name)``; `inputs` a list of
    ``(signal name, resistor name)``.
    """
    import schemdraw.elements as elm

    drawing = _drawing()
    with drawing:
        amp = elm.Opamp(leads=True)
        elm.Line().at(amp.in2).down(0.75)
        elm.Ground(lead=False)
        elm.Line().at(amp.in1).left(1.5)
        junction = elm.Dot()
        if len(inputs) == 1:
            signal, resistor = inputs[0]
            elm.Resistor().left().label(_label(model, resistor))
            elm.Dot(open=True).label(_label(model, signal), loc="left")
        else:
            for (signal, resistor), direction in zip(inputs, ("up", "down")):
                getattr(elm.Line().at(junction.center), direction)(1.0)
                if direction == "up":
                    elm.Dot()  # the feedback wire passes this joint
                elm.Resistor().left().label(_label(model, resistor))
                elm.Dot(open=True).label(_label(model, signal), loc="left")
        element, name = feedback
        elm.Line().at(junction.center).up(2.5 if len(inputs) > 1 else 2.0)
        element().right().tox(amp.out).label(_label(model, name))
        elm.Line().down().toy(amp.out)
        elm.Dot()
        elm.Line().at(amp.out).right(1.0)
        elm.Dot(open=True).label(_label(model, output), loc="right")
        # The ideal op-amp holds its inverting input at the + input's 0 V.
        _text((junction.center[0] + 0.75, junction.center[1] + 0.45), "$v_- = 0$",
              color=NOTE_COLOR, fontsize=NODE_FONTSIZE)
    return drawing


def opamp_summer(model):
    """Schematic of the inverting op-amp summer.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``"opamp_summer"`` model (for its symbols).

    Returns
    -------
    matplotlib.figure.Figure
        ``v_1`` through ``R_1`` and ``v_2`` through ``R_2`` into the
        inverting input, feedback ``R_f``, ``+`` input grounded, output
        ``v_o``.

    Raises
    ------
    ValueError
        If `model` is not the op-amp summer model.
    """
    import schemdraw.elements as elm

    _check(model, "opamp_summer")
    drawing = _inverting_stage(model, (elm.Resistor, "Rf"), [("v1", "R1"), ("v2", "R2")],
                               "vo")
    return render(drawing)


def opamp_integrator(model):
    """Schematic of the op-amp integrator.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``"opamp_integrator"`` model (for its symbols).

    Returns
    -------
    matplotlib.figure.Figure
        ``v_in`` through ``R_in`` into the inverting input, feedback
        capacitor ``C``, ``+`` input grounded, output ``v_o``.

    Raises
    ------
    ValueError
        If `model` is not the op-amp integrator model.
    """
    import schemdraw.elements as elm

    _check(model, "opamp_integrator")
    drawing = _inverting_stage(model, (elm.Capacitor, "C"), [("vin", "Rin")], "vo")
    return render(drawing)


# ------------------------------------------------------------------- DC motor
def dc_motor(model):
    """Schematic of the DC motor: armature circuit and rotor.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``"dc_motor"`` model (for its symbols).

    Returns
    -------
    matplotlib.figure.Figure
        Armature loop: source ``v_a``, ``R_a``, ``L_a`` and the motor,
        whose back-emf is ``e = K_e θ̇``, current ``i_a``; beside it the
        rotor (inertia ``J_m``, viscous friction ``b``) driven by the
        torque ``T = K_t i_a``, angle ``θ``.

    Raises
    ------
    ValueError
        If `model` is not the DC-motor model.
    """
    import schemdraw.elements as elm

    _check(model, "dc_motor")
    theta = _symbol(model, "theta")
    back_emf = sp.Eq(sp.Symbol("e"), _symbol(model, "Ke") * sp.Derivative(theta, t))
    torque = sp.Eq(sp.Symbol("T"), _symbol(model, "Kt") * _symbol(model, "ia"))
    drawing = _drawing()
    with drawing:
        source = elm.SourceV().up().label(_label(model, "va"), loc="bottom")
        wire = elm.Line().right(1.5)
        elm.CurrentLabel(length=1.0, ofst=0.25).at(wire).label(_label(model, "ia"))
        elm.Resistor().right().label(_label(model, "Ra"))
        elm.Inductor().right().label(_label(model, "La"))
        elm.Line().right(0.5)
        motor = elm.Motor().down().label(["+", _math(back_emf), "−"], loc="top", ofst=0.3)
        elm.Line().toy(source.start)
        elm.Line().tox(source.start)
        # Rotor: shaft out of the motor, the inertia Jm, a bearing with b.
        x0, y0 = motor.center
        shaft_start, rotor_x = x0 + 0.5, x0 + 2.6
        elm.Line(lw=4).at((shaft_start, y0)).to((rotor_x, y0))
        elm.Rect((0, 1.1), (0.8, -1.1), fill="#d9d9d9", theta=0).at((rotor_x, y0))
        _text((rotor_x + 0.4, y0 + 1.45), _label(model, "Jm"))
        bearing_x = rotor_x + 1.8
        elm.Line(lw=4).at((rotor_x + 0.8, y0)).to((bearing_x + 0.7, y0))
        for sign in (1, -1):
            y_in, y_out = y0 + sign * 0.12, y0 + sign * 0.6
            elm.Rect((0, y_in - y0), (0.5, y_out - y0), fill="#f2f2f2", theta=0).at(
                (bearing_x, y0))
            # hatching: the bearing is fixed to the frame
            elm.Line().at((bearing_x - 0.1, y_out)).to((bearing_x + 0.6, y_out))
            for k in range(4):
                xk = bearing_x - 0.05 + 0.18 * k
                elm.Line(lw=1).at((xk, y_out)).to((xk + 0.15, y_out + 0.2 * sign))
        _text((bearing_x + 0.25, y0 - 1.2), _label(model, "b"))
        # direction of rotation and the torque, between motor and rotor
        arrow_x = (shaft_start + rotor_x) / 2
        elm.Arc2(k=0.6, arrow="->", color=NOTE_COLOR, theta=0).at(
            (arrow_x - 0.25, y0 - 0.5)).to((arrow_x - 0.25, y0 + 0.5))
        omega = sp.Eq(_symbol(model, "omega"), sp.Derivative(theta, t))
        _text((arrow_x, y0 + 1.0), f"{_label(model, 'theta')}, {_math(omega)}",
              color=NOTE_COLOR)
        _text((arrow_x, y0 - 1.0), _math(torque), color=NOTE_COLOR)
    return render(drawing)
