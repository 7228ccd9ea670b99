"""Sphinx tweaks for the ee3002 course book: lighter, faster, accessible pages.

- Thebe (live code through a Binder kernel) is switched off in _config.yml,
  yet sphinx-thebe still adds its scripts, twice: the duplicate declaration
  is a console error on every page and the script names a CDN.  With
  ``launch_buttons.thebe: false`` this drops them; the in-page explorers
  need no kernel.
- pydata-sphinx-theme logs an error when no colour mode is configured; the
  book follows the reader's system setting ("auto").
- The theme loads Font Awesome twice: its stylesheet already carries Font
  Awesome's CSS and ``@font-face`` rules, and every page also loads
  ``_static/scripts/fontawesome.js`` (1.4 MB), which only swaps the same
  icons for inline SVG.  The theme writes that script tag from a template
  macro, so it is removed from the written pages when the build finishes.
- myst-nb embeds the executed notebook's ipywidgets state as a JSON script
  in each page; the book loads no widget JavaScript, so it is removed too.
- Maths is typeset when the build finishes, as native MathML (MathML
  Core, which Chromium, Firefox and Safari lay out themselves), by Temml in
  node (``typeset_math.js``, npm's ``temml``), with the OpenType MATH font
  STIX Two Math (npm's ``@fontsource/stix-two-math``) served from
  ``_static/ee3002-math``.  No page loads a maths script; formulas are not
  Tab stops; screen readers read the MathML itself.  Until this, MathJax's
  CHTML output plus its assistive MathML held every formula twice (5-6k
  elements on a notebook page), and laying those boxes out took much of a
  phone's main thread (Lighthouse, see ``typeset_math.js``).
- Script files in <head> load with ``defer`` (not the small
  ``documentation_options.js`` that inline scripts use).
- Every page gets a ``<meta name="description">`` (its first paragraph);
  notebook pages get a "Skip to the explorer" link after the theme's "Skip
  to main content"; labels whose accessible name differed from their
  visible text (the code-cell toggles) lose the stray ``aria-label``; the
  primary sidebar, which holds the logo, becomes a labelled landmark;
  display formulas wider than the page become focusable, so that a
  keyboard can scroll them (``_static/ee3002-book.js``), and only those.
- Search summaries: Sphinx's search page fetches every result page to cut
  a summary, which the browser forbids from file:// (one CORS error per
  result), and the text it cuts held raw TeX.  The build writes the
  pages' plain text (maths as its MathML text) to
  ``_static/ee3002-search-text.js``; on the search page only, fetches of
  the book's own pages are answered from it.
"""

from __future__ import annotations

import html as htmllib
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pydata_sphinx_theme
from sphinx.errors import ExtensionError

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
TYPESETTER = HERE / "typeset_math.js"
#: The maths font: STIX Two Math (npm's @fontsource/stix-two-math, the whole
#: font with its MATH table), cut when the build finishes to the characters
#: the book's formulas use (fontTools, see _subset_font).
FONT = "_static/ee3002-math/STIXTwoMath.woff"
FONT_SOURCE = ROOT / "node_modules" / "@fontsource" / "stix-two-math" / "files" / \
    "stix-two-math-latin-400-normal.woff"
SEARCH_TEXT = "_static/ee3002-search-text.js"

_FONTAWESOME_JS = re.compile(
    r'[ \t]*<script[^>]*\bsrc="[^"]*_static/scripts/fontawesome\.js[^"]*"[^>]*></script>\n?')
_WIDGET_STATE = re.compile(
    r'[ \t]*<script type="application/vnd\.jupyter\.widget-state\+json">.*?</script>\n?',
    re.DOTALL)
_MATHJAX_JS = re.compile(
    r'[ \t]*<script[^>]*\bsrc="[^"]*mathjax/tex-chtml\.js[^"]*"[^>]*></script>\n?')
