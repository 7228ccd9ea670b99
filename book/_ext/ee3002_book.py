"""Sphinx tweaks for the ee3002 course book.

- Thebe (live code through a Binder kernel) is switched off in _config.yml,
  yet sphinx-thebe still adds its scripts, twice: the duplicate declaration
  is a console error on every page and the script names a CDN.  With
  ``launch_buttons.thebe: false`` this drops them; the in-page explorers
  need no kernel.
- pydata-sphinx-theme logs an error when no colour mode is configured; the
  book follows the reader's system setting ("auto").
- The theme loads Font Awesome twice: its stylesheet already carries Font
  Awesome's CSS and ``@font-face`` rules (webfonts under
  ``_static/vendor/fontawesome/webfonts``), and every page also loads
  ``_static/scripts/fontawesome.js`` (1.4 MB, a third of a page's weight),
  which only swaps the same icons for inline SVG.  The theme writes that
  script tag from a template macro, not through ``script_files``, so it is
  removed from the written pages when the build finishes; the icons are
  drawn by the webfonts (about 0.2 MB, fetched only when an icon shows).
- myst-nb embeds the executed notebook's ipywidgets state (every widget,
  including the kernel explorer's PNG) as a JSON script in each page.  The
  book shows the in-page explorers instead and loads no widget JavaScript,
  so nothing reads that state: it is removed from the written pages too.
"""

from __future__ import annotations

import re
from pathlib import Path

_FONTAWESOME_JS = re.compile(
    r'[ \t]*<script[^>]*\bsrc="[^"]*_static/scripts/fontawesome\.js[^"]*"[^>]*></script>\n?')
_WIDGET_STATE = re.compile(
    r'[ \t]*<script type="application/vnd\.jupyter\.widget-state\+json">.*?</script>\n?',
    re.DOTALL)


def _is_thebe(asset):
    name = getattr(asset, "filename", None) or ""
    body = (getattr(asset, "attributes", None) or {}).get("body", "") or ""
    return "thebe" in str(name) or "THEBE_JS_URL" in body


def _page_context(app, pagename, templatename, context, doctree):
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    if app.config.html_theme_options.get("launch_buttons", {}).get("thebe"):
        return
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [asset for asset in context[key] if not _is_thebe(asset)]


def _drop_fontawesome_js(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    for page in Path(app.outdir).rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        lean = _WIDGET_STATE.sub("", _FONTAWESOME_JS.sub("", text))
        if lean != text:
            page.write_text(lean, encoding="utf-8")


def setup(app):
    app.connect("html-page-context", _page_context, priority=900)
    app.connect("build-finished", _drop_fontawesome_js)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
