"""Sketches of the lecture's mechanical systems, drawn with matplotlib.

Every function takes the :class:`~ee3002.system.Model` and returns a new
:class:`matplotlib.figure.Figure` (never registered with pyplot) showing the
system the way a textbook draws it: masses as boxes, springs as zigzags,
dampers as dashpots, fixed ground hatched, forces and displacements as
arrows.  Every label is the model's own symbol, printed by
:func:`ee3002.printing.latex`, so a renamed parameter renames the picture.

The figure's title names the system; ``figure.get_label()`` holds a
one-sentence description for alt text.
"""

from __future__ import annotations

import numpy as np

from ee3002.printing import latex

__all__ = ["cruise_control", "quarter_car", "pendulum", "satellite", "disk_drive",
           "gear_motor"]

#: Line colour, mass fill and secondary (reference) colour.
INK = "black"
FILL = "#dfe6ef"
MUTED = "0.45"
#: Label font size [pt].
FONT = 14
#: Line width of springs, dampers and outlines [pt].
LW = 1.6


# ----------------------------------------------------------------- labels
def _sym(model, *names, sep=r"\,"):
    """Mathtext of one or more model symbols, e.g. ``'$k_{s}$'``."""
    parts = []
    for name in names:
        item = model.parameters.get(name) or model.signals.get(name)
        parts.append(latex(item.symbol))
    return "$" + sep.join(parts) + "$"


def _figure(model, width, height, xlim, ylim, description):
    """A blank, equal-aspect drawing area with the model's title."""
    from ee3002.plots import SVGFigure

    fig = SVGFigure(figsize=(width, height), dpi=96)
    ax = fig.add_axes((0.01, 0.01, 0.98, 0.86))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.suptitle(model.title, fontsize=13, y=0.97)
    fig.set_label(description)
    return fig, ax


# ------------------------------------------------------------- primitives
def _unit(p0, p1):
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = float(np.hypot(*(p1 - p0)))
    along = (p1 - p0) / length
    return p0, p1, length, along, np.array([-along[1], along[0]])


def spring_points(p0, p1, coils=5, width=0.12, lead=0.12):
    """Vertices of a zigzag spring from `p0` to `p1`, an ``(n, 2)`` array."""
    p0, _p1, length, along, normal = _unit(p0, p1)
    lead = min(lead, 0.25 * length)
    body = length - 2 * lead
    n = 2 * coils
    fractions = np.concatenate(([0.0], (np.arange(n) + 0.5) / n, [1.0]))
    offsets = np.concatenate(([0.0], width * (-1.0) ** np.arange(n), [0.0]))
    s = np.concatenate(([0.0], lead + body * fractions, [length]))
    o = np.concatenate(([0.0], offsets, [0.0]))
    return p0 + np.outer(s, along) + np.outer(o, normal)


def spring(ax, p0, p1, coils=5, width=0.12, lead=0.12, **style):
    """Zigzag spring from `p0` to `p1` (data units); returns the line."""
    points = spring_points(p0, p1, coils, width, lead)
    return ax.plot(points[:, 0], points[:, 1], color=INK, lw=LW, solid_joinstyle="miter",
                   **style)[0]


def damper_points(p0, p1, width=0.12):
    """Polylines of a dashpot from `p0` (cylinder end) to `p1` (rod end):
    rod, cylinder, piston, piston rod, each an ``(n, 2)`` array."""
    p0, _p1, length, along, normal = _unit(p0, p1)

    def at(s, o=0.0):
        return p0 + s * length * along + o * normal

    w = width
    cyl0, cyl1, piston = 0.28, 0.72, 0.52
    return [np.array(line) for line in (
        [at(0), at(cyl0)],                                            # rod to cylinder
        [at(cyl1, w), at(cyl0, w), at(cyl0, -w), at(cyl1, -w)],       # cylinder (open end)
        [at(piston, 0.75 * w), at(piston, -0.75 * w)],                # piston
        [at(piston), at(1)],                                          # piston rod
    )]


