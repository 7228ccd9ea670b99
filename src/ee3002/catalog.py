"""The lecture's models by name, in lecture order, and what belongs to each.

:data:`CATALOG` is the one place that lists the examples: every model, the
module that draws it and the notebook that teaches it.  Everything else
that enumerates examples (the drawings' dispatch, the tests' parametrisation,
the checks of the book's lists) is derived from it; ``./dev new-example``
adds a line here.
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass

__all__ = ["models", "model", "entry", "notebooks", "drawn_by", "CATALOG", "Entry",
           "DRAWING_KINDS"]

#: Drawing kind -> the module of :mod:`ee3002.drawings` that holds such drawings.
DRAWING_KINDS = {"mechanical": "mechanical", "circuit": "circuits", "block": "blocks"}


@dataclass(frozen=True)
class Entry:
    """One lecture model in the catalog.

    Attributes
    ----------
    name : str
        The model's name, also its module ``ee3002.examples.<name>`` and the
        name of its drawing function.
    drawing : str
        The module of :mod:`ee3002.drawings` with the function that draws it:
        ``"mechanical"``, ``"circuits"`` or ``"blocks"``.
    notebook : str
        The stem of the notebook that teaches it, ``NN-kebab-name``; several
        models may share one notebook.
    """

    name: str
    drawing: str
    notebook: str


#: Every model, in the order the lecture presents them.
CATALOG = (
    Entry("cruise_control", "mechanical", "01-cruise-control"),
    Entry("quarter_car", "mechanical", "02-quarter-car"),
    Entry("pendulum", "mechanical", "03-pendulum"),
    Entry("satellite", "mechanical", "04-satellite"),
    Entry("disk_drive", "mechanical", "05-disk-drive"),
    Entry("bridged_tee", "circuits", "06-bridged-tee"),
    Entry("opamp_summer", "circuits", "07-opamp-circuits"),
    Entry("opamp_integrator", "circuits", "07-opamp-circuits"),
    Entry("dc_motor", "circuits", "08-dc-motor"),
    Entry("gear_motor", "mechanical", "09-gear-motor"),
    # ./dev new-example adds entries above this line
)

#: Model names in the order the lecture presents them.
NAMES = tuple(e.name for e in CATALOG)


def models():
    """Names of every lecture model, in lecture order.

    Returns
    -------
    tuple of str

    Examples
    --------
    >>> models()[:3]
    ('cruise_control', 'quarter_car', 'pendulum')
    """
    return NAMES


def entry(name):
    """The catalog entry of model `name`.

    Parameters
    ----------
    name : str
        One of :func:`models`.

    Returns
    -------
    Entry

    Raises
    ------
    ValueError
        If `name` is not in the catalog; the message lists the valid names.

    Examples
    --------
    >>> entry("bridged_tee").notebook
    '06-bridged-tee'
    """
    for e in CATALOG:
        if e.name == name:
            return e
    raise ValueError(f"unknown model {name!r}; valid models: " + ", ".join(NAMES))


def notebooks():
    """The example notebooks' stems, in lecture order, each once.

    Returns
    -------
    tuple of str

    Examples
    --------
    >>> notebooks()[6]
    '07-opamp-circuits'
    """
    return tuple(dict.fromkeys(e.notebook for e in CATALOG))


def drawn_by(module):
    """Names of the models drawn by one module of :mod:`ee3002.drawings`.

    Parameters
    ----------
    module : str
        ``"mechanical"``, ``"circuits"`` or ``"blocks"``.

    Returns
    -------
    tuple of str
        In lecture order.

    Examples
    --------
    >>> drawn_by("circuits")
    ('bridged_tee', 'opamp_summer', 'opamp_integrator', 'dc_motor')
    """
    return tuple(e.name for e in CATALOG if e.drawing == module)


@functools.cache
def model(name):
    """The lecture model called `name`.

    Parameters
    ----------
    name : str
        One of :func:`models`.

    Returns
    -------
    ee3002.system.Model
        The same (immutable, cached) object on every call.

    Raises
    ------
    ValueError
        If `name` is not a lecture model; the message lists the valid names.

    Examples
    --------
    >>> model("pendulum").inputs
    ('Tc',)
    """
    if name not in NAMES:
        raise ValueError(f"unknown model {name!r}; valid models: " + ", ".join(NAMES))
    return importlib.import_module(f"ee3002.examples.{name}").build()
