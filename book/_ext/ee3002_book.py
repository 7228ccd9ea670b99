"""Sphinx tweaks for the ee3002 course book.

- Thebe (live code through a Binder kernel) is switched off in _config.yml,
  yet sphinx-thebe still adds its scripts, twice: the duplicate declaration
  is a console error on every page and the script names a CDN.  With
  ``launch_buttons.thebe: false`` this drops them; the in-page explorers
  need no kernel.
- pydata-sphinx-theme logs an error when no colour mode is configured; the
  book follows the reader's system setting ("auto").
"""

from __future__ import annotations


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


def setup(app):
    app.connect("html-page-context", _page_context, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
