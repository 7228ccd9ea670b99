"""Block diagrams of models, drawn by schemdraw's signal-processing elements.

One function per model name (none of the lecture's own examples is drawn
this way yet; ``./dev new-example NAME --drawing block`` adds one here).
Each takes the :class:`~ee3002.system.Model`, labels the signals and
blocks with the model's own symbols, and returns a
:class:`matplotlib.figure.Figure` not registered with pyplot, rendered by
:func:`ee3002.drawings.circuits.render` exactly like the circuit
schematics, so a notebook shows it as an image with the cell's caption
and alt text.

>>> drawing = _drawing()
>>> with drawing:
...     blocks = block_chain(["$u$", r"$\\frac{1}{s}$", "$y$"])
>>> "$y$" in labels(render(drawing, alt="An integrator from u to y."))
True
"""

from __future__ import annotations

from ee3002.derive import s  # noqa: F401  (the Laplace variable, for block labels)
from ee3002.drawings.circuits import _check, _drawing, _label, _math, labels, render  # noqa: F401

__all__ = ["block_chain", "labels", "render"]

#: Size of a block [schemdraw units].
BLOCK_WIDTH, BLOCK_HEIGHT = 3.0, 2.6
#: Font size of a block's transfer function [pt]; fractions need more than the labels.
BLOCK_FONTSIZE = 20


def block_chain(items):
    """Draw signals and blocks left to right inside an open drawing.

    Parameters
    ----------
    items : list of str
        Alternating signal and block labels, starting and ending with a
        signal: ``[input, block, signal, block, ..., output]``; each label
        is mathtext, e.g. ``"$u$"`` or ``r"$\\frac{K}{\\tau s + 1}$"``.

    Returns
    -------
    list of schemdraw.elements.Element
        The blocks, in order.

    Raises
    ------
    ValueError
        If `items` does not alternate signal, block, ..., signal.
    """
    import schemdraw.dsp as dsp

    if len(items) < 3 or len(items) % 2 == 0:
        raise ValueError(f"items must be signal, block, ..., signal (an odd number, at "
                         f"least 3); got {len(items)}: {items!r}")
    blocks = []
    for k, text in enumerate(items):
        if k % 2 == 0:
            arrow = dsp.Arrow().right(3.0)
            arrow.label(text, loc="top")
        else:
            blocks.append(dsp.Box(w=BLOCK_WIDTH, h=BLOCK_HEIGHT).anchor("W").drop("E").label(
                text, loc="center", fontsize=BLOCK_FONTSIZE))
    return blocks

