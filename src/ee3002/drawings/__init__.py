"""Pictures of the lecture's systems, drawn by code and labelled with the
model's own symbols: mechanical sketches (:mod:`.mechanical`, matplotlib)
and circuit schematics (:mod:`.circuits`, schemdraw).
"""

from __future__ import annotations

import importlib

__all__ = ["sketch"]

#: Which module draws which model.
_MODULE = {
    "cruise_control": "mechanical",
    "quarter_car": "mechanical",
    "pendulum": "mechanical",
    "satellite": "mechanical",
    "disk_drive": "mechanical",
    "gear_motor": "mechanical",
    "bridged_tee": "circuits",
    "opamp_summer": "circuits",
    "opamp_integrator": "circuits",
    "dc_motor": "circuits",
}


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
    if model.name not in _MODULE:
        raise ValueError(f"no sketch of model {model.name!r}; sketches exist for: "
                         + ", ".join(_MODULE))
    module = importlib.import_module(f"ee3002.drawings.{_MODULE[model.name]}")
    return getattr(module, model.name)(model)