_MATHJAX_CONFIG = re.compile(r'[ \t]*<script>window\.MathJax = .*?</script>\n?', re.DOTALL)
_MATH = re.compile(r'(<(span|div) class="[^"]*\bmath notranslate nohighlight\b[^"]*"[^>]*>)'
                   r'(.*?)(</\2>)', re.DOTALL)
_DELIMITED = re.compile(r'\\\((.*?)\\\)|\\\[(.*?)\\\]', re.DOTALL)
_TOGGLE_LABEL = re.compile(r'<summary aria-label="Toggle hidden content">')
_SIDEBAR = re.compile(r'<div id="pst-primary-sidebar" class="bd-sidebar-primary bd-sidebar">')
_SKIP = re.compile(r'(<div id="pst-skip-link" class="skip-link d-print-none">.*?</div>)')
_EXPLORER = re.compile(r'<div id="([^"]+)" class="ee3002-explorer"')


def _is_thebe(asset):
    name = getattr(asset, "filename", None) or ""
    body = (getattr(asset, "attributes", None) or {}).get("body", "") or ""
    return "thebe" in str(name) or "THEBE_JS_URL" in body


def _plain(latex):
    """TeX reduced to readable text, for a meta description."""
    text = re.sub(r"\\(frac|dfrac)\{([^{}]*)\}\{([^{}]*)\}", r"\2/\3", latex)
    text = re.sub(r"\\(theta|omega|zeta|alpha|beta|tau|pi|Omega|Theta)",
                  lambda m: {"theta": "θ", "omega": "ω", "zeta": "ζ", "alpha": "α",
                             "beta": "β", "tau": "τ", "pi": "π", "Omega": "Ω",
                             "Theta": "Θ"}[m.group(1)], text)
    text = re.sub(r"\\[a-zA-Z]+|[{}$^_\\]", "", text)
    return " ".join(text.split())


def description(doctree, fallback):
    """The first paragraph of a page as a meta description (at most 160
    characters, maths as plain text)."""
    from docutils import nodes

    if doctree is not None:
        for paragraph in doctree.findall(nodes.paragraph):
            parts = []
            for node in paragraph.findall(lambda n: isinstance(n, (nodes.Text, nodes.math))):
                if isinstance(node, nodes.math):
                    parts.append(_plain(node.astext()))
                elif not any(isinstance(p, nodes.math) for p in _ancestors(node)):
                    parts.append(str(node))
            text = " ".join("".join(parts).split())
            if len(text) >= 50:
                break
        else:
            text = ""
        if text:
            fallback = text
    if len(fallback) > 160:
        fallback = fallback[:157].rsplit(" ", 1)[0].rstrip(",;:") + "…"
    return fallback


def _ancestors(node):
    parent = node.parent
    while parent is not None:
        yield parent
        parent = parent.parent


def _page_context(app, pagename, templatename, context, doctree):
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    title = app.config.html_title or app.config.project
    text = description(doctree, f"{title}: an interactive course book with in-page "
                       "slider explorers of every lecture model.")
    context["metatags"] = (context.get("metatags") or "") + \
        f'\n<meta name="description" content="{htmllib.escape(text)}" />'
    if pagename != "search":   # its searchtools.js runs at once and needs doctools.js
        _defer_scripts(context)
    if app.config.html_theme_options.get("launch_buttons", {}).get("thebe"):
        return
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [asset for asset in context[key] if not _is_thebe(asset)]


#: Scripts that inline scripts of the page refer to as they run
#: (``DOCUMENTATION_OPTIONS.pagename = ...``): loaded in order, not deferred.
_KEEP_BLOCKING = ("documentation_options.js",)


