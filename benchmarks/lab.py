"""JupyterLab: a slider key press to the explorer's updated figure, end to end.

JupyterLab is started over a copy of the notebooks (``tests/browser/lab_server.py``,
the launcher the JupyterLab test uses) and driven by Playwright in headless
Chromium; each notebook in ``NOTEBOOKS`` is opened and run in a real kernel,
then every explorer in it is measured on its first slider: the noUi handle
(ipywidgets 8) is focused and gets real key presses (``ArrowRight``, or
``ArrowLeft`` if the handle sits in the top 15 % of its range).  The latency
is timed in the page with ``performance.now()``: from a capture-phase
``keydown`` listener on ``window`` (the first code to see the event, before
noUiSlider's own handler) to a ``MutationObserver`` on the explorer's
``.widget-image`` seeing its ``src`` change, i.e. the whole round trip: the
slider's state sent over the websocket, ``Explorer.update`` in the kernel
(curves, key numbers, the figure rendered to PNG) and the new PNG back in the
page as a blob URL.  Decoding and painting the image are not included; the
``img``'s ``load`` event after the new ``src`` is reported beside it, and so
is the share of the kernel: ``Explorer.update`` from its first step to the
new PNG set on the ``Image`` widget (sent), timed by wrappers the benchmark
puts on the class in the notebook's kernel; the rest is the websocket, the
server and the front-end.
``PRESSES`` presses are timed per explorer after ``WARMUP``, each one a
separate event: the next press waits for the new figure, the kernel idle and
``PAUSE`` seconds.  Then the key is held: ``HELD_REPEATS`` auto-repeat
``keydown`` events (``repeat`` true) every ``HELD_INTERVAL`` seconds, the
usual desktop auto-repeat rate, without waiting for any figure; reported are
the figures per second while the key is down and, after it is released, how
many figures still arrive and how long after the release the last one
lands.  ipywidgets throttles a model's updates while the kernel is busy
(one message in flight, the latest state kept), so more than two figures
after the release would mean updates pile up.
"""

from __future__ import annotations

import ast
import json
import sys
import tempfile
import time
from pathlib import Path

from common import CHROMIUM, ROOT, Row, chromium, ms, quantile

sys.path.insert(0, str(ROOT / "tests" / "browser"))
try:
    from lab_server import KERNEL_IDLE_JS, lab_server, open_and_run, shutdown_kernel
finally:
    sys.path.pop(0)

GOAL = 100e-3
#: The explorers measured: the step view, two curves of which one nonlinear,
#: the pole-zero and Bode views, two curves and two outputs.
NOTEBOOKS = ("01-cruise-control", "03-pendulum", "05-disk-drive", "06-bridged-tee",
             "08-dc-motor")
PRESSES = 30
WARMUP = 3
PAUSE = 0.3
HELD_REPEATS = 60
HELD_INTERVAL = 1 / 30
#: A press that brings no new figure within this many seconds is counted lost.
TIMEOUT = 15.0
EXPLORER = ".widget-vbox:has(.widget-slider):has(.widget-image)"

_INSTALL = """
([img, handle]) => {
  const old = window.__labbench;
  if (old) {
    window.removeEventListener('keydown', old.onkey, true);
    window.removeEventListener('keyup', old.onup, true);
    old.observer.disconnect();
    old.img.removeEventListener('load', old.onload);
  }
  const b = window.__labbench = {img, keys: [], ups: [], srcs: [], loads: []};
  b.onkey = e => {
    if (e.target === handle) b.keys.push({t: performance.now(), stamp: e.timeStamp,
                                           repeat: e.repeat});
  };
  b.onup = e => { if (e.target === handle) b.ups.push(performance.now()); };
  b.observer = new MutationObserver(records => {
    const t = performance.now();
    for (const r of records) if (r.attributeName === 'src') b.srcs.push(t);
  });
  b.onload = () => b.loads.push(performance.now());
  window.addEventListener('keydown', b.onkey, true);
  window.addEventListener('keyup', b.onup, true);
  b.observer.observe(img, {attributes: true, attributeFilter: ['src']});
  img.addEventListener('load', b.onload);
  const at = n => Number(handle.getAttribute(n));
  return {now: at('aria-valuenow'), min: at('aria-valuemin'), max: at('aria-valuemax')};
}
"""

