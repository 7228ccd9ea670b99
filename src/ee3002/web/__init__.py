"""In-page (static HTML, no kernel) step-response explorer.

:func:`explorer_spec` describes a model's sliders and numerics as a
JSON-serialisable dict; :func:`explorer_html` wraps it with the
dependency-free JavaScript runtime (``explorer.js``) into a self-contained
HTML fragment for a notebook cell's ``text/html`` output or a plain page.
"""

from ee3002.web.spec import explorer_spec
from ee3002.web.fragment import explorer_html

__all__ = ["explorer_spec", "explorer_html"]
