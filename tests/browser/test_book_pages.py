"""The built course book in a real browser: offline, error-free, sliders live.

Every page is opened with every request to another origin blocked and
counted; the explorers on the notebook pages are driven with the keyboard
and with input events.
"""

import json

import pytest

import ee3002
from pathlib import Path

SITE = Path(__file__).resolve().parents[2] / "_build" / "html"

PAGES = sorted(str(p.relative_to(SITE)) for p in SITE.rglob("*.html")
               if not any(part.startswith(("_", ".")) for part in p.relative_to(SITE).parts)
               ) if SITE.exists() else []

LOADED_JS = """async () => {
  await document.fonts.ready;
  const images = Array.from(document.images);
  return {
    // maths is MathML typeset at build time (book/_ext/typeset_math.js)
    math: document.querySelectorAll('.math, span.math, div.math').length,
    typeset: document.querySelectorAll('.math > math').length,
    raw: Array.from(document.querySelectorAll('.math')).filter(m => !m.querySelector('math'))
      .map(m => m.textContent.slice(0, 60)),
    mathErrors: document.querySelectorAll('merror, .temml-error, mjx-container').length,
    // the site's own maths font, served and loaded
    mathFont: Array.from(document.fonts).filter(f => f.family.includes('STIX2')).map(f => f.status),
    images: images.length,
    broken: images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 80)),
    // the theme's icons: the glyph each one's ::before asks for
    icons: Array.from(document.querySelectorAll('[class*="fa-"]'))
      .map(el => getComputedStyle(el, '::before').content)
      .filter(c => c && c !== 'none' && c !== 'normal').map(c => c.replace(/"/g, '').codePointAt(0)),
    explorers: document.querySelectorAll('.ee3002-explorer').length,
    unmounted: document.querySelectorAll('.ee3002-explorer:not(:has(input[type=range]))').length,
  };
}"""


def open_page(watched, site, page):
    view = watched(site)
    response = view.page.goto(f"{site}/{page}", wait_until="networkidle")
    assert response.ok, f"{page}: HTTP {response.status}"
    return view


@pytest.mark.parametrize("page", PAGES)
def test_page_is_offline_error_free_typeset_and_complete(watched, site, screenshot, page):
    view = open_page(watched, site, page)
    state = view.page.evaluate(LOADED_JS)
    screenshot(view.page, "book-" + page.replace("/", "-").removesuffix(".html"))
    assert view.foreign == [], f"{page} asked other origins: {view.foreign[:5]}"
    assert view.failed == [], f"{page}: failed requests {view.failed[:5]}"
    assert view.console_errors == [], f"{page}: console errors {view.console_errors[:5]}"
    assert state["broken"] == [], f"{page}: images not loaded {state['broken']}"
    if state["math"]:
        assert state["raw"] == [], f"{page}: math not typeset {state['raw'][:3]}"
        assert state["typeset"] >= state["math"], f"{page}: math not typeset {state}"
        assert state["mathFont"] == ["loaded"], f"{page}: the maths font {state['mathFont']}"
    assert state["mathErrors"] == 0, f"{page}: maths errors (or left-over MathJax)"
    assert state["unmounted"] == 0, f"{page}: an explorer did not mount"
    # the build cuts the icon fonts to the icons the pages use (ee3002_book's
    # _subset_icons): every icon the browser shows must still have its glyph
    lost = {hex(c) for c in state["icons"] if c >= 0xE000 and c not in icon_glyphs()}
    assert state["icons"] and not lost, f"{page}: icons without a glyph {lost}"


def icon_glyphs():
    """Codepoints of the icon fonts as the site serves them."""
    from fontTools.ttLib import TTFont

    fonts = sorted((SITE / "_static" / "vendor" / "fontawesome" / "webfonts").glob("*.woff2"))
    assert fonts, "the site serves no icon font"
    return set().union(*((TTFont(f).getBestCmap() or {}) for f in fonts))