#: Run in the notebook's kernel: times ``Explorer.update`` from its first step
#: (``responses``) to its last (``_numbers_html``, called just after the new
#: PNG is set on the ``Image`` widget, i.e. sent); prints the times with
#: ``dump``.  Wrapping the class is needed because the sliders observe bound
#: ``update`` methods; the wrappers cost microseconds.
_KERNEL_TIMER = """
import json as _lb_json, time as _lb_time
from ee3002.explorer import Explorer as _lb_Explorer
if not hasattr(_lb_Explorer, "_lb_original"):
    _lb_Explorer._lb_original = (_lb_Explorer.responses, _lb_Explorer._numbers_html)
    _lb_Explorer._lb_times = []
    def _lb_responses(self):
        self._lb_start = _lb_time.perf_counter()
        return _lb_Explorer._lb_original[0](self)
    def _lb_numbers(self):
        if getattr(self, "_lb_start", None) is not None:
            _lb_Explorer._lb_times.append(_lb_time.perf_counter() - self._lb_start)
            self._lb_start = None
        return _lb_Explorer._lb_original[1](self)
    _lb_Explorer.responses, _lb_Explorer._numbers_html = _lb_responses, _lb_numbers
"""
_KERNEL_CLEAR = "_lb_Explorer._lb_times.clear()"
_KERNEL_DUMP = "print(_lb_json.dumps(_lb_Explorer._lb_times))"

_EXECUTE = """
async (code) => {
  const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  const future = kernel.requestExecute({code, silent: false, store_history: false});
  let text = '', error = null;
  future.onIOPub = msg => {
    if (msg.header.msg_type === 'stream') text += msg.content.text;
    if (msg.header.msg_type === 'error') error = msg.content.ename + ': ' + msg.content.evalue;
  };
  await future.done;
  return {text, error};
}
"""

_DATA = "() => { const b = window.__labbench; " \
        "return {keys: b.keys, ups: b.ups, srcs: b.srcs, loads: b.loads}; }"


def _after(times, t0, t1=float("inf")):
    return [t for t in times if t0 < t <= t1]


def _curves(source):
    """How many curves the cell's ``step_explorer(..., curves={...})`` asks for."""
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "step_explorer":
            for kw in node.keywords:
                if kw.arg == "curves" and isinstance(kw.value, ast.Dict):
                    return len(kw.value.keys)
    return 1


def _explorer_cells(name):
    """The sources of the notebook's explorer cells, in order."""
    notebook = json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text(encoding="utf-8"))
    sources = ["".join(cell["source"]) for cell in notebook["cells"]
               if cell["cell_type"] == "code"]
    return [s for s in sources if "step_explorer(" in s and "import" not in s]


def _kernel(page, code):
    """Run `code` in the notebook's kernel; its printed text (or raises)."""
    out = page.evaluate(_EXECUTE, code)
    if out["error"]:
        raise RuntimeError(f"kernel: {out['error']}")
    return out["text"]


def _wait_idle(page):
    page.wait_for_function(KERNEL_IDLE_JS, polling=50, timeout=TIMEOUT * 1e3)


