"""Nothing wider than its column, and no bare booleans on the page (issue 10, items 2 and 7).

Every page of the built book, in Debian's Chromium:

* at 1280 px no block of the article (display maths, tables, code cells,
  cell outputs, figures) reaches past the article column, and none scrolls
  sideways inside its own box;
* at 360 px (a phone) the page itself never scrolls sideways, and the only
  boxes that may scroll inside themselves are display formulas;
* no visible cell output is a bare ``True``/``False`` or a tuple or list of them.

The explorers are left out: their layout is tested with them
(tests/browser/test_explorer_book.py). Screenshots of every page, light and dark, go to
test-artifacts/screenshots (git-ignored).
"""

from pathlib import Path

import pytest

SITE = Path(__file__).resolve().parents[2] / "_build" / "html"
PAGES = sorted(str(p.relative_to(SITE)) for p in SITE.rglob("*.html")
               if not any(part.startswith(("_", ".")) for part in p.relative_to(SITE).parts)
               and p.name not in ("genindex.html", "search.html")) if SITE.exists() else []

# Blocks of the article and what each is; an element inside an explorer is skipped.
BLOCKS_JS = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  const article = document.querySelector('article.bd-article') || document.querySelector('main');
  const column = article.getBoundingClientRect();
  const selectors = {
    'display maths': 'div.math, mjx-container[display="true"]',
    'table': 'table',
    'code': 'div.cell_input pre, div.highlight pre',
    'output': 'div.cell_output pre, div.cell_output .output',
    'figure': 'figure, div.cell_output img',
  };
  const found = [];
  const seen = new Set();
  for (const [kind, selector] of Object.entries(selectors)) {
    for (const el of article.querySelectorAll(selector)) {
      if (seen.has(el) || el.closest('.ee3002-explorer')) continue;
      seen.add(el);
      if (el.offsetParent === null && getComputedStyle(el).position !== 'fixed') continue;  // hidden
      const box = el.getBoundingClientRect();
      if (box.width === 0) continue;
      const style = getComputedStyle(el);
      const scrolls = el.scrollWidth > el.clientWidth + 1
        && ['auto', 'scroll'].includes(style.overflowX);
      const clipped = el.scrollWidth > el.clientWidth + 1 && style.overflowX === 'hidden';
      found.push({
        kind, scrolls, clipped,
        past: Math.round(box.right - column.right),
        text: (el.textContent || '').trim().replace(/\\s+/g, ' ').slice(0, 70),
      });
    }
  }
  return {found, pageWidth: document.documentElement.scrollWidth,
          viewport: window.innerWidth};
}"""

BOOLEANS_JS = """() => {
  const bare = /^(\\(|\\[)?\\s*(True|False)(\\s*,\\s*(True|False))*\\s*,?\\s*(\\)|\\])?$/;
  return Array.from(document.querySelectorAll('div.cell_output pre, div.cell_output .output'))
    .filter(el => el.offsetParent !== null && !el.closest('.ee3002-explorer'))
    .map(el => el.textContent.trim())
    .filter(text => bare.test(text));
}"""

DARK_JS = """() => { document.documentElement.dataset.theme = 'dark';
                    document.documentElement.dataset.mode = 'dark'; }"""


def open_page(watched, site, page, width):
    view = watched(site)
    view.page.set_viewport_size({"width": width, "height": 900})
    response = view.page.goto(f"{site}/{page}", wait_until="networkidle")
    assert response.ok, f"{page}: HTTP {response.status}"
    return view


def describe(blocks):
    return "\n".join(f"  {b['kind']}: {b['text']!r} (past the column by {b['past']} px, "
                     f"scrolls {b['scrolls']}, clipped {b['clipped']})" for b in blocks)


def measure_and_keep(watched, site, screenshot, page, width):
    """The blocks of `page` at `width` px; screenshots light and dark."""
    view = open_page(watched, site, page, width)
    state = view.page.evaluate(BLOCKS_JS)
    name = page.replace("/", "-").removesuffix(".html")
    screenshot(view.page, f"layout-{width}-light-{name}")
    view.page.evaluate(DARK_JS)
    screenshot(view.page, f"layout-{width}-dark-{name}")
    return state


@pytest.mark.parametrize("page", PAGES)
def test_nothing_is_wider_than_its_column_at_1280_px(watched, site, screenshot, page):
    state = measure_and_keep(watched, site, screenshot, page, 1280)
    wide = [b for b in state["found"] if b["past"] > 1 or b["scrolls"] or b["clipped"]]
    assert not wide, f"{page} at 1280 px, blocks wider than the column:\n{describe(wide)}"


@pytest.mark.parametrize("page", PAGES)
def test_the_page_never_scrolls_sideways_at_360_px(watched, site, screenshot, page):
    state = measure_and_keep(watched, site, screenshot, page, 360)
    assert state["pageWidth"] <= state["viewport"] + 1, (
        f"{page} at 360 px: the page scrolls sideways ({state['pageWidth']} px)")
    wide = [b for b in state["found"] if b["kind"] in ("figure",) and b["past"] > 1]
    assert not wide, f"{page} at 360 px, figures wider than the column:\n{describe(wide)}"


@pytest.mark.parametrize("page", PAGES)
def test_only_display_formulas_scroll_at_360_px(watched, site, page):
    view = open_page(watched, site, page, 360)
    state = view.page.evaluate(BLOCKS_JS)
    wide = [b for b in state["found"] if b["kind"] != "display maths"
            and (b["past"] > 1 or b["scrolls"] or b["clipped"])]
    assert not wide, f"{page} at 360 px, blocks other than formulas scroll:\n{describe(wide)}"


@pytest.mark.parametrize("page", [p for p in PAGES if p.startswith("notebooks/")])
def test_no_bare_boolean_output_is_visible(watched, site, page):
    view = open_page(watched, site, page, 1280)
    bare = view.page.evaluate(BOOLEANS_JS)
    assert bare == [], f"{page} shows bare booleans: {bare}"
