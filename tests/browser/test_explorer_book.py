"""The explorers of the built book as a student meets them: the page's key
numbers equal python's, at defaults and after moving sliders; the phone
layout at 360 px; dark mode; and every "try this" prompt of the pages,
checked in the browser."""

import json
import math
from pathlib import Path

import pytest

import ee3002
from ee3002.explorer import evaluate

SITE = Path(__file__).resolve().parents[2] / "_build" / "html"
EXPLORER_PAGES = sorted(p.name for p in (SITE / "notebooks").glob("*.html")) \
    if (SITE / "notebooks").exists() else []
DESCRIPTION_KEYS = ("model", "title", "outputs", "inputs", "plots", "sliders", "curves",
                    "views", "rails", "tie", "stop", "t_final", "model_t_final", "n_points")

#: The page's state of every explorer: spec, slider values, tie, key numbers.
READ_JS = """() => Array.from(document.querySelectorAll('div.ee3002-explorer')).map(el => {
  const spec = JSON.parse(document.getElementById(el.id + '-spec').textContent);
  const values = {};
  el.querySelectorAll('input[type=range]').forEach(i => { values[i.dataset.parameter] = Number(i.dataset.value); });
  const tie = el.querySelector('input[data-tie]');
  const keys = Array.from(el.querySelectorAll('[data-key]')).map(d => [d.dataset.curve, d.dataset.output, d.dataset.key, d.dataset.value]);
  return {id: el.id, model: el.dataset.explorer, output: el.dataset.output, spec, values, tied: tie ? tie.checked : true, keys};
})"""

#: Move sliders of explorer `index` to values (SI), as input events.
SET_JS = """([index, values]) => {
  const el = document.querySelectorAll('div.ee3002-explorer')[index];
  const spec = JSON.parse(document.getElementById(el.id + '-spec').textContent);
  for (const [name, value] of Object.entries(values)) {
    if (name === 'tied') { const t = el.querySelector('input[data-tie]'); t.checked = value; t.dispatchEvent(new Event('change')); continue; }
    const s = spec.sliders.find(x => x.name === name), input = el.querySelector(`input[data-parameter="${name}"]`);
    input.value = String(window.ee3002Explorer.toPosition(s, value));
    input.dispatchEvent(new Event('input', {bubbles: true}));
  }
}"""


def parse(key, text):
    if text == "":
        return None
    if key == "behaviour":
        return text
    if key in ("settled", "saturated"):
        return text == "true"
    if key in ("poles", "zeros"):
        return [complex(*p) for p in json.loads(text)]
    return float(text)


def page_numbers(state):
    """``{(curve, output): {key: value}}`` from the data-key elements."""
    numbers = {}
    for curve, output, key, text in state["keys"]:
        numbers.setdefault((curve, output), {})[key] = parse(key, text)
    return numbers


def python_numbers(state):
    spec = state["spec"]
    description = {k: spec[k] for k in DESCRIPTION_KEYS}
    model = ee3002.model(spec["model"])
    result = evaluate(model, description, {**state["values"], "tied": state["tied"]})
    return result, {(c["label"], o["name"]): result["numbers"][ci][oi]
                    for ci, c in enumerate(spec["curves"]) for oi, o in enumerate(spec["outputs"])}


def assert_equal_numbers(state):
    result, py = python_numbers(state)
    js = page_numbers(state)
    assert list(js) == list(py), state["id"]
    dt = result["t_final"] / (len(result["time"]) - 1)
    for where, numbers in py.items():
        for key, value in numbers.items():
            other = js[where][key]
            what = (state["model"], where, key, value, other)
            if key in ("poles", "zeros"):
                assert len(value) == len(other), what
                scale = max([1.0] + [abs(p) for p in value])
                for p in value:
                    assert min(abs(p - q) for q in other) <= 3e-8 * scale, what
            elif value is None or isinstance(value, (bool, str)):
                assert other == value, what
            elif key.endswith("time"):
                assert abs(other - value) <= 1.0001 * dt, what
            else:
                assert math.isclose(other, value, rel_tol=1e-6, abs_tol=1e-9 * abs(value) + 1e-12), what


def open_page(watched, site, name, **kwargs):
    view = watched(site, **kwargs)
    response = view.page.goto(f"{site}/notebooks/{name}", wait_until="load")
    assert response.ok
    view.page.wait_for_function("document.querySelectorAll('div.ee3002-explorer [data-key]').length > 0")
    return view