def _defer_scripts(context):
    """Sphinx's and the extensions' script files load with ``defer``: they
    all wait for the document anyway (copy buttons, toggles, tabs,
    highlighting), and in <head> without it each blocked the first paint
    (Lighthouse: about 170 ms each on a phone).  The page's list gets new
    asset objects: the builder shares the originals between pages."""
    from sphinx.builders.html._assets import _JavaScript

    scripts = []
    for asset in context.get("script_files", []):
        name = str(getattr(asset, "filename", "") or "")
        attributes = dict(getattr(asset, "attributes", None) or {})
        if name and not name.endswith(_KEEP_BLOCKING) and "async" not in attributes \
                and "defer" not in attributes \
                and attributes.get("type") in (None, "text/javascript"):
            asset = _JavaScript(asset.filename, priority=getattr(asset, "priority", 500),
                                **attributes, defer="defer")
        scripts.append(asset)
    context["script_files"] = scripts


def _math_items(text):
    """(tex, display) of every formula of a page, in document order."""
    items = []
    for match in _MATH.finditer(text):
        display = match.group(2) == "div"
        inner = match.group(3)
        if "<math" in inner:        # typeset by an earlier build
            continue
        found = list(_DELIMITED.finditer(inner))
        if found:
            items += [(htmllib.unescape(m.group(1) if m.group(1) is not None else m.group(2)),
                       m.group(2) is not None) for m in found]
        elif inner.strip():
            items.append((htmllib.unescape(inner.strip()), display))
    return items


def _typeset_pages(texts, outdir):
    """Typeset every page's formulas in one node process: {page: (html
    list, css)}."""
    pages = {}
    for page, text in texts.items():
        items = _math_items(text)
        if items:
            font_url = os.path.relpath(outdir / FONT, page.parent).replace(os.sep, "/")
            pages[str(page)] = {"fontURL": font_url, "items": items}
    if not pages:
        return {}
    node = shutil.which("node")
    if node is None:
        raise ExtensionError("ee3002_book: node is needed to typeset the maths (Temml)")
    done = subprocess.run([node, str(TYPESETTER)], input=json.dumps({"pages": pages}),
                          capture_output=True, text=True, cwd=ROOT)
    if done.returncode != 0:
        raise ExtensionError(f"ee3002_book: typesetting the maths failed:\n{done.stderr[-3000:]}")
    result = json.loads(done.stdout)["pages"]
    return {Path(page): (value["html"], value["css"]) for page, value in result.items()}


def _substitute_math(text, typeset):
    rendered, css = typeset
    chunks = iter(rendered)

    def element(match):
        opening, _, inner, closing = match.groups()
        if "<math" in inner:
            pass
        elif _DELIMITED.search(inner):
            inner = _DELIMITED.sub(lambda m: next(chunks), inner)
        elif inner.strip():
            inner = next(chunks)
        return opening + inner + closing

    text = _MATH.sub(element, text)
    return text.replace("</head>", f'<style id="ee3002-math-styles">{css}</style>\n</head>', 1)


def _accessible(text):
    text = _TOGGLE_LABEL.sub("<summary>", text)
    text = _SIDEBAR.sub('<div id="pst-primary-sidebar" class="bd-sidebar-primary bd-sidebar" '
                        'role="complementary" aria-label="Book contents">', text)
    explorer = _EXPLORER.search(text)
    if explorer and "ee3002-skip-explorer" not in text:
        text = _SKIP.sub(lambda m: m.group(1) + '\n  <div class="skip-link ee3002-skip-explorer '
                         f'd-print-none"><a href="#{explorer.group(1)}">Skip to the explorer'
                         '</a></div>', text, count=1)
    return text