def damper(ax, p0, p1, width=0.12, **style):
    """Dashpot from `p0` (cylinder end) to `p1` (piston-rod end); returns
    its four lines."""
    return [ax.plot(pts[:, 0], pts[:, 1], color=INK, lw=LW, solid_capstyle="butt",
                    **style)[0] for pts in damper_points(p0, p1, width)]


def mass(ax, x0, y0, width, height, label=None, fontsize=FONT, fill=FILL, **style):
    """A mass as a filled box with its label in the middle; returns the
    box and the label (or None)."""
    from matplotlib.patches import Rectangle

    box = ax.add_patch(Rectangle((x0, y0), width, height, facecolor=fill, edgecolor=INK,
                                 lw=LW, zorder=2, **style))
    text = None
    if label:
        text = ax.text(x0 + width / 2, y0 + height / 2, label, ha="center", va="center",
                       fontsize=fontsize, zorder=3)
    return box, text


def ground(ax, p0, p1, side=-1, spacing=0.1, depth=0.08):
    """Fixed ground: a line from `p0` to `p1`, hatched on `side` (-1 right of
    the direction p0 -> p1, i.e. below a left-to-right line; +1 the other)."""
    p0, p1, length, along, normal = _unit(p0, p1)
    ax.plot([p0[0], p1[0]], [p0[1], p1[1]], color=INK, lw=LW + 0.4, solid_capstyle="butt")
    n = max(2, int(round(length / spacing)))
    for k in range(n):
        a = p0 + (k + 0.5) * length / n * along
        b = a + depth * (side * normal - 0.9 * along)
        ax.plot([a[0], b[0]], [a[1], b[1]], color=INK, lw=0.9)


def arrow(ax, start, end, label=None, label_at=None, ha="center", va="center",
          color=INK, lw=LW, fontsize=FONT, **style):
    """Straight arrow (force, displacement) with an optional label."""
    from matplotlib.patches import FancyArrowPatch

    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=14,
                                 color=color, lw=lw, shrinkA=0, shrinkB=0, zorder=4, **style))
    if label:
        ax.text(*(label_at if label_at is not None else end), label, ha=ha, va=va,
                fontsize=fontsize, color=color)


def arc_arrow(ax, center, radius, start, end, label=None, label_at=None, ha="center",
              va="center", ry=None, color=INK, lw=LW, fontsize=FONT):
    """Curved arrow along a circle (or an ellipse of half-height `ry`) from
    angle `start` to `end` [deg]; counterclockwise when ``end > start``."""
    from matplotlib.patches import FancyArrowPatch
    from matplotlib.path import Path

    a = np.radians(np.linspace(start, end, 60))
    ry = radius if ry is None else ry
    pts = np.column_stack((center[0] + radius * np.cos(a), center[1] + ry * np.sin(a)))
    ax.add_patch(FancyArrowPatch(path=Path(pts), arrowstyle="-|>", mutation_scale=13,
                                 color=color, lw=lw, shrinkA=0, shrinkB=0, zorder=4))
    if label:
        ax.text(*label_at, label, ha=ha, va=va, fontsize=fontsize, color=color)


def displacement(ax, x, y, length, label, horizontal=False, tick=0.12, side="right"):
    """Displacement coordinate: a reference tick and an arrow from it."""
    if horizontal:
        ax.plot([x, x], [y - tick, y + tick], color=INK, lw=1.2)
        arrow(ax, (x, y), (x + length, y), label, label_at=(x + length + 0.06, y),
              ha="left")
    else:
        ax.plot([x - tick, x + tick], [y, y], color=INK, lw=1.2)
        arrow(ax, (x, y), (x, y + length), label,
              label_at=(x + (0.08 if side == "right" else -0.08), y + length),
              ha="left" if side == "right" else "right", va="top")