def measure_explorer(page, explorer, log, label):
    """Separate presses and a held key on `explorer`'s first slider."""
    explorer.scroll_into_view_if_needed()
    image = explorer.locator(".widget-image").first
    handle = explorer.locator(".widget-slider .noUi-handle").first
    image.scroll_into_view_if_needed()
    where = page.evaluate(_INSTALL, [image.element_handle(), handle.element_handle()])
    span = (where["max"] - where["min"]) or 1
    key = "ArrowLeft" if (where["now"] - where["min"]) / span > 0.85 else "ArrowRight"
    slider = " ".join((explorer.locator(".widget-slider .widget-label").first.text_content()
                       or "?").split())
    handle.focus()
    _wait_idle(page)
    _kernel(page, _KERNEL_CLEAR)
    lost = 0
    for k in range(WARMUP + PRESSES):
        seen = len(page.evaluate(_DATA)["srcs"])
        page.keyboard.press(key)
        try:
            page.wait_for_function("n => window.__labbench.srcs.length > n", arg=seen,
                                   polling=20, timeout=TIMEOUT * 1e3)
        except Exception:  # noqa: BLE001 (playwright's TimeoutError): a press without a figure
            lost += 1
        _wait_idle(page)
        time.sleep(PAUSE)
    kernel = json.loads(_kernel(page, _KERNEL_DUMP))[WARMUP:]
    data = page.evaluate(_DATA)
    keys = [k["t"] for k in data["keys"]]
    latency, to_load, stamp_delay, extra = [], [], [], 0
    for k, t0 in enumerate(keys):
        t1 = keys[k + 1] if k + 1 < len(keys) else float("inf")
        srcs = _after(data["srcs"], t0, t1)
        if k < WARMUP or not srcs:
            continue
        latency.append((srcs[0] - t0) / 1e3)
        loads = _after(data["loads"], srcs[0], t1)
        if loads:
            to_load.append((loads[0] - t0) / 1e3)
        stamp_delay.append((t0 - data["keys"][k]["stamp"]) / 1e3)
        extra += len(srcs) - 1
    separate = {"latency": latency, "load": to_load, "lost": lost, "extra": extra, "key": key,
                "presses": len(keys) - WARMUP, "input_delay": stamp_delay, "kernel": kernel,
                "slider": slider}
    log(f"lab: {label}: {len(latency)} presses ({key} on {slider}), median {ms(quantile(latency, 0.5))}, "
        f"p90 {ms(quantile(latency, 0.9))}, max {ms(max(latency))}; img load "
        f"{ms(quantile(to_load, 0.5)) if to_load else '—'}; event timeStamp → listener "
        f"{ms(quantile(stamp_delay, 0.5))}; in the kernel (Explorer.update) "
        f"{ms(quantile(kernel, 0.5)) if kernel else '—'}; lost {lost}, extra figures {extra}")
    # Held key: auto-repeat keydowns without waiting for any figure.
    base = len(data["keys"]), len(data["srcs"]), len(data["ups"])
    # On a clock, so that the round trips to the browser do not slow the repeat rate.
    start = time.perf_counter()
    for k in range(HELD_REPEATS + 1):
        time.sleep(max(0.0, start + k * HELD_INTERVAL - time.perf_counter()))
        if k < HELD_REPEATS:
            page.keyboard.down(key)   # after the first, Playwright sends repeat = true
        else:
            page.keyboard.up(key)
    # Until the figures stop: no new src for 2 s and the kernel idle (at most 60 s).
    deadline, last_count, quiet_since = time.monotonic() + 60, -1, time.monotonic()
    while time.monotonic() < deadline:
        count = len(page.evaluate(_DATA)["srcs"])
        if count != last_count:
            last_count, quiet_since = count, time.monotonic()
        elif time.monotonic() - quiet_since > 2.0 and page.evaluate(KERNEL_IDLE_JS):
            break
        time.sleep(0.2)
    data = page.evaluate(_DATA)
    keys = [k["t"] for k in data["keys"][base[0]:]]
    srcs = data["srcs"][base[1]:]
    up = data["ups"][base[2]] if len(data["ups"]) > base[2] else keys[-1]
    duration = (keys[-1] - keys[0]) / 1e3
    during = _after(srcs, keys[0], up)
    after = _after(srcs, up)
    held = {"keys": len(keys), "repeats": sum(k["repeat"] for k in data["keys"][base[0]:]),
            "duration": duration, "key_rate": (len(keys) - 1) / duration if duration else 0,
            "figures": len(during) + len(after), "rate": len(during) / duration if duration else 0,
            "after": len(after), "last_lag": ((after[-1] if after else up) - up) / 1e3,
            "first": (during[0] - keys[0]) / 1e3 if during else None}
    log(f"lab: {label}: held {held['keys']} keydowns ({held['repeats']} repeats) over "
        f"{duration:.2f} s ({held['key_rate']:.0f}/s): {held['figures']} figures, "
        f"{held['rate']:.1f}/s while held; {held['after']} after release, the last "
        f"{ms(held['last_lag'])} after it")
    return separate, held


