"""Pictures of the lecture's systems, drawn by code and labelled with the
model's own symbols: mechanical sketches (:mod:`.mechanical`, matplotlib),
circuit schematics (:mod:`.circuits`, schemdraw) and block diagrams
(:mod:`.blocks`, schemdraw).  Which module draws which model is the
catalog's ``drawing`` column (:data:`ee3002.catalog.CATALOG`).
"""

from __future__ import annotations

import importlib

__all__ = ["sketch"]


def _module_of(name):
    """The drawings module that draws model `name`, from the catalog."""
    from ee3002.catalog import CATALOG

    return {e.name: e.drawing for e in CATALOG}.get(name)


def sketch(model):
    """A labelled picture of a lecture system.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The model or its name.

    Returns
    -------
    matplotlib.figure.Figure or schemdraw.Drawing
        Displays as an image in a notebook.

    Raises
    ------
    ValueError
        If no picture exists for that name.
    """
    from ee3002.catalog import model as lookup

    if isinstance(model, str):
        model = lookup(model)
    kind = _module_of(model.name)
    if kind is None:
        from ee3002.catalog import NAMES

        raise ValueError(f"no sketch of model {model.name!r}; sketches exist for: "
                         + ", ".join(NAMES))
    module = importlib.import_module(f"ee3002.drawings.{kind}")
    return legible(getattr(module, model.name)(model))


#: Width [CSS px] a figure is shown at on a 360 px phone: the book's output
#: box is 328 px and the image inside it 312 px (measured in Chromium).
PHONE_WIDTH = 312
#: Smallest text on screen [CSS px] at :data:`PHONE_WIDTH`.
MIN_TEXT_PX = 10.0
#: Largest text on screen [CSS px] on a desktop, where the column (672 px
#: for an image at 1280 px) would show a wide drawing at full size.
MAX_TEXT_PX = 14.0


def display_width(fig, width=PHONE_WIDTH, min_px=MIN_TEXT_PX, max_px=MAX_TEXT_PX):
    """The widest a drawing may be shown [CSS px] so that text that is
    `min_px` at `width` (a phone) is at most `max_px` on a desktop.

    One image serves both: text scales with the image, and a phone shows
    it `width` px wide, so a desktop may show it at most
    ``width * max_px / min_px`` (437 px) wide; narrower figures keep
    their own width.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        At 96 dpi.
    width, min_px, max_px : float, optional
        Phone width and the text limits [px].

    Returns
    -------
    float
    """
    return min(fig.get_figwidth() * 96.0, width * max_px / min_px)


def min_font_size(fig, width=PHONE_WIDTH, min_px=MIN_TEXT_PX):
    """The smallest font size [pt] that stays `min_px` tall when `fig` is shown `width` px wide.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        At 96 dpi (1 pt = 96/72 px), scaled down to `width` when wider.
    width : float, optional
        Display width [px]; default :data:`PHONE_WIDTH`.
    min_px : float, optional
        Text height [px]; default :data:`MIN_TEXT_PX`.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        For a non-positive `width` or `min_px`.
    """
    if not (width > 0 and min_px > 0):
        raise ValueError(f"width = {width!r} px and min_px = {min_px!r} px must be > 0")
    natural = fig.get_figwidth() * 96.0
    return min_px * 72.0 / 96.0 * max(1.0, natural / width)


def max_font_size(fig, max_px=MAX_TEXT_PX):
    """The largest font size [pt] that is at most `max_px` tall when `fig`
    is shown at :func:`display_width`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    max_px : float, optional
        Text height [px]; default :data:`MAX_TEXT_PX`.

    Returns
    -------
    float
    """
    natural = fig.get_figwidth() * 96.0
    return max_px * 72.0 / 96.0 * natural / display_width(fig, max_px=max_px)


def legible(fig):
    """Fit every text of a drawing between :func:`min_font_size` and
    :func:`max_font_size` and ask the SVG to be shown at most
    :func:`display_width` wide: the annotations are at least
    :data:`MIN_TEXT_PX` on a 360 px phone and at most :data:`MAX_TEXT_PX`
    at 1280 px.

    Parameters
    ----------
    fig : matplotlib.figure.Figure

    Returns
    -------
    matplotlib.figure.Figure
        The same figure.
    """
    floor, ceiling = min_font_size(fig), max_font_size(fig)
    for text in fig.findobj(lambda o: hasattr(o, "get_fontsize") and hasattr(o, "get_text")):
        if text.get_text().strip():
            text.set_fontsize(min(max(text.get_fontsize(), floor), ceiling))
    fig.display_width = display_width(fig)
    return fig
