"""Accessibility of the built book in a real browser.

- axe-core (npm, injected from ``node_modules``) on every page, at 1280 px
  in light mode and at 360 px in dark mode: no serious or critical
  violation, whoever's template or content it comes from.
- Keyboard: at 1280 px the first slider of every notebook page is reached
  within 15 key presses from the top of the page (Tab, and Enter on the
  "Skip to the explorer" link), the navigation stays in the tab order, and
  formulas are not Tab stops.
- The animation players (pages 02 and 03) play, pause and step by keyboard.
- Search from file:// and over HTTP: results with summaries, no console
  error, no raw TeX in the summaries.
"""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = ROOT / "_build" / "html"
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
ARTIFACTS = ROOT / "test-artifacts" / "screenshots"

PAGES = sorted(str(p.relative_to(SITE)) for p in SITE.rglob("*.html")
               if not any(part.startswith(("_", ".")) for part in p.relative_to(SITE).parts)
               and p.name != "index.html") if SITE.exists() else []
NOTEBOOK_PAGES = [p for p in PAGES if p.startswith("notebooks/")]
ANIMATION_PAGES = [p for p in NOTEBOOK_PAGES if p.startswith(("notebooks/02-", "notebooks/03-"))]
MAX_PRESSES = 15

AXE_JS = """async () => {
  const result = await axe.run(document, {resultTypes: ['violations']});
  return result.violations.filter(v => v.impact === 'serious' || v.impact === 'critical')
    .map(v => ({id: v.id, impact: v.impact, count: v.nodes.length,
                where: v.nodes.slice(0, 3).map(n => n.target.join(' ') + ': ' +
                                               n.failureSummary.slice(0, 160))}));
}"""


def load(watched, site, page, **context):
    view = watched(site, **context)
    response = view.page.goto(f"{site}/{page}", wait_until="networkidle")
    assert response.ok, f"{page}: HTTP {response.status}"
    # a page is what a reader meets once it has settled: web fonts loaded
    # (they widen formulas, which the page's script then makes focusable)
    # and the theme's colour mode applied
    view.page.evaluate("async () => { await document.fonts.ready; "
                       "await new Promise(r => requestAnimationFrame(() => "
                       "requestAnimationFrame(r))); }")
    view.page.wait_for_timeout(500)
    return view


def axe_violations(page):
    if not AXE.exists():
        pytest.fail(f"{AXE} is missing: run npm ci (./dev setup)")
    page.add_script_tag(path=str(AXE))
    return page.evaluate(AXE_JS)


@pytest.mark.parametrize("page", PAGES)
def test_axe_finds_no_serious_violation(watched, site, screenshot, page):
    desktop = load(watched, site, page)
    found = axe_violations(desktop.page)
    phone = load(watched, site, page, viewport={"width": 360, "height": 760},
                 color_scheme="dark", device_scale_factor=2, is_mobile=True, has_touch=True)
    found_phone = axe_violations(phone.page)
    name = page.replace("/", "-").removesuffix(".html")
    screenshot(phone.page, f"phone-dark-{name}")
    assert found == [], f"{page} at 1280 px: {found}"
    assert found_phone == [], f"{page} at 360 px, dark: {found_phone}"
    assert desktop.console_errors == [] and phone.console_errors == []


FOCUS_JS = """() => {
  const el = document.activeElement;
  return {tag: el.tagName.toLowerCase(), type: el.type || '', text: (el.textContent || '').trim(),
          explorer: !!el.closest('.ee3002-explorer'), nav: !!el.closest('nav.bd-docs-nav')};
}"""


@pytest.mark.parametrize("page", NOTEBOOK_PAGES)
def test_first_slider_within_15_presses(watched, site, page):
    view = load(watched, site, page)
    presses, path = 0, []
    while presses < MAX_PRESSES:
        view.page.keyboard.press("Tab")
        presses += 1
        focus = view.page.evaluate(FOCUS_JS)
        path.append(focus["text"][:30] or focus["tag"])
        if focus["tag"] == "input" and focus["type"] == "range" and focus["explorer"]:
            break
        if focus["tag"] == "a" and focus["text"] == "Skip to the explorer":
            view.page.keyboard.press("Enter")
            presses += 1
    else:
        pytest.fail(f"{page}: no slider after {MAX_PRESSES} presses: {path}")
    assert presses <= MAX_PRESSES