def note(ax, x, y, text, **kwargs):
    """A small grey description next to a part of the drawing."""
    kwargs = {"ha": "left", "va": "center", "fontsize": 10, "color": MUTED, **kwargs}
    ax.text(x, y, text, **kwargs)


# ------------------------------------------------------------------ sketches
def cruise_control(model):
    """A car as a mass pushed by the engine force against friction.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``cruise_control`` model; its symbols label the drawing.

    Returns
    -------
    matplotlib.figure.Figure
        Mass `m` on wheels, engine force `u` forward, friction `b v`
        backward, position `x` and velocity `v`.
    """
    fig, ax = _figure(model, 6.4, 2.5, (-0.5, 6.1), (-0.25, 2.1),
                      "A car drawn as a box of mass m on wheels: the engine force u pushes it "
                      "forward, the friction force b v opposes its velocity v, and x is its "
                      "position along the road.")
    ground(ax, (-0.4, 0.0), (6.0, 0.0))
    from matplotlib.patches import Circle

    mass(ax, 2.0, 0.4, 2.0, 1.0, _sym(model, "m"))
    for cx in (2.45, 3.55):
        ax.add_patch(Circle((cx, 0.2), 0.2, facecolor="white", edgecolor=INK, lw=LW, zorder=3))
        ax.add_patch(Circle((cx, 0.2), 0.03, color=INK, zorder=4))
    arrow(ax, (0.5, 0.9), (2.0, 0.9), _sym(model, "u"), label_at=(1.25, 1.1), va="bottom")
    note(ax, 0.5, 0.68, "engine force")
    arrow(ax, (5.5, 0.9), (4.0, 0.9), _sym(model, "b", "v"), label_at=(4.75, 1.1),
          va="bottom")
    note(ax, 4.15, 0.68, "friction")
    ax.plot([2.0, 2.0], [1.55, 1.95], color=INK, lw=1.2)
    arrow(ax, (2.0, 1.75), (3.2, 1.75))
    ax.text(3.3, 1.75, _sym(model, "x") + ",  " + _sym(model, "v") + r"$\;=\;$"
            + "$" + latex(model.signals["x"].symbol.diff()) + "$",
            ha="left", va="center", fontsize=FONT)
    return fig


def quarter_car(model):
    """Quarter-car suspension: body on spring and damper, wheel on the tire.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``quarter_car`` model.

    Returns
    -------
    matplotlib.figure.Figure
        Body `m2` (displacement `y`) on the suspension spring `ks` and
        damper `b`, wheel `m1` (displacement `x`) on the tire spring `kw`,
        standing on the road `r`.
    """
    fig, ax = _figure(model, 5.0, 4.6, (-1.85, 2.3), (-0.25, 3.15),
                      "Quarter-car model: the car body of mass m2, displacement y, rests on "
                      "the suspension spring ks and damper b in parallel; they sit on the "
                      "wheel of mass m1, displacement x, which rests on the tire spring kw "
                      "standing on the road, whose level is r.")
    # road, tire, wheel
    ground(ax, (-1.1, 0.0), (1.1, 0.0))
    note(ax, -1.75, 0.0, "road", ha="left")
    displacement(ax, -1.0, 0.0, 0.45, _sym(model, "r"), side="left")
    spring(ax, (0.0, 0.0), (0.0, 0.75), coils=4, width=0.13, lead=0.1)
    ax.text(0.22, 0.38, _sym(model, "kw"), ha="left", va="center", fontsize=FONT)
    note(ax, 0.6, 0.38, "tire")
    mass(ax, -0.7, 0.75, 1.4, 0.5, _sym(model, "m1"))
    note(ax, -1.75, 1.0, "wheel")
    displacement(ax, 1.0, 1.0, 0.45, _sym(model, "x"))
    # suspension: spring and damper in parallel
    spring(ax, (-0.35, 1.25), (-0.35, 2.25), coils=5, width=0.13, lead=0.14)
    ax.text(-0.58, 1.75, _sym(model, "ks"), ha="right", va="center", fontsize=FONT)
    damper(ax, (0.35, 1.25), (0.35, 2.25), width=0.13)
    ax.text(0.58, 1.75, _sym(model, "b"), ha="left", va="center", fontsize=FONT)
    note(ax, 0.9, 1.75, "suspension")
    mass(ax, -0.95, 2.25, 1.9, 0.7, _sym(model, "m2"))
    note(ax, -1.75, 2.6, "body")
    displacement(ax, 1.25, 2.6, 0.45, _sym(model, "y"))
    return fig


