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
    return getattr(module, model.name)(model)
