"""The lecture's models by name, in lecture order."""

from __future__ import annotations

import functools
import importlib

__all__ = ["models", "model"]

#: Model names in the order the lecture presents them.
NAMES = (
    "cruise_control",
    "quarter_car",
    "pendulum",
    "satellite",
    "disk_drive",
    "bridged_tee",
    "opamp_summer",
    "opamp_integrator",
    "dc_motor",
    "gear_motor",
)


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