def pendulum(model, angle=30.0):
    """A point mass on a massless rod, driven by a torque at the pivot.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``pendulum`` model.
    angle : float, optional
        Angle drawn [deg] from the downward vertical.

    Returns
    -------
    matplotlib.figure.Figure
        Pivot with the torque `Tc`, rod of length `l`, mass `m` with its
        weight `m g`, angle `theta` from the downward vertical.
    """
    from matplotlib.patches import Circle

    fig, ax = _figure(model, 4.0, 4.2, (-0.85, 1.1), (-1.45, 0.3),
                      "Pendulum: a point mass m hangs from a pivot on a massless rod of "
                      "length l; θ is the angle from the downward vertical, counted "
                      "counterclockwise; the torque Tc acts at the pivot in the direction of "
                      "θ and the weight m g pulls the mass down.")
    ground(ax, (-0.45, 0.12), (0.45, 0.12), side=1)
    ax.plot([0, 0], [0, 0.12], color=INK, lw=LW)
    a = np.radians(angle)
    tip = np.array([np.sin(a), -np.cos(a)])
    ax.plot([0, 0], [0, -1.3], color=MUTED, lw=1.0, ls=(0, (5, 4)))
    ax.plot([0, tip[0]], [0, tip[1]], color=INK, lw=2.2, solid_capstyle="round")
    ax.add_patch(Circle((0, 0), 0.035, facecolor="white", edgecolor=INK, lw=LW, zorder=5))
    ax.add_patch(Circle(tip, 0.08, facecolor="0.25", edgecolor=INK, lw=LW, zorder=5))
    ax.text(tip[0] + 0.12, tip[1] + 0.04, _sym(model, "m"), ha="left", va="bottom",
            fontsize=FONT)
    mid = 0.6 * tip + 0.07 * np.array([np.cos(a), np.sin(a)])
    ax.text(*mid, _sym(model, "l"), ha="left", va="bottom", fontsize=FONT)
    half = np.radians(-90 + angle / 2)
    arc_arrow(ax, (0, 0), 0.36, -90, -90 + angle, _sym(model, "theta"),
              label_at=(0.47 * np.cos(half), 0.47 * np.sin(half)), ha="center", va="top")
    arc_arrow(ax, (0, 0), 0.22, 185, 255, _sym(model, "Tc"), label_at=(-0.24, -0.2),
              ha="right", va="top")
    arrow(ax, tip, tip + np.array([0, -0.45]), _sym(model, "m") + "$\\,$" + _sym(model, "g"),
          label_at=tip + np.array([0.08, -0.36]), ha="left")
    return fig


