"""One BLAS thread for the small matrices of the lecture models.

The models' matrices are at most 8 x 8; OpenBLAS (numpy's and scipy's) runs
even these on all its threads, and on a shared machine its threads wait for
each other: ``scipy.linalg.expm`` of a 3 x 3 matrix, 400 calls on the 2-core
machine at a load average of 7, took a median of 18 µs but a p90 of 384 µs
and at worst 35 ms with OpenBLAS's 2 threads; held to one thread through
threadpoolctl, 36 µs, 44 µs and 0.2 ms (the limit itself costs about 18 µs
a call).  A JupyterHub puts many students' kernels on one machine, so the
explorer's updates and :meth:`ee3002.system.Model.step` run single-threaded
(:func:`single_threaded`); the rest of a user's numpy is left alone.
"""

from __future__ import annotations

import functools
import threading

__all__ = ["single_threaded"]

_controller = None
_held = threading.local()  # inside a held limit: the outermost call alone sets it


def _one_thread():
    global _controller
    if _controller is None:
        import scipy.linalg  # noqa: F401  (load scipy's OpenBLAS before looking)
        from threadpoolctl import ThreadpoolController

        _controller = ThreadpoolController()
    return _controller.limit(limits=1, user_api="blas")


def single_threaded(function):
    """Decorator: run `function` with the BLAS libraries held to one thread.

    Examples
    --------
    >>> @single_threaded
    ... def trace(a):
    ...     return float(a.trace())
    >>> import numpy as np
    >>> trace(np.eye(3))
    3.0
    """
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        if getattr(_held, "on", False):  # the explorer's evaluate calling Model.step
            return function(*args, **kwargs)
        _held.on = True
        try:
            with _one_thread():
                return function(*args, **kwargs)
        finally:
            _held.on = False

    return wrapper