@pytest.mark.parametrize("name", EXPLORER_PAGES)
def test_page_key_numbers_equal_pythons(watched, site, name):
    view = open_page(watched, site, name)
    page = view.page
    states = page.evaluate(READ_JS)
    assert states, f"{name}: no explorer"
    for index, state in enumerate(states):
        spec = state["spec"]
        assert state["model"] == spec["model"] and state["output"] == spec["outputs"][0]["name"]
        first = state["keys"][0]
        assert (first[0], first[1]) == (spec["curves"][0]["label"], spec["outputs"][0]["name"])
        assert_equal_numbers(state)
        # off defaults: each slider to a quarter and to the far end of its range
        for k, s in enumerate(spec["sliders"]):
            if state["tied"] and spec["tie"] and s["name"] == spec["tie"][1]:
                continue
            low, high = s["min"], s["max"]
            value = (low * (high / low) ** 0.25 if s["scale"] == "log"
                     else low + 0.25 * (high - low) if s["scale"] == "linear" else high * 1e-3)
            page.evaluate(SET_JS, [index, {s["name"]: value}])
            if k % 2:
                assert_equal_numbers(page.evaluate(READ_JS)[index])
        assert_equal_numbers(page.evaluate(READ_JS)[index])
    assert view.console_errors == [] and view.foreign == []


#: Geometry at a phone's width: what sticks out of the explorer, the
#: narrowest slider against the explorer's content width, the smallest plot
#: text on screen.
PHONE_JS = """() => Array.from(document.querySelectorAll('div.ee3002-explorer')).map(el => {
  const box = el.getBoundingClientRect(), out = [];
  for (const node of el.querySelectorAll('label, output, button, input, li, svg, canvas, p, data')) {
    if (node.hidden || node.closest('[hidden]')) continue;
    const r = node.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    if (r.left < box.left - 0.5 || r.right > box.right + 0.5) out.push(node.tagName + ':' + node.textContent.slice(0, 30));
  }
  const inner = el.querySelector('.ee-controls').getBoundingClientRect().width;
  const sliders = Array.from(el.querySelectorAll('input[type=range]')).filter(i => !i.hidden).map(i => i.getBoundingClientRect().width);
  let smallest = Infinity;
  // a plot's text is data-font-size drawing units (at least) on a canvas
  // data-width units wide
  for (const c of el.querySelectorAll('canvas')) {
    smallest = Math.min(smallest, c.dataset.fontSize * c.getBoundingClientRect().width / c.dataset.width);
  }
  return {id: el.id, outside: out, inner, narrowest: Math.min(...sliders), smallest,
          width: box.width, page: document.documentElement.clientWidth};
})"""


@pytest.mark.parametrize("name", EXPLORER_PAGES)
def test_phone_layout_at_360px(watched, site, screenshot, name):
    view = open_page(watched, site, name, viewport={"width": 360, "height": 780})
    for state in view.page.evaluate(PHONE_JS):
        assert state["outside"] == [], (name, state)
        assert state["narrowest"] >= 0.95 * state["inner"], (name, state)
        assert state["smallest"] >= 10.0, (name, state)
        assert state["width"] <= state["page"], (name, state)
    screenshot(view.page, "explorer-360-" + name.removesuffix(".html"))


def _luminance(rgb):
    parts = [float(v) for v in rgb[rgb.index("(") + 1:rgb.index(")")].split(",")[:3]]
    return sum(w * v / 255 for w, v in zip((0.2126, 0.7152, 0.0722), parts))


@pytest.mark.parametrize("name", EXPLORER_PAGES[:3])
def test_dark_mode_follows_the_theme(watched, site, screenshot, name):
    view = open_page(watched, site, name, color_scheme="dark")
    page = view.page
    # the theme switched to light and back: the plots' canvases are drawn again
    page.evaluate("document.documentElement.dataset.theme = 'light'")
    light = page.evaluate(COLOURS_JS)
    assert all(_luminance(c["ink"]) < 0.4 for c in light), (name, light)
    page.evaluate("document.documentElement.dataset.theme = 'dark'")
    colours = page.evaluate(COLOURS_JS)
    for c in colours:
        assert _luminance(c["bg"]) < 0.25 and _luminance(c["pbg"]) < 0.25, (name, c)
        assert _luminance(c["text"]) > 0.6, (name, c)
        assert c["count"] > 500 and _luminance(c["ink"]) > 0.6, (name, c)
    screenshot(page, "explorer-dark-" + name.removesuffix(".html"))