def satellite(model, angle=20.0):
    """Satellite with a thruster at arm `d`, attitude `θ`, disturbance `Md`.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``satellite`` model.
    angle : float, optional
        Attitude drawn [deg].

    Returns
    -------
    matplotlib.figure.Figure
        Body of inertia `I` with solar panels, thruster force `Fc` at
        distance `d` from the centre of mass, disturbance moment `Md`,
        attitude `theta` from an inertial reference.
    """
    from matplotlib.patches import Circle, Polygon, Rectangle
    from matplotlib.transforms import Affine2D

    fig, ax = _figure(model, 6.0, 3.3, (-2.3, 2.75), (-1.4, 1.15),
                      "Satellite seen along its rotation axis: a body of inertia I with two "
                      "solar panels, turned by the attitude angle θ from an inertial "
                      "reference line; a thruster at distance d from the centre of mass "
                      "pushes with force Fc, and the disturbance moment Md acts on the body.")
    a = np.radians(angle)
    rot = Affine2D().rotate(a)
    place = rot + ax.transData

    def p(x, y):
        return rot.transform((x, y))

    # inertial reference and body axis
    ax.plot([-2.2, 2.6], [0, 0], color=MUTED, lw=1.0, ls=(0, (5, 4)))
    note(ax, 0.95, -0.08, "inertial reference", va="top")
    end = p(2.35, 0)
    ax.plot([0, end[0]], [0, end[1]], color=MUTED, lw=1.0, ls=(0, (5, 4)))
    arc_arrow(ax, (0, 0), 2.2, 0, angle, _sym(model, "theta"),
              label_at=(2.3 * np.cos(a / 2) + 0.05, 2.3 * np.sin(a / 2)), ha="left")
    # panels, body, boom
    for sign in (-1, 1):
        x0 = 0.5 if sign > 0 else -1.75
        ax.add_patch(Rectangle((x0, -0.17), 1.25, 0.34, facecolor="#c9d3e6", edgecolor=INK,
                               lw=1.2, transform=place, zorder=2))
        for k in range(1, 5):
            ax.plot([x0 + k * 0.25] * 2, [-0.17, 0.17], color=INK, lw=0.6, transform=place,
                    zorder=2)
        ax.plot([x0, x0 + 1.25], [0, 0], color=INK, lw=0.6, transform=place, zorder=2)
    ax.add_patch(Rectangle((-0.5, -0.45), 1.0, 0.9, facecolor=FILL, edgecolor=INK, lw=LW,
                           transform=place, zorder=3))
    # thruster on the top edge; its force acts along the line y = d (body frame)
    ax.add_patch(Polygon([(0.3, 0.45), (0.3, 0.65), (0.5, 0.72), (0.5, 0.38)], closed=True,
                         facecolor="0.35", edgecolor=INK, lw=1.0, transform=place, zorder=3))
    ax.add_patch(Rectangle((0.05, 0.45), 0.25, 0.2, facecolor="0.6", edgecolor=INK, lw=1.0,
                           transform=place, zorder=3))
    note(ax, *(p(0.62, 0.92) + (0.0, 0.0)), "thruster", ha="left")
    start, stop = p(0.05, 0.55), p(-0.95, 0.55)
    arrow(ax, start, stop, _sym(model, "Fc"), label_at=stop + (-0.08, 0.05), ha="right")
    # arm d: from the centre of mass to the line of action
    c0, c1 = p(0.0, 0.0), p(0.0, 0.55)
    from matplotlib.patches import FancyArrowPatch

    ax.add_patch(FancyArrowPatch(c0, c1, arrowstyle="<|-|>", mutation_scale=10, color=INK,
                                 lw=1.0, shrinkA=0, shrinkB=0, zorder=5))
    ax.text(*(p(-0.07, 0.27)), _sym(model, "d"), ha="right", va="center", fontsize=FONT,
            zorder=5)
    ax.add_patch(Circle((0, 0), 0.045, color=INK, zorder=6))
    ax.text(*(p(0.1, -0.1)), _sym(model, "I"), ha="left", va="top", fontsize=FONT, zorder=6)
    # disturbance moment
    arc_arrow(ax, (0, 0), 1.05, 215, 285, _sym(model, "Md"),
              label_at=(1.05 * np.cos(np.radians(250)) - 0.1,
                        1.05 * np.sin(np.radians(250)) - 0.1), ha="right", va="top")
    note(ax, 0.15, -1.2, "disturbance moment", ha="left")
    return fig


