"""Page weight: bytes Chromium loads to open each page of the built book.

Each page is opened in a fresh browser context (empty cache) from a local
server that does not compress, so the sum of the response bodies is the
uncompressed weight.  Requests to other origins are aborted and counted:
the book must be self-contained.  The explorer's own code is measured on
its own: ``explorer.js`` and the HTML fragment of one explorer.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from common import ROOT, Row, chromium, find_site, same_origin_only, serve, size_text

PAGE_GOAL = 4e6   # bytes: 4 MB
CODE_GOAL = 50e3  # bytes: 50 kB


def _kind(url, content_type):
    path = url.split("?")[0]
    for suffix, kind in ((".js", "JS"), (".css", "CSS"), (".woff2", "fonts"), (".woff", "fonts"),
                         (".ttf", "fonts"), (".png", "images"), (".svg", "images"),
                         (".gif", "images"), (".jpg", "images"), (".html", "HTML")):
        if path.endswith(suffix):
            return kind
    return "HTML" if "html" in (content_type or "") else "other"


def measure_page(browser, base, relative):
    """Bytes of every response to open `relative`: (total, by kind, by URL,
    foreign URLs)."""
    from playwright.sync_api import Error as PlaywrightError

    context = browser.new_context(viewport={"width": 1280, "height": 900})
    foreign, responses = [], []
    same_origin_only(context, base, foreign)
    page = context.new_page()
    page.on("response", lambda response: responses.append(response))
    page.goto(f"{base}/{relative}", wait_until="networkidle")
    page.wait_for_timeout(300)
    sizes = {}
    for response in responses:
        try:
            body = response.body()
        except PlaywrightError:  # redirects and aborted requests have no body
            continue
        sizes[response.url] = len(body)
    context.close()
    kinds = Counter()
    for response in responses:
        if response.url in sizes:
            kinds[_kind(response.url, response.headers.get("content-type"))] += sizes[response.url]
    return sum(sizes.values()), kinds, sizes, foreign


def explorer_code():
    """Sizes of the in-page runtime and of each model's explorer fragment."""
    import ee3002
    from ee3002.web import explorer_html, explorer_spec
    from ee3002.web.fragment import runtime_source

    runtime = len(runtime_source().encode())
    fragments = {}
    curves = {"pendulum": {"linearised": {}, "nonlinear": {"linear": False}},
              "dc_motor": {"with La": {}, "La = 0": {"La": 0.0}}}
    for name in ee3002.models():
        spec = explorer_spec(ee3002.model(name), curves=curves.get(name))
        fragments[name] = len(explorer_html(spec).encode())
    return runtime, fragments


def run(site=None, log=print):
    rows = []
    runtime, fragments = explorer_code()
    js_path = ROOT / "src" / "ee3002" / "web" / "explorer.js"
    rows.append(Row("5", "page weight: explorer runtime `explorer.js`", "—",
                    f"{size_text(js_path.stat().st_size)} ({size_text(runtime)} inlined)",
                    "≤ 50 kB", runtime <= CODE_GOAL))
    largest = max(fragments, key=fragments.get)
    rows.append(Row("5", "page weight: one explorer fragment (runtime + spec)", largest,
                    f"{size_text(fragments[largest])} (largest; smallest "
                    f"{size_text(min(fragments.values()))})", "—", None))
    site = find_site(site)
    if site is None:
        log("weight: no built book (run ./dev build or the book benchmark first)")
        rows.append(Row("5", "page weight: pages", "—", "no built book", "≤ 4 MB", False))
        return rows
    pages = sorted(str(p.relative_to(site)) for p in Path(site).rglob("*.html")
                   if not str(p.relative_to(site)).startswith(("_", ".")))
    log(f"weight: {len(pages)} pages of {site}")
    results = {}
    foreign_all = []
    with serve(site) as base, chromium() as browser:
        for relative in pages:
            total, kinds, sizes, foreign = measure_page(browser, base, relative)
            results[relative] = (total, kinds, sizes)
            foreign_all += foreign
            log(f"  {relative}: {size_text(total)} " + ", ".join(f"{k} {size_text(v)}" for k, v in
                                                          kinds.most_common()))
    for relative in pages:
        if not relative.startswith("notebooks/"):
            continue
        total, kinds, _ = results[relative]
        rows.append(Row("5", "page weight (uncompressed, cold cache)", Path(relative).stem,
                        f"{size_text(total)}: " + ", ".join(f"{k} {size_text(v)}" for k, v in
                                                      kinds.most_common(3)),
                        "≤ 4 MB", total <= PAGE_GOAL))
    heaviest = max(results, key=lambda r: results[r][0])
    total, _, sizes = results[heaviest]
    top = sorted(sizes.items(), key=lambda kv: -kv[1])[:3]
    rows.append(Row("5", f"page weight: largest of all {len(pages)} pages", heaviest,
                    f"{size_text(total)}; heaviest files: " + ", ".join(
                        f"{url.rsplit('/', 1)[-1].split('?')[0]} {size_text(size)}"
                        for url, size in top), "≤ 4 MB", total <= PAGE_GOAL))
    rows.append(Row("5", "requests to other origins (all pages)", "—",
                    str(len(foreign_all)) + (f": {sorted(set(foreign_all))[:3]}"
                                             if foreign_all else ""), "0", not foreign_all))
    return rows
