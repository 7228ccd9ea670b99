"""The alt text of a notebook figure, from the figure itself.

A figure made by the ``ee3002`` package carries its alt text inside its SVG,
as the root element's ``<title>`` (:class:`ee3002.plots.SVGFigure`; the text
of a plot is computed from its curves, :func:`ee3002.alt.describe`).  myst-nb
writes the SVG to a file and renders an ``<img>`` whose ``alt`` comes only
from the cell's ``mystnb.image.alt`` metadata, so this transform reads the
``<title>`` back and sets it as the image's ``alt`` wherever the cell gives
none: the alt text is the computation's, and cannot go stale.  An ``alt`` in
the cell metadata still wins (the hand-written descriptions of the sketches).
"""

from __future__ import annotations

import re
from html import unescape
from pathlib import Path

from docutils import nodes
from sphinx.transforms import SphinxTransform
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: The root <svg ...> element followed by its <title>.
_TITLE = re.compile(r"<svg\b[^>]*>\s*<title>(.*?)</title>", re.S)


def svg_title(path):
    """The ``<title>`` of an SVG file's root element, or ``None``.

    Parameters
    ----------
    path : pathlib.Path

    Returns
    -------
    str or None
    """
    try:
        head = path.read_text(encoding="utf-8", errors="replace")[:200_000]
    except OSError:
        return None
    match = _TITLE.search(head)
    return unescape(match.group(1)).strip() if match else None


class AltFromSVGTitle(SphinxTransform):
    """Set an SVG image's missing ``alt`` from the SVG's own ``<title>``."""

    # after myst-nb has built the output nodes, before Sphinx collects images
    default_priority = 500

    def apply(self, **kwargs):
        srcdir = Path(self.app.srcdir)
        docdir = Path(self.env.doc2path(self.env.docname)).parent
        for node in self.document.findall(nodes.image):
            uri = node.get("uri", "")
            if node.get("alt") or not uri.endswith(".svg") or "://" in uri:
                continue
            path = srcdir / uri[1:] if uri.startswith("/") else docdir / uri
            title = svg_title(path)
            if title:
                node["alt"] = title


def setup(app):
    app.add_transform(AltFromSVGTitle)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