def _disk(ax, x, half_height, width, label=None, label_y=None, y=0.0):
    """A rotating inertia seen from the side: a tall rounded box."""
    from matplotlib.patches import FancyBboxPatch

    ax.add_patch(FancyBboxPatch((x - width / 2, y - half_height), width, 2 * half_height,
                                boxstyle="round,pad=0,rounding_size=0.04", facecolor=FILL,
                                edgecolor=INK, lw=LW, zorder=3))
    if label:
        ax.text(x, y - half_height - 0.12 if label_y is None else label_y, label, ha="center",
                va="top", fontsize=FONT)


def _rotation(ax, x, label, ry=0.45, offset=0.1, y=0.0, reverse=False):
    """Rotation about a horizontal shaft: an elliptical arrow around it,
    drawn counterclockwise as seen from the right (clockwise with
    `reverse`)."""
    arc_arrow(ax, (x, y), 0.12, *((520, 200) if reverse else (200, 520)), ry=ry)
    ax.text(x, y + ry + offset, label, ha="center", va="bottom", fontsize=FONT)


def disk_drive(model):
    """Two inertias on a flexible shaft: motor `I1`, read head `I2`.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``disk_drive`` model.

    Returns
    -------
    matplotlib.figure.Figure
        Inertias `I1` (angle `theta1`, torques `Mc + Md`) and `I2`
        (angle `theta2`) coupled by the spring `k` and damper `b`.
    """
    fig, ax = _figure(model, 6.6, 2.9, (-1.75, 4.45), (-1.15, 1.15),
                      "Flexible read head seen from the side: the motor inertia I1, turned by "
                      "the torques Mc and Md, is coupled to the head inertia I2 by a "
                      "torsional spring k and damper b in parallel; θ1 and θ2 are "
                      "their angles.")
    ax.plot([-1.65, 4.35], [0, 0], color=MUTED, lw=0.9, ls=(0, (8, 3, 2, 3)))
    for x0, x1 in ((-1.5, -0.15), (3.35, 4.1)):
        ax.plot([x0, x1], [0, 0], color=INK, lw=3.0, solid_capstyle="butt", zorder=2)
    _disk(ax, 0.0, 0.75, 0.3, _sym(model, "I1"))
    note(ax, 0.0, 0.82, "motor", ha="center", va="bottom")
    _disk(ax, 3.2, 0.5, 0.3, _sym(model, "I2"))
    note(ax, 3.2, 0.57, "head", ha="center", va="bottom")
    spring(ax, (0.15, 0.32), (3.05, 0.32), coils=7, width=0.11, lead=0.25)
    ax.text(1.6, 0.5, _sym(model, "k"), ha="center", va="bottom", fontsize=FONT)
    damper(ax, (0.15, -0.32), (3.05, -0.32), width=0.11)
    ax.text(1.6, -0.5, _sym(model, "b"), ha="center", va="top", fontsize=FONT)
    # torques on I1 and the two angles
    arc_arrow(ax, (-1.1, 0), 0.1, 200, 520, ry=0.3, lw=2.0)
    ax.text(-1.1, -0.4, _sym(model, "Mc") + "$\\,+\\,$" + _sym(model, "Md"), ha="center",
            va="top", fontsize=FONT)
    note(ax, -1.1, 0.55, "torques", ha="center", va="bottom")
    _rotation(ax, -0.5, _sym(model, "theta1"), ry=0.3, offset=0.06)
    _rotation(ax, 3.75, _sym(model, "theta2"), ry=0.3, offset=0.06)
    return fig


def _bearing(ax, x, y, label, label_side=1):
    """A bearing with viscous friction: blocks above and below the shaft."""
    from matplotlib.patches import Rectangle

    for sign in (-1, 1):
        y0 = y + sign * 0.05 - (0.14 if sign < 0 else 0)
        ax.add_patch(Rectangle((x - 0.1, y0), 0.2, 0.14, facecolor="0.8", edgecolor=INK,
                               lw=1.0, hatch="////", zorder=3))
    ax.text(x, y + label_side * 0.26, label, ha="center",
            va="bottom" if label_side > 0 else "top", fontsize=FONT - 1)