class _SearchText:
    """Plain text of a page's main content, its sections kept (with ids) so
    that Sphinx's summaries can still find an anchor's section."""

    def __init__(self, text):
        from bs4 import BeautifulSoup

        soup = BeautifulSoup(text, "html.parser")
        self.main = soup.find(attrs={"role": "main"})
        if self.main is not None:
            for junk in self.main.select("script, style, .headerlink, nav, footer, "
                                         "button, .ee3002-explorer, .ee3002-anim svg"):
                junk.decompose()

    def html(self):
        if self.main is None:
            return ""
        return '<div role="main">' + " ".join(self._emit(self.main).split()) + "</div>"

    def _emit(self, tag):
        from bs4 import NavigableString, Tag

        out = []
        for child in tag.children:
            if isinstance(child, Tag):
                if child.name == "section" and child.get("id"):
                    out.append(f'<section id="{htmllib.escape(child["id"])}">'
                               + self._emit(child) + " </section>")
                else:
                    out.append(self._emit(child) + (" " if child.name in ("p", "div", "li",
                               "h1", "h2", "h3", "td", "th", "dd", "dt", "pre") else ""))
            elif isinstance(child, NavigableString) and type(child) is NavigableString:
                out.append(htmllib.escape(str(child)))
        return "".join(out)


_SEARCH_JS = """// Search summaries from the book's own text (written by ee3002_book):
// Sphinx's search page fetches every result page, which file:// forbids.
(function () {
  var pages = %s;
  var root = document.documentElement.dataset.content_root || "";
  var fetchPage = window.fetch;
  window.fetch = function (url, options) {
    var name = typeof url === "string" && url.indexOf(root) === 0 ? url.slice(root.length) : null;
    if (name !== null && Object.prototype.hasOwnProperty.call(pages, name))
      return Promise.resolve(new Response(pages[name], {headers: {"Content-Type": "text/html"}}));
    return fetchPage.apply(this, arguments);
  };
})();
"""