@pytest.mark.parametrize("page", NOTEBOOK_PAGES)
def test_navigation_in_tab_order_and_formulas_out(watched, site, page):
    view = load(watched, site, page)
    state = view.page.evaluate("""() => ({
      formulas: document.querySelectorAll('math').length,
      // a formula that scrolls sideways must be focusable (to scroll it), no other
      focusableFormulas: Array.from(document.querySelectorAll('math, math *'))
        .filter(el => el.tabIndex >= 0 && !(el.scrollWidth > el.clientWidth + 1)).length,
      navLinks: Array.from(document.querySelectorAll('nav.bd-docs-nav a'))
        .filter(a => a.tabIndex >= 0 && a.offsetParent !== null).length,
    })""")
    assert state["formulas"] > 0
    assert state["focusableFormulas"] == 0, f"{page}: formulas in the tab order"
    assert state["navLinks"] >= 10, f"{page}: the book's navigation left the tab order"
    # walking on without the skip links reaches the navigation
    for _ in range(40):
        view.page.keyboard.press("Tab")
        if view.page.evaluate(FOCUS_JS)["nav"]:
            break
    else:
        pytest.fail(f"{page}: Tab never reaches the book's navigation")


@pytest.mark.parametrize("page", ANIMATION_PAGES)
def test_animation_plays_and_steps_by_keyboard(watched, site, page):
    view = load(watched, site, page)
    player = view.page.locator(".ee3002-anim").first
    player.scroll_into_view_if_needed()
    button = player.get_by_role("button", name="Play")
    slider = player.get_by_role("slider", name="time")
    readout = player.locator("output")
    assert readout.text_content().startswith("t = 0.00 s")
    button.focus()
    view.page.keyboard.press("Space")
    view.page.wait_for_timeout(600)
    assert player.get_by_role("button", name="Pause").count() == 1
    view.page.keyboard.press("Space")
    assert player.get_by_role("button", name="Play").count() == 1
    moved = float(readout.text_content().split()[2])
    assert moved > 0.1, f"{page}: the animation did not advance: {readout.text_content()}"
    slider.focus()
    view.page.keyboard.press("End")
    last = float(readout.text_content().split()[2])
    assert last > moved and slider.input_value() == slider.get_attribute("max")
    view.page.keyboard.press("Home")
    assert readout.text_content().startswith("t = 0.00 s")
    assert slider.get_attribute("aria-valuetext").startswith("t = 0.00 s")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    player.screenshot(path=str(ARTIFACTS / ("animation-" + page.replace("/", "-")
                                            .removesuffix(".html") + ".png")))
    assert view.console_errors == []


def search(view, url):
    view.page.goto(url, wait_until="load")
    view.page.wait_for_selector("#search-results li", timeout=20_000)
    view.page.wait_for_function(
        "() => document.querySelectorAll('#search-results li p.context').length > 0",
        timeout=20_000)
    view.page.wait_for_timeout(500)
    return view.page.evaluate("""() => Array.from(
        document.querySelectorAll('#search-results li p.context')).map(p => p.textContent)""")


@pytest.mark.parametrize("where", ["http", "file"])
def test_search_summaries_without_errors_or_tex(watched, site, where):
    base = site if where == "http" else SITE.as_uri()
    view = watched(site if where == "http" else "file://")
    summaries = search(view, f"{base}/search.html?q=pendulum")
    assert len(summaries) >= 3
    assert any("pendulum" in s.lower() for s in summaries)
    for text in summaries:
        assert "\\(" not in text and "\\[" not in text and "\\frac" not in text, text
    assert view.console_errors == [], view.console_errors[:5]