def run(log=print, notebooks=NOTEBOOKS):
    if not CHROMIUM.exists():
        return [Row("8", "JupyterLab key press → updated figure", "—",
                    f"{CHROMIUM} missing", "≤ 100 ms median", False)], []
    results, notes = [], []
    with tempfile.TemporaryDirectory(prefix="ee3002-labbench-") as workdir, \
            lab_server(workdir, [ROOT / "notebooks" / f"{n}.ipynb" for n in notebooks]) as lab, \
            chromium() as browser:
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        for name in notebooks:
            page = context.new_page()
            page.set_default_timeout(120_000)
            start = time.perf_counter()
            state = open_and_run(page, lab, f"{name}.ipynb", timeout=240)
            log(f"lab: {name}: ran in {time.perf_counter() - start:.0f} s")
            if not state or state["errors"] or state["missing"]:
                notes.append(f"lab: {name} did not run: {state}")
                page.close()
                continue
            explorers = page.locator(EXPLORER)
            cells = _explorer_cells(name)
            expected = len(cells)
            page.wait_for_function(f"n => document.querySelectorAll({json.dumps(EXPLORER)})"
                                   ".length >= n", arg=expected)
            _kernel(page, _KERNEL_TIMER)
            for index in range(explorers.count()):
                explorer = explorers.nth(index)
                title = " ".join((explorer.locator(":scope > .widget-html").first
                                  .text_content() or "").split())
                cell = cells[index] if index < len(cells) else ""
                views = "step, poles" + (", Bode" if "bode" in cell else "")
                curves = _curves(cell) if cell else 1
                views += f"; {curves} curves" if curves > 1 else ""
                label = (f"{name}" + (f" #{index + 1}" if explorers.count() > 1 else "")
                         + f": {title.replace(': step response of', ' →')} [{views}]")
                separate, held = measure_explorer(page, explorer, log, label)
                results.append((label, separate, held))
            shutdown_kernel(page)
            page.close()
        context.close()
    rows = []
    for label, s, h in results:
        lat = s["latency"]
        if not lat:
            rows.append(Row("8a", "JupyterLab key press → figure `src` changed", label,
                            "no figure arrived", "≤ 100 ms median", False))
            continue
        median = quantile(lat, 0.5)
        load = ""
        if s["kernel"]:
            load += f"; in the kernel {ms(quantile(s['kernel'], 0.5))}"
        if s["load"]:
            load += f"; `img` loaded at {ms(quantile(s['load'], 0.5))}"
        flaws = [f"{s['lost']} presses without a figure"] if s["lost"] else []
        flaws += [f"{s['extra']} extra figures"] if s["extra"] else []
        rows.append(Row("8a", f"JupyterLab key press → figure `src` changed ({len(lat)} "
                        f"separate presses, {s['key']} on {s['slider']})", label,
                        f"{ms(median)} (p90 {ms(quantile(lat, 0.9))}, max {ms(max(lat))}"
                        f"{load})" + (f"; {', '.join(flaws)}" if flaws else ""),
                        "≤ 100 ms median", median <= GOAL and not s["lost"]))
        piled = h["after"] > 2
        rows.append(Row("8b", f"JupyterLab key held ({h['keys']} keydowns at "
                        f"{h['key_rate']:.0f}/s)", label,
                        f"{h['rate']:.1f} figures/s while held; {h['after']} after release, "
                        f"the last {ms(h['last_lag'])} after it: "
                        + ("updates pile up" if piled else "no pile-up"), "—", None))
    everything = [t for _, s, _ in results for t in s["latency"]]
    if everything:
        worst_label, worst = max(((label, s["latency"]) for label, s, _ in results
                                  if s["latency"]), key=lambda item: quantile(item[1], 0.5))
        rows.append(Row("8a", f"JupyterLab key press, all {len(results)} explorers",
                        "median; worst explorer",
                        f"{ms(quantile(everything, 0.5))} (p90 "
                        f"{ms(quantile(everything, 0.9))}); worst {worst_label} "
                        f"{ms(quantile(worst, 0.5))}", "≤ 100 ms median, worst included",
                        quantile(worst, 0.5) <= GOAL))
    return rows, notes