def _finish(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    outdir = Path(app.outdir)
    pages = sorted(p for p in outdir.rglob("*.html")
                   if not any(part.startswith("_") for part in p.relative_to(outdir).parts))
    texts = {page: page.read_text(encoding="utf-8") for page in pages}
    _lean_theme_script(outdir)
    typeset = _typeset_pages(texts, outdir)
    leans = {}
    for page, text in texts.items():
        lean = _WIDGET_STATE.sub("", _FONTAWESOME_JS.sub("", text))
        lean = _MATHJAX_CONFIG.sub("", _MATHJAX_JS.sub("", lean))
        if page in typeset:
            lean = _substitute_math(lean, typeset[page])
        leans[page] = _accessible(lean)
    # every page's formulas, also those typeset by an earlier build
    version = _subset_font(outdir, leans.values())
    _subset_icons(outdir, [*leans.values(), *(p.read_text(encoding="utf-8") for p in
                                               outdir.rglob("*.html") if p not in leans)])
    search = {}
    for page, text in texts.items():
        lean = _font_link(leans[page], page, outdir, version)
        if lean != text:
            page.write_text(lean, encoding="utf-8")
        if page.name not in ("search.html", "genindex.html"):
            search[page.relative_to(outdir).as_posix()] = _SearchText(lean).html()
    (outdir / SEARCH_TEXT).write_text(
        _SEARCH_JS % json.dumps(search, ensure_ascii=False, separators=(",", ":")),
        encoding="utf-8")


_MATH_ELEMENT = re.compile(r"<math\b.*?</math>", re.DOTALL)
_TAG = re.compile(r"<[^>]*>")
_FONT_URL = re.compile(r"url\('[^']*ee3002-math/STIXTwoMath[^']*'\)")
#: Characters the browser draws from the maths font that a formula's text
#: may not hold: a single-letter <mi> is drawn in the font's mathematical
#: italic (MathML Core's text-transform: math-auto), Latin and Greek, and
#: a square root's sign.
_FONT_ALWAYS = (set(range(0x20, 0x7F)) | set(range(0x1D434, 0x1D468)) | {0x210E, 0x1D6A4, 0x1D6A5}
                | set(range(0x1D6E2, 0x1D71C)) | {0x221A})


def _subset_font(outdir, texts):
    """Write the maths font cut to the characters of the book's formulas
    (and _FONT_ALWAYS), its MATH table kept (stretchy fences, radicals and
    accents keep their size variants); returns a digest of it for its URL,
    or None when no page has a formula.  Measured: the whole STIX Two Math is
    403 KB (woff2), which took about 2 s of a phone's simulated 4G, and its
    late arrival re-laid out the formulas on screen (Lighthouse CLS 0.09 on
    the quarter-car page); cut, it is about 33 kB (CLS 0.00).  WOFF
    (zlib), not WOFF2: fontTools writes WOFF2 only with brotli installed."""
    import hashlib

    from fontTools import subset
    from fontTools.ttLib import TTFont

    chars = set()
    for text in texts:
        for formula in _MATH_ELEMENT.finditer(text):
            chars |= set(htmllib.unescape(_TAG.sub("", formula.group(0))))
    if not chars:
        return None
    if not FONT_SOURCE.is_file():
        raise ExtensionError(f"ee3002_book: {FONT_SOURCE} is missing: run ./dev setup (npm ci)")
    options = subset.Options()
    options.flavor = "woff"
    options.layout_features = ["*"]
    options.notdef_outline = True
    font = TTFont(FONT_SOURCE)
    cutter = subset.Subsetter(options)
    cutter.populate(unicodes={ord(c) for c in chars} | _FONT_ALWAYS)
    cutter.subset(font)
    if "MATH" not in font:
        raise ExtensionError("ee3002_book: the maths font lost its MATH table when cut")
    target = outdir / FONT
    target.parent.mkdir(parents=True, exist_ok=True)
    font.flavor = "woff"
    font.save(target)
    return hashlib.sha1(target.read_bytes()).hexdigest()[:8]


#: The theme's icon fonts (Font Awesome 6), as the theme ships them.
ICON_SOURCE = Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / \
    "static" / "vendor" / "fontawesome" / "webfonts"
ICON_FONTS = ("fa-solid-900.woff2", "fa-regular-400.woff2", "fa-brands-400.woff2")
_ICON_CLASS = re.compile(r"\bfa-[a-z0-9-]+")
_ICON_RULE = re.compile(r'((?:\.fa-[a-z0-9-]+:(?:before|after),?)+)\{content:"\\([0-9a-f]+)"\}')


def _subset_icons(outdir, texts):
    """Cut the theme's icon fonts, in place in the site, to the icons its
    pages use (a class ``fa-NAME`` whose rule in the theme's stylesheet
    gives the glyph).  Measured: the solid font alone is 156 kB (woff2),
    requested as soon as the navbar's icons are laid out, before the first
    paint, and on Lighthouse's simulated slow 4G it moved the first paint
    of most notebook pages from 2.0 to 3.0 s; the book uses about 25
    icons.  From the theme's own files each build (Sphinx copies them over
    the cut ones again)."""
    from fontTools import subset
    from fontTools.ttLib import TTFont

    css = outdir / "_static" / "styles" / "pydata-sphinx-theme.css"
    if not css.is_file():
        return
    used = set()
    for text in texts:
        used |= set(_ICON_CLASS.findall(text))
    codepoints = set()
    for rule in _ICON_RULE.finditer(css.read_text(encoding="utf-8")):
        names = {name.split(":")[0][1:] for name in rule.group(1).split(",")}
        if names & used:
            codepoints.add(int(rule.group(2), 16))
    if not codepoints:
        raise ExtensionError("ee3002_book: no icon of the theme's stylesheet found on the "
                             "pages: has pydata-sphinx-theme changed its Font Awesome?")
    for name in ICON_FONTS:
        target = outdir / "_static" / "vendor" / "fontawesome" / "webfonts" / name
        if not (ICON_SOURCE / name).is_file() or not target.is_file():
            continue
        options = subset.Options()
        options.flavor = "woff2"
        options.notdef_outline = True
        font = TTFont(ICON_SOURCE / name)
        cutter = subset.Subsetter(options)
        cutter.populate(unicodes=codepoints & set(font.getBestCmap()))
        cutter.subset(font)
        font.flavor = "woff2"
        font.save(target)


def _font_link(text, page, outdir, version):
    """A page with formulas names the maths font of this build (a digest in
    its URL: a cached older cut may lack a character).  Not preloaded:
    measured, a preload (written by a script, since Chromium refuses a font
    preload from file://) moved Lighthouse's simulated first paint from 2.0
    to 2.9 s; cut to about 33 kB the font arrives right after the
    stylesheets anyway (CLS 0.00-0.01)."""
    if version is None or not _FONT_URL.search(text):
        return text
    url = os.path.relpath(outdir / FONT, page.parent).replace(os.sep, "/") + f"?v={version}"
    return _FONT_URL.sub(f"url('{url}')", text)


#: pydata-sphinx-theme's tab stops for scrolling code and outputs
#: (``addTabStopsToScrollableElements``), as its minified script has it: on
#: load it reads each block's width and writes its tabIndex in turn, so that
#: every read lays the page out again.  Lighthouse's trace of the notebook
#: pages (mobile, 4x CPU slowdown): 250-390 ms in one task, style and layout.
_THEME_TAB_STOPS = re.compile(
    r'const e=\(\)=>\{document\.querySelectorAll\((\["pre",[^\]]*\]\.join\(", "\))\)'
    r'\.forEach\(e=>\{e\.tabIndex=e\.scrollWidth>e\.clientWidth\|\|e\.scrollHeight>e\.clientHeight\?0:-1\}\)\}'
    r',t=_\(e,300\);(.*?),e\(\)\}')
#: The same done with every read before any write and only changed values
#: written, the first time when the page is idle (the keyboard needs these
#: tab stops only once the reader starts to use it).
_THEME_TAB_STOPS_LEAN = (
    'const e=()=>{{const s=Array.from(document.querySelectorAll({selector})),'
    'v=s.map(e=>e.scrollWidth>e.clientWidth||e.scrollHeight>e.clientHeight?0:-1);'
    's.forEach((e,i)=>{{if(e.tabIndex!==v[i])e.tabIndex=v[i]}})}},t=_(e,300);{rest},'
    '(window.requestIdleCallback||setTimeout)(e,{{timeout:2000}})}}')


def _lean_theme_script(outdir):
    """Rewrite the theme's tab-stop function in the copied script (see
    _THEME_TAB_STOPS); a theme whose script no longer matches fails the
    build, so that the change is looked at."""
    script = outdir / "_static" / "scripts" / "pydata-sphinx-theme.js"
    if not script.is_file():
        return
    text = script.read_text(encoding="utf-8")
    if "requestIdleCallback||setTimeout)(e,{timeout:2000})" in text:
        return
    lean, count = _THEME_TAB_STOPS.subn(
        lambda m: _THEME_TAB_STOPS_LEAN.format(selector=m.group(1), rest=m.group(2)), text)
    if count != 1:
        raise ExtensionError("ee3002_book: pydata-sphinx-theme.js changed: its tab-stop "
                             "function (addTabStopsToScrollableElements) was not found")
    script.write_text(lean, encoding="utf-8")


def _version():
    """A digest of this extension's own files: a new one rewrites every page
    (Sphinx rewrites pages when an "html" config value changes, and else
    only those whose sources changed)."""
    import hashlib

    digest = hashlib.sha1()
    for path in sorted([Path(__file__), TYPESETTER, *HERE.parent.joinpath("_templates").rglob("*"),
                        HERE.parent / "_static" / "ee3002-book.js",
                        HERE.parent / "_static" / "ee3002-book.css"]):
        if path.is_file():
            digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def setup(app):
    app.add_config_value("ee3002_book_version", _version(), "html")
    # focusable display formulas only where they scroll (axe's
    # scrollable-region-focusable), see the script
    app.add_js_file("ee3002-book.js", loading_method="defer")
    # dark-mode figures and phone-width code and tables, see the stylesheet
    app.add_css_file("ee3002-book.css")
    app.connect("html-page-context", _page_context, priority=900)
    app.connect("build-finished", _finish)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
