"""In-page explorer update in the static book, in headless Chromium.

Every explorer on every notebook page of the built book gets ``MOVES``
slider moves (after a warm-up), cycling through its range inputs with
positions spread over each range.  One move is timed in the page with
``performance.now()``: from setting the input's value and dispatching its
``input`` event to the end of a forced style and layout of the page.
``explorer.js`` redraws synchronously in its ``input`` handler (it does not
defer to ``requestAnimationFrame``), so that interval holds the whole
update: the curves computed, every plot's canvas drawn again (axes, ticks,
curves, pole-zero marks), the key numbers updated and laid out.  The
rasterising of the canvases' drawing and painting the page are not
included (they happen in the frame after it).

Dragging is measured apart: one ``input`` event a frame (from a
``requestAnimationFrame`` callback) for ``FRAMES`` frames per explorer, the
explorer scrolled into view; a frame is missed when its interval from the
one before is over 25 ms (60 fps gives 16.7 ms), painting included.
"""

from __future__ import annotations

import re

from common import (
    Row,
    chromium,
    find_site,
    ms,
    notebook_pages,
    quantile,
    same_origin_only,
    serve,
)

GOAL = 2e-3
MOVES = 200
WARMUP = 20
FRAMES = 120
MISSED = 25e-3

_MOVE_SCRIPT = """
async ({index, moves, warmup}) => {
  const el = document.querySelectorAll('div.ee3002-explorer')[index];
  const inputs = el.querySelectorAll('input[type=range]');
  const times = [];
  for (let k = 0; k < warmup + moves; k++) {
    const input = inputs[k % inputs.length];
    const fraction = (0.15 + 0.6180339887 * Math.floor(k / inputs.length) + 0.37 * k) % 1;
    let position = Math.round(fraction * Number(input.max));
    if (String(position) === input.value) position = (position + 500) % (Number(input.max) + 1);
    const start = performance.now();
    input.value = String(position);
    input.dispatchEvent(new Event('input', {bubbles: true}));
    el.getBoundingClientRect();
    void document.body.offsetHeight;  // forced style and layout
    const end = performance.now();
    if (k >= warmup) times.push(end - start);
    // Let the page render a frame now and then, as a dragging reader would.
    if (k % 10 === 9) await new Promise(resolve => requestAnimationFrame(resolve));
  }
  return times;
}
"""


_DRAG_SCRIPT = """
async ({index, frames}) => {
  const el = document.querySelectorAll('div.ee3002-explorer')[index];
  el.scrollIntoView();
  const input = el.querySelector('input[type=range]');
  const stamps = [];
  for (let k = 0; k <= frames; k++) {
    stamps.push(await new Promise(resolve => requestAnimationFrame(resolve)));
    input.value = String(Math.round(500 + 400 * Math.sin(k / 9)));
    input.dispatchEvent(new Event('input', {bubbles: true}));
  }
  return stamps.slice(1).map((t, k) => t - stamps[k]);
}
"""


def run(site=None, log=print, moves=MOVES):
    site = find_site(site)
    if site is None:
        log("inpage: no built book (run ./dev build or the book benchmark first)")
        return [Row("2", "in-page explorer update", "—", "no built book", "≤ 2 ms", False)], []
    rows, notes, per_explorer, frames = [], [], [], []
    log(f"inpage: {site}")
    with serve(site) as base, chromium() as browser:
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        foreign, errors = [], []
        same_origin_only(context, base, foreign)
        for path in notebook_pages(site):
            page = context.new_page()
            page.on("pageerror", lambda exc: errors.append(str(exc)))
            page.goto(f"{base}/notebooks/{path.name}", wait_until="load")
            page.wait_for_function("Array.from(document.querySelectorAll('div.ee3002-explorer'))"
                                   ".every(e => e.querySelector('canvas'))")
            ids = page.eval_on_selector_all("div.ee3002-explorer", "els => els.map(e => e.id)")
            specs = page.eval_on_selector_all(
                "div.ee3002-explorer",
                "els => els.map(e => JSON.parse(document.getElementById("
                "e.id + '-spec')?.textContent || 'null'))")
            for index, element_id in enumerate(ids):
                spec = specs[index] or {}
                model = spec.get("model") or re.sub(r"^ee3002-|-[0-9a-f]{12}.*$", "", element_id)
                output = ", ".join(o["name"] for o in spec.get("outputs") or []) or "?"
                views = [v for v in spec.get("views") or [] if v != "step"]
                output += f" [+ {', '.join(views)}]" if views else ""
                curves = len(spec.get("curves") or [None])
                times = [t / 1e3 for t in page.evaluate(
                    _MOVE_SCRIPT, {"index": index, "moves": moves, "warmup": WARMUP})]
                per_explorer.append((f"{model} → {output}" + (f" ({curves} curves)"
                                                             if curves > 1 else ""), times))
                frames.append((per_explorer[-1][0], [t / 1e3 for t in page.evaluate(
                    _DRAG_SCRIPT, {"index": index, "frames": FRAMES})]))
                log(f"inpage: {path.stem} #{index} {model} → {output}: median "
                    f"{ms(quantile(times, 0.5))}, p90 {ms(quantile(times, 0.9))}, "
                    f"max {ms(max(times))}")
            page.close()
        context.close()
    for label, times in per_explorer:
        median = quantile(times, 0.5)
        rows.append(Row("2", f"in-page update: `input` event → redrawn ({moves} moves)", label,
                        f"{ms(median)} (p90 {ms(quantile(times, 0.9))}, max {ms(max(times))})",
                        "≤ 2 ms", median <= GOAL))
    everything = [t for _, times in per_explorer for t in times]
    worst_label, worst = max(per_explorer, key=lambda item: quantile(item[1], 0.5))
    rows.append(Row("2", f"in-page update, all {len(per_explorer)} explorers", "median; worst "
                    "model", f"{ms(quantile(everything, 0.5))}; worst {worst_label} "
                    f"{ms(quantile(worst, 0.5))}", "≤ 2 ms, worst model included",
                    quantile(worst, 0.5) <= GOAL))
    intervals = [t for _, times in frames for t in times]
    missed = [(sum(t > MISSED for t in times), label) for label, times in frames]
    total = sum(n for n, _ in missed)
    most, most_label = max(missed, key=lambda item: item[0])
    rows.append(Row("2", f"in-page drag: one `input` a frame ({FRAMES} frames an explorer)",
                    "frames over 25 ms; median frame", f"{total} of {len(intervals)}; most: "
                    f"{most_label} {most}; median {ms(quantile(intervals, 0.5))}",
                    "60 fps: ≤ 5 % missed", total <= 0.05 * len(intervals)))
    if foreign or errors:
        notes.append(f"in-page: {len(foreign)} requests to other origins, page errors: "
                     f"{errors[:3]}")
    return rows, notes