def test_maths_font_holds_every_character_of_the_formulas():
    """The build cuts STIX Two Math to the book's characters (ee3002_book's
    _subset_font): every character of every page's formulas must be in the
    cut, and its MATH table (stretchy fences, radicals, accents) kept."""
    import html
    import re

    from fontTools.ttLib import TTFont

    font_file = SITE / "_static" / "ee3002-math" / "STIXTwoMath.woff"
    assert font_file.is_file(), "the build wrote no maths font"
    font = TTFont(font_file)
    assert "MATH" in font
    cmap = font.getBestCmap()
    formulas, missing = 0, {}
    for page in PAGES:
        for formula in re.finditer(r"<math\b.*?</math>", (SITE / page).read_text(encoding="utf-8"),
                                   re.DOTALL):
            formulas += 1
            text = html.unescape(re.sub(r"<[^>]*>", "", formula.group(0)))
            for char in text:
                if not char.isspace() and ord(char) not in cmap:
                    missing.setdefault(char, page)
    assert formulas > 500, f"only {formulas} formulas in the built pages"
    assert missing == {}, f"characters missing from the maths font: {missing}"
    # a single-letter <mi> is drawn in mathematical italic (MathML Core)
    assert ord("\N{MATHEMATICAL ITALIC SMALL X}") in cmap
    assert ord("\N{MATHEMATICAL ITALIC SMALL THETA}") in cmap


EXPLORER_PAGES = [p for p in PAGES if p.startswith("notebooks/")]

STATE_JS = """(el) => ({
  // the first plot's pixels: curves, and the axes' ticks (autoscaling can
  // keep a curve's pixels while its numbers change, as for t^2/(2I))
  curves: el.querySelector('canvas').toDataURL(),
  numbers: (el.querySelector('[aria-live]') || {}).textContent,
  readouts: Array.from(el.querySelectorAll('output')).map(o => o.textContent),
})"""


def parameters_that_matter(spec):
    """Slider names that change the plotted outputs: every input's step size
    that reaches a shown output, and the parameters of those paths whose
    step starts non-zero."""
    model = ee3002.model(spec["model"])
    steps = {s["name"]: s["default"] for s in spec["sliders"] if s["kind"] == "step"}
    if not all(curve["linear"] for curve in spec["curves"]):
        return set(model.parameters) | set(steps)
    names = set()
    for output in (o["name"] for o in spec["outputs"]):
        for name, default in steps.items():
            g = model.transfer_function(output, name)
            if g != 0:
                names.add(name)
                if default != 0:
                    names |= {n for n, p in model.parameters.items()
                              if p.symbol in g.free_symbols}
    return names


@pytest.mark.parametrize("page", EXPLORER_PAGES)
def test_every_slider_moves_the_curve_and_reset_restores(watched, site, screenshot, page):
    view = open_page(watched, site, page)
    explorers = view.page.locator(".ee3002-explorer")
    assert explorers.count() >= 1, f"{page} has no explorer"
    for k in range(explorers.count()):
        explorer = explorers.nth(k)
        spec = json.loads(view.page.locator(
            f"script[type='application/json']#{explorer.get_attribute('id')}-spec").text_content())
        names = [s["name"] for s in spec["sliders"]]
        matters = parameters_that_matter(spec)
        sliders = explorer.locator("input[type=range]")
        assert [sliders.nth(i).get_attribute("data-parameter")
                for i in range(sliders.count())] == names
        initial = explorer.evaluate(STATE_JS)
        for i, name in enumerate(names):
            slider = sliders.nth(i)
            if slider.is_hidden():   # Ke, while tied to Kt
                continue
            # from the defaults: after other sliders' extremes a response can
            # already sit on a rail (the integrator at the smallest R C)
            explorer.get_by_role("button", name="Reset").click()
            before = explorer.evaluate(STATE_JS)
            at_end = slider.input_value() == "1000"
            # Keyboard: focus the native range input and press End.
            slider.focus()
            view.page.keyboard.press("End")
            after_key = explorer.evaluate(STATE_JS)
            assert slider.input_value() == "1000", f"{page} {name}: End did nothing"
            assert after_key["readouts"][i] != before["readouts"][i] or at_end
            # Input event: set the lowest position programmatically.
            slider.evaluate("(el) => { el.value = '0'; "
                            "el.dispatchEvent(new Event('input', {bubbles: true})); }")
            after_input = explorer.evaluate(STATE_JS)
            if name in matters:
                changed = [(a["curves"], a["numbers"]) != (b["curves"], b["numbers"])
                           for a, b in ((after_key, before), (after_input, after_key))]
                assert changed[0] or at_end, f"{page} {name}: End did not redraw"
                assert changed[1], f"{page} {name}: input event did not redraw"
        explorer.get_by_role("button", name="Reset").click()
        restored = explorer.evaluate(STATE_JS)
        assert restored == initial, f"{page}: Reset did not restore the defaults"
    screenshot(view.page, "explorer-" + page.replace("/", "-").removesuffix(".html"))
    assert view.foreign == [] and view.console_errors == []
