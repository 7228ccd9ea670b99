"""A self-contained HTML fragment: container, spec, runtime and mount script."""

from __future__ import annotations

import functools
import html
import json
import uuid
from pathlib import Path

__all__ = ["explorer_html", "runtime_source"]

_HERE = Path(__file__).parent


@functools.cache
def runtime_source():
    """The JavaScript runtime, ``explorer.js``, as text.

    Returns
    -------
    str
        Plain ES2017 source; defines ``window.ee3002Explorer`` in a page
        and ``module.exports`` under node.  Whole-line comments and
        indentation are left out (the page needs neither; the file keeps
        them for its readers).
    """
    source = _compact((_HERE / "explorer.js").read_text(encoding="utf-8"))
    if "</script" in source.lower() or "<!--" in source:
        raise ValueError("explorer.js must not contain '</script' or '<!--'")
    return source


def _compact(source):
    """`source` without whole-line comments, indentation or blank lines.

    Only lines that are comments from their first character are dropped
    (``//`` lines, and ``/* ... */`` blocks whose every line starts with
    ``/*``, ``*`` or ``*/``), so code and strings are untouched.
    """
    lines = []
    for line in source.splitlines():
        text = line.strip()
        if not text or text.startswith(("//", "/*", "* ", "*/")) or text == "*":
            continue
        lines.append(text)
    return "\n".join(lines) + "\n"


def _json_for_script(data):
    # Escape <, > and & so no "</script>" or "<!--" can appear inside the tag.
    text = json.dumps(data, ensure_ascii=False, allow_nan=False)
    return text.replace("&", "\\u0026").replace("<", "\\u003c").replace(">", "\\u003e")


def explorer_html(spec):
    """Self-contained HTML fragment showing the explorer of `spec`.

    Parameters
    ----------
    spec : dict
        From :func:`ee3002.web.explorer_spec`.

    Returns
    -------
    str
        A ``<div class="ee3002-explorer">`` with a unique id (and a text
        fallback for pages without JavaScript), the spec as
        ``<script type="application/json">``, the runtime inline (defined
        once per page: ``if (!window.ee3002Explorer) {...}``) and a script
        mounting this container.  Works as a notebook cell's ``text/html``
        output in a Sphinx (jupyter-book) page and in a plain HTML file;
        needs no network.
    """
    uid = f"ee3002-{spec['model']}-{uuid.uuid4().hex[:12]}"
    fallback = html.escape(f"{spec['title']}: interactive step-response explorer "
                           "(needs JavaScript).")
    mount = (f"(function () {{ var el = document.getElementById({json.dumps(uid)}); "
             f"var spec = JSON.parse(document.getElementById({json.dumps(uid + '-spec')})"
             ".textContent); window.ee3002Explorer.mount(el, spec); })();")
    return (
        f'<div id="{uid}" class="ee3002-explorer"><p>{fallback}</p></div>\n'
        f'<script type="application/json" id="{uid}-spec">{_json_for_script(spec)}</script>\n'
        f"<script>\nif (!window.ee3002Explorer) {{\n{runtime_source()}\n}}\n</script>\n"
        f"<script>{mount}</script>\n"
    )