#: Colours of each explorer: its background and its output cell's, its text
#: and the plots' ink.
COLOURS_JS = """() => Array.from(document.querySelectorAll('div.ee3002-explorer')).map(el => {
      let node = el, bg = 'rgba(0, 0, 0, 0)';
      while (node && (bg === 'rgba(0, 0, 0, 0)' || bg === 'transparent')) { bg = getComputedStyle(node).backgroundColor; node = node.parentElement; }
      const parent = el.closest('.cell_output, .output') || el.parentElement;
      let pbg = 'rgba(0, 0, 0, 0)', p = parent;
      while (p && (pbg === 'rgba(0, 0, 0, 0)' || pbg === 'transparent')) { pbg = getComputedStyle(p).backgroundColor; p = p.parentElement; }
      // the plots' ink: the mean colour of their opaque greyish pixels (the
      // frames and the text; the curves are coloured, the grid faint)
      let sum = [0, 0, 0], count = 0;
      for (const c of el.querySelectorAll('canvas')) {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        for (let i = 0; i < d.length; i += 4) {
          if (d[i + 3] > 200 && Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) < 24) {
            sum = sum.map((v, k) => v + d[i + k]); count++;
          }
        }
      }
      return {bg, pbg, text: getComputedStyle(el).color, ink: `rgb(${sum.map(v => v / count).join(', ')})`, count};
    })"""


# ------------------------------------------------------- the pages' prompts
def first(numbers, curve=None, output=None):
    for (c, o), n in numbers.items():
        if (curve is None or c == curve) and (output is None or o == output):
            return n
    raise KeyError((curve, output))


def complex_poles(n):
    return [p for p in n["poles"] if p.imag > 0]


#: (page, model, first output, prompt, [moves], check(before, after, spec)):
#: each move is {slider: value in SI}; before/after are the page's numbers.
def close(a, b):
    """Equal within what a slider position (1/1000 of its range) allows."""
    return math.isclose(a, b, rel_tol=5e-3)