def gear_motor(model):
    """Motor inertia and load inertia coupled by an N:1 gear pair.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``gear_motor`` model.

    Returns
    -------
    matplotlib.figure.Figure
        Motor rotor `Jm` (friction `b`, angle `theta_m`) driving a small
        gear that meshes with a gear `N` times larger on the load shaft,
        load `JL` (friction `bL`, angle `theta_L`).
    """
    from matplotlib.patches import Rectangle

    fig, ax = _figure(model, 6.8, 4.0, (-1.8, 5.25), (-2.6, 1.2),
                      "DC gear motor seen from the side: the motor, driven by the armature "
                      "voltage va, turns its rotor of inertia Jm with bearing friction b by "
                      "the angle θm; a small gear on the motor shaft meshes with a gear "
                      "N times larger on the load shaft, so the load of inertia JL, with "
                      "friction bL, turns by θL = θm / N. The mesh reverses the "
                      "sense of rotation, so the positive directions of θm and θL "
                      "are drawn opposite ways: with them the model's θm = N θL "
                      "holds with a plus sign.")
    y_load = -1.2       # load shaft: gear radii 0.3 and 0.9 (drawn ratio 3:1)
    # motor housing and the armature voltage
    ax.add_patch(Rectangle((-1.2, -0.45), 0.8, 0.9, facecolor="0.88", edgecolor=INK, lw=LW,
                           zorder=3))
    ax.text(-0.8, 0.0, "motor", ha="center", va="center", fontsize=9, zorder=4)
    arrow(ax, (-1.7, 0.75), (-1.2, 0.3))
    ax.text(-1.6, 0.82, _sym(model, "va"), ha="center", va="bottom", fontsize=FONT)
    # motor shaft: rotor, bearing, small gear
    ax.plot([-0.4, 2.75], [0, 0], color=INK, lw=3.0, solid_capstyle="butt", zorder=2)
    _disk(ax, 0.35, 0.55, 0.28, _sym(model, "Jm"))
    note(ax, 0.35, -1.02, "rotor", ha="center", va="top")
    _rotation(ax, 0.95, _sym(model, "theta_motor"), ry=0.3, offset=0.06)
    _bearing(ax, 1.55, 0.0, _sym(model, "b"), label_side=1)
    ax.add_patch(Rectangle((2.6, -0.3), 0.3, 0.6, facecolor="0.55", edgecolor=INK, lw=LW,
                           hatch="||", zorder=3))
    # load shaft: big gear, bearing, load
    ax.add_patch(Rectangle((2.6, y_load - 0.9), 0.3, 1.8, facecolor="0.85", edgecolor=INK,
                           lw=LW, hatch="||", zorder=3))
    ax.text(2.75, 0.42, _sym(model, "N") + "$\\,:\\,1$", ha="center", va="bottom",
            fontsize=FONT)
    note(ax, 2.75, 0.82, "gears", ha="center", va="bottom")
    ax.plot([2.9, 5.0], [y_load, y_load], color=INK, lw=3.0, solid_capstyle="butt", zorder=2)
    _bearing(ax, 3.55, y_load, _sym(model, "bL"), label_side=1)
    # An external mesh turns the load the other way: its positive direction
    # is drawn reversed, the convention in which the model's theta_m = N theta_L.
    _rotation(ax, 4.0, _sym(model, "theta_load"), ry=0.3, offset=0.06, y=y_load,
              reverse=True)
    note(ax, -1.7, -2.3, "positive " + _sym(model, "theta_motor") + " and "
         + _sym(model, "theta_load") + " drawn\nopposite ways, as the mesh\nturns them: "
         + _sym(model, "theta_motor") + "$\\,=\\,$" + _sym(model, "N") + "$\\,$"
         + _sym(model, "theta_load"), fontsize=12, color=INK, va="center")
    _disk(ax, 4.7, 0.6, 0.3, _sym(model, "JL"), y=y_load)
    note(ax, 4.7, y_load - 1.02, "load", ha="center", va="top")
    return fig