PROMPTS = [
    ("01-cruise-control.html", "cruise_control", "v",
     "doubling m: the curve stretches in time but ends at the same speed",
     [{"m": 2000.0}],
     lambda b, a: close(first(a)["steady_state"], first(b)["steady_state"])
     and first(a)["settled"] and abs(first(a)["rise_time"] - 2 * first(b)["rise_time"])
     <= first(a)["t_final"] / 500),
    ("01-cruise-control.html", "cruise_control", "v",
     "the friction b changes both the time constant and the final speed",
     [{"b": 100.0}],
     lambda b, a: first(a)["steady_state"] < first(b)["steady_state"]
     and first(a)["rise_time"] < first(b)["rise_time"]),
    ("02-quarter-car.html", "quarter_car", "y",
     "b -> 0: both modes lose their damping and the body oscillates for ever",
     [{"b": 0.0}], lambda b, a: first(a)["behaviour"] == "oscillates"
     and first(a)["steady_state"] is None),
    ("02-quarter-car.html", "quarter_car", "y",
     "a softer spring ks: a slower body bounce",
     [{"ks": 8000.0}],
     lambda b, a: min(abs(p) for p in complex_poles(first(a)))
     < min(abs(p) for p in complex_poles(first(b)))),
    ("02-quarter-car.html", "quarter_car", "y",
     "a heavier wheel m1: slower wheel hop",
     [{"m1": 100.0}],
     lambda b, a: max(abs(p) for p in complex_poles(first(a)))
     < max(abs(p) for p in complex_poles(first(b)))),
    ("02-quarter-car.html", "quarter_car", "y",
     "a very large b: the body overshoot does not keep shrinking",
     [{"b": 5000.0}, {"b": 10000.0}],
     lambda b, a: first(a)["overshoot"] > 30.0),
    ("03-pendulum.html", "pendulum", "theta",
     "torque step from 1 to 4 N·m: the curves separate",
     [{"Tc": 4.0}],
     lambda b, a: abs(first(a, "nonlinear")["peak"] / first(a, "linearised")["peak"] - 1)
     > 3 * abs(first(b, "nonlinear")["peak"] / first(b, "linearised")["peak"] - 1)),
    ("03-pendulum.html", "pendulum", "theta",
     "past about 7.1 N·m the nonlinear pendulum goes over the top",
     [{"Tc": 7.5}],  # past the top it spins on: the page stops the curve two turns in
     lambda b, a: first(a, "nonlinear")["stop_time"] is not None
     and first(b, "nonlinear")["stop_time"] is None),
    ("03-pendulum.html", "pendulum", "theta",
     "a longer rod l slows the oscillation",
     [{"l": 2.0}], lambda b, a: first(a)["frequency"] < first(b)["frequency"]),
    ("04-satellite.html", "satellite", "theta",
     "the turn speeds up with d and slows with I; only d/I matters",
     [{"d": 2.0, "I": 200.0}],
     lambda b, a: close(first(a)["final_rate"], first(b)["final_rate"])),
    ("04-satellite.html", "satellite", "theta",
     "a larger moment arm d: a faster turn",
     [{"d": 2.0}],
     lambda b, a: close(first(a)["final_rate"], 2 * first(b)["final_rate"])),
    ("05-disk-drive.html", "disk_drive", "theta2",
     "make the damping zero and watch the parabola wobble",
     [{"b": 0.0}], lambda b, a: first(a)["behaviour"] == "oscillates"),
    ("06-bridged-tee.html", "bridged_tee", "v3",
     "scale both resistors by 10: the shape stays, the time axis stretches by 10",
     [{"R1": 1e5, "R2": 1e5}],
     lambda b, a: close(first(a)["t_final"], 10 * first(b)["t_final"])
     and close(first(a)["settling_time"], 10 * first(b)["settling_time"])
     and close(first(a)["steady_state"], first(b)["steady_state"])),
    ("06-bridged-tee.html", "bridged_tee", "v3",
     "make C2 smaller: the jump is the same, the notch moves up in frequency",
     [{"C2": 1e-9}],
     lambda b, a: close(first(a)["jump"], first(b)["jump"])
     and min(abs(z) for z in first(a)["zeros"]) > min(abs(z) for z in first(b)["zeros"])),
    ("06-bridged-tee.html", "bridged_tee", "v3",
     "make C2 larger than C1: the recovery is slow",
     [{"C2": 1e-6}], lambda b, a: first(a)["settling_time"] > first(b)["settling_time"]),
    ("07-opamp-circuits.html", "opamp_summer", "vo",
     "doubling Rf doubles the gain; R2 changes nothing while v2 = 0",
     [{"Rf": 40e3}, {"R2": 100e3}],
     lambda b, a: close(first(a)["steady_state"], 2 * first(b)["steady_state"])),
    ("07-opamp-circuits.html", "opamp_summer", "vo",
     "a step in v2 too: the summer sums",
     [{"v2": 1.0}],
     lambda b, a: close(first(a)["steady_state"], first(b)["steady_state"] - 1.0)),
    ("07-opamp-circuits.html", "opamp_integrator", "vo",
     "doubling C halves the slope",
     [{"C": 2e-6}],
     lambda b, a: close(first(a)["final_rate"], first(b)["final_rate"] / 2)),
    ("07-opamp-circuits.html", "opamp_integrator", "vo",
     "a larger step: a ±15 V op-amp saturates",
     [{"vin": 2.0}],
     lambda b, a: first(a)["behaviour"] == "saturates" and first(a)["steady_state"] == -15.0),
    ("08-dc-motor.html", "dc_motor", "omega",
     "La towards 0.1 H: the curves part and the speed overshoots (complex poles)",
     [{"La": 0.1}],
     lambda b, a: first(a, "with La")["overshoot"] > 1.0
     and first(b, "with La")["overshoot"] < 1e-3 and complex_poles(first(a, "with La"))),
    ("08-dc-motor.html", "dc_motor", "omega",
     "raising Jm: a slower rise, the same final speed",
     [{"Jm": 3e-5}],
     lambda b, a: first(a)["rise_time"] > first(b)["rise_time"]
     and close(first(a)["steady_state"], first(b)["steady_state"])),
    ("08-dc-motor.html", "dc_motor", "omega",
     "raising Ra: a slower, weaker motor but a faster electrical pole",
     [{"Ra": 12.0}],
     lambda b, a: first(a)["steady_state"] < first(b)["steady_state"]
     and max(abs(p) for p in first(a)["poles"]) > max(abs(p) for p in first(b)["poles"])),
    ("09-gear-motor.html", "gear_motor", "omega_load",
     "small N: a slow start but a high final speed; large N: quick start, low speed",
     [{"N": 2.0}],
     lambda b, a: first(a)["steady_state"] > first(b)["steady_state"]),
]


@pytest.mark.parametrize("page, model, output, prompt, moves, check", PROMPTS,
                         ids=[p[3][:48] for p in PROMPTS])
def test_try_this_prompts(watched, site, page, model, output, prompt, moves, check):
    if page not in EXPLORER_PAGES:
        pytest.skip(f"{page} is not built")
    view = open_page(watched, site, page)
    states = view.page.evaluate(READ_JS)
    index = next(i for i, s in enumerate(states) if s["model"] == model and s["output"] == output)
    before = page_numbers(states[index])
    for move in moves:
        view.page.evaluate(SET_JS, [index, move])
    after = page_numbers(view.page.evaluate(READ_JS)[index])
    assert check(before, after), (prompt, first(before), first(after))
    assert view.console_errors == []
