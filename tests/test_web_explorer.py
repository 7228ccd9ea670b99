"""The in-page explorer: its spec, its HTML fragment, and its JavaScript
numerics (run under node) against python's ``Model.step`` and
``step_metrics``."""

import contextlib
import json
import math
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

import ee3002
import ee3002.web
from ee3002.metrics import step_metrics
from ee3002.web import explorer_html, explorer_spec
from ee3002.web.fragment import runtime_source

NODE = shutil.which("node")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
RUNTIME = Path(ee3002.web.__file__).parent / "explorer.js"
needs_node = pytest.mark.skipif(NODE is None, reason="node is not installed")

#: Reads {specs, cases} and prints, per case, the JS step response and the
#: JS metrics of python's samples.
DRIVER = r"""
const explorer = require(process.argv[2]);
const {specs, cases} = JSON.parse(require("fs").readFileSync(process.argv[3], "utf8"));
const results = cases.map(c => {
  const r = explorer.stepResponse(specs[c.spec], c.params, c.amplitude, c.curve);
  return {time: Array.from(r.time), y: Array.from(r.y), metrics: explorer.metrics(c.time, c.y)};
});
process.stdout.write(JSON.stringify(results));
"""


def run_node(tmp_path, specs, cases):
    """Run every case in one node process; return its results."""
    driver = tmp_path / "driver.js"
    driver.write_text(DRIVER, encoding="utf-8")
    data = tmp_path / "cases.json"
    data.write_text(json.dumps({"specs": specs, "cases": cases}), encoding="utf-8")
    done = subprocess.run([NODE, str(driver), str(RUNTIME), str(data)], capture_output=True,
                          text=True, check=True, timeout=120)
    return json.loads(done.stdout)


def parameter_points(model, rng, n_random=4):
    """Defaults, both ends of every slider, each allowed zero alone, and
    random points (log-uniform on log sliders, exact zeros a third of the
    time where allowed).

    Returns
    -------
    list of (str, dict)
        ``(kind, {name: value})`` pairs.
    """
    defaults = model.values()
    points = [("defaults", dict(defaults)),
              ("low ends", {n: p.bounds[0] for n, p in model.parameters.items()}),
              ("high ends", {n: p.bounds[1] for n, p in model.parameters.items()})]
    points += [(f"{n} = 0", {**defaults, n: 0.0})
               for n, p in model.parameters.items() if p.allow_zero]
    for _ in range(n_random):
        point = {}
        for n, p in model.parameters.items():
            low, high = p.bounds
            if p.allow_zero and rng.random() < 1 / 3:
                point[n] = 0.0
            elif low > 0 and high / low >= 20:
                point[n] = float(10 ** rng.uniform(math.log10(low), math.log10(high)))
            else:
                point[n] = float(rng.uniform(low, high))
        points.append(("random", point))
    return points


def model_cases(name):
    """Specs and cases covering every output, input and curve of a model."""
    model = ee3002.model(name)
    rng = np.random.default_rng(sum(map(ord, name)))
    points = parameter_points(model, rng)
    curves = {"step response": {}}
    if name == "dc_motor":
        curves["La = 0"] = {"La": 0.0}
    if not model.is_linear:
        curves["nonlinear"] = {"linear": False}
    specs, cases = [], []
    for output in model.outputs:
        for input in model.inputs:
            spec = explorer_spec(model, output, input, curves=curves)
            specs.append(spec)
            reach = spec["amplitude"]["max"]
            for kind, point in points:
                amplitudes = [spec["amplitude"]["default"] if kind != "random"
                              else float(rng.uniform(-reach, reach))]
                for ci, curve in enumerate(spec["curves"]):
                    if not curve["linear"]:
                        # Where Tc/(m l^2) is large the pendulum spins fast and
                        # python's DOP853 (rtol 1e-11) takes up to minutes.
                        amplitudes_here = [a for a in (1.0, 15.0)
                                           if a / (point["m"] * point["l"] ** 2) <= 100]
                    else:
                        amplitudes_here = amplitudes
                    for amplitude in amplitudes_here:
                        values = {**point, **curve["overrides"]}
                        resp = model.step(output=output, input=input, amplitude=amplitude,
                                          linear=curve["linear"], **values)
                        cases.append({
                            "spec": len(specs) - 1, "params": point, "amplitude": amplitude,
                            "curve": ci, "time": resp.time.tolist(),
                            "y": np.asarray(resp.outputs, dtype=float).tolist(),
                            "what": f"{name} {output}/{input} {curve['label']} "
                                    f"amplitude={amplitude:g} {point}"})
    return specs, cases


@needs_node
@pytest.mark.parametrize("name", ee3002.models())
def test_js_step_response_matches_python(name, tmp_path):
    specs, cases = model_cases(name)
    results = run_node(tmp_path, specs, cases)
    assert len(results) == len(cases)
    for case, result in zip(cases, results):
        py = np.asarray(case["y"])
        js = np.array([np.nan if v is None else v for v in result["y"]])
        scale = float(np.max(np.abs(py)))
        np.testing.assert_array_equal(result["time"], case["time"], err_msg=case["what"])
        np.testing.assert_allclose(js, py, rtol=1e-6, atol=1e-9 * scale or 1e-12,
                                   err_msg=case["what"])
        assert result["metrics"] == step_metrics(case["time"], case["y"]), case["what"]


@needs_node
def test_js_metrics_edge_cases(tmp_path):
    time = np.linspace(0.0, 10.0, 1001)
    samples = {
        "first order": 1 - np.exp(-time),
        "overshoot": 1 - np.exp(-0.5 * time) * np.cos(3 * time),
        "ramp": time,
        "zero": 0 * time,
        "jump": np.where(time > 0, 1.0, 0.5),
        "negative": -(1 - np.exp(-2 * time)),
        "undamped": 1 - np.cos(time),
    }
    spec = explorer_spec(ee3002.model("opamp_summer"))
    cases = [{"spec": 0, "params": {}, "amplitude": 1.0, "curve": 0, "time": time.tolist(),
              "y": y.tolist()} for y in samples.values()]
    results = run_node(tmp_path, [spec], cases)
    for key, case, result in zip(samples, cases, results):
        assert result["metrics"] == step_metrics(case["time"], case["y"]), key


def test_spec_sliders_follow_the_model():
    for name in ee3002.models():
        model = ee3002.model(name)
        spec = explorer_spec(model)
        json.dumps(spec, allow_nan=False)
        sliders = spec["parameters"]
        assert [s["name"] for s in sliders] == list(model.parameters)
        for s, p in zip(sliders, model.parameters.values()):
            assert (s["min"], s["max"]) == p.bounds
            assert s["default"] == p.default and s["unit"] == p.unit
            assert p.unit in s["label"]
            low, high = p.bounds
            expected = ("log" if low > 0 and high / low >= 20 else
                        "log0" if low == 0 and p.default > 0 and high / p.default >= 50 else
                        "linear")
            assert s["scale"] == expected, (name, p.name)
        amp = spec["amplitude"]
        assert amp["default"] == model.step_amplitude
        assert (amp["min"], amp["max"]) == model.step_bounds
        assert model.signals[model.inputs[0]].unit in amp["label"]
        assert spec["t_final"] == model.t_final and spec["n_points"] == 1001
        assert spec["output"]["name"] == model.outputs[0]
        allowed = [n for n, p in model.parameters.items() if p.allow_zero]
        assert spec["linear"]["allow_zero"] == allowed
        assert len(spec["linear"]["select"]) == 2 ** len(allowed)
        assert spec["nonlinear"] is None


@needs_node
def test_js_slider_positions_match_python(tmp_path):
    """Each of the 1001 positions gives the same value in JS and python, and
    the default of a "log0" slider (La = 2.75 µH in 0 to 1 H) is reachable."""
    from ee3002.explorer import controls, slider_positions

    sliders = [_ for name in ee3002.models() for _ in explorer_spec(ee3002.model(name))["parameters"]]
    assert {s["scale"] for s in sliders} == {"linear", "log", "log0"}
    script = tmp_path / "positions.js"
    script.write_text(
        "const e = require(process.argv[2]);\n"
        "const sliders = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
        "process.stdout.write(JSON.stringify(sliders.map(s => Array.from({length: 1001},"
        " (_, k) => e.toValue(s, k)).concat([e.toPosition(s, s.default)]))));\n")
    data = tmp_path / "sliders.json"
    data.write_text(json.dumps(sliders))
    done = subprocess.run([NODE, str(script), str(RUNTIME), str(data)], capture_output=True,
                          text=True, check=True, timeout=60)
    by_name = {name: {c["name"]: c for c in controls(ee3002.model(name))} for name in ee3002.models()}
    flat = [c for name in ee3002.models() for c in list(by_name[name].values())[:-1]]
    for control, js in zip(flat, json.loads(done.stdout)):
        python = slider_positions(control)
        np.testing.assert_allclose(js[:-1], python, rtol=1e-13, atol=0)
        nearest = python[js[-1]]
        assert abs(nearest - control["default"]) <= 0.02 * abs(control["default"]), control["name"]


def test_spec_labels_and_variants():
    car = explorer_spec(ee3002.model("quarter_car"))
    labels = {s["name"]: s["label"] for s in car["parameters"]}
    assert labels["m1"] == "m<sub>1</sub> [kg]" and labels["ks"] == "k<sub>s</sub> [N/m]"
    gear = explorer_spec(ee3002.model("gear_motor"))
    assert gear["output"]["label"] == "θ<sub>L</sub> [rad]"
    assert {s["name"]: s["label"] for s in gear["parameters"]}["N"] == "N"
    motor = explorer_spec(ee3002.model("dc_motor"), t_final=0.2, amplitude=2.0)
    select, variants = motor["linear"]["select"], motor["linear"]["variants"]
    assert variants[select[""]]["n_states"] == 3 and variants[select["La"]]["n_states"] == 2
    assert select["b"] == select[""] and select["b,La"] == select["La"]
    assert motor["t_final"] == 0.2 and motor["amplitude"]["default"] == 2.0
    pendulum = explorer_spec(ee3002.model("pendulum"), curves={"linear": {},
                                                              "nonlinear": {"linear": False}})
    assert [c["linear"] for c in pendulum["curves"]] == [True, False]
    assert "Math.sin" in pendulum["nonlinear"]["rhs"]
    # a linear model ignores linear=False
    assert explorer_spec(ee3002.model("satellite"),
                         curves={"a": {"linear": False}})["curves"][0]["linear"]


@pytest.mark.parametrize("kwargs", [
    {"curves": {"a": {"nope": 1.0}}},
    {"curves": {"a": {"La": -1.0}}},
    {"output": "nope"},
    {"input": "nope"},
    {"t_final": 0.0},
    {"amplitude": float("nan")},
])
def test_spec_rejects_bad_arguments(kwargs):
    with pytest.raises(ValueError):
        explorer_spec(ee3002.model("dc_motor"), **kwargs)


def test_html_fragment_is_self_contained():
    spec = explorer_spec(ee3002.model("cruise_control"))
    first, second = explorer_html(spec), explorer_html(spec)
    ids = [re.search(r'<div id="([^"]+)" class="ee3002-explorer"', h).group(1)
           for h in (first, second)]
    assert ids[0] != ids[1]
    data = re.search(r'<script type="application/json" id="[^"]+-spec">(.*?)</script>',
                     first, re.S).group(1)
    assert json.loads(data) == spec
    assert first.count("</script>") == 3 and "if (!window.ee3002Explorer)" in first
    assert runtime_source() in first
    assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", first)


def test_runtime_is_small_and_offline():
    source = runtime_source()
    assert len(source.encode("utf-8")) < 50_000
    for word in ("fetch(", "XMLHttpRequest", "import(", "@import", "url(", "WebSocket"):
        assert word not in source


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")
def test_fragment_mounts_in_a_browser(tmp_path):
    specs = [explorer_spec(ee3002.model("dc_motor"), curves={"La": {}, "La = 0": {"La": 0.0}}),
             explorer_spec(ee3002.model("pendulum"),
                           curves={"linear": {}, "nonlinear": {"linear": False}})]
    page = tmp_path / "page.html"
    # Move the first explorer's first slider, then reset; report in #result.
    probe = """<pre id="result"></pre><script>
      var ex = document.querySelector(".ee3002-explorer"), line = ex.querySelector("polyline");
      var slider = ex.querySelector("input[type=range]"), before = line.getAttribute("points");
      var readout = document.getElementById(slider.id + "-out").textContent;
      slider.value = "0"; slider.dispatchEvent(new Event("input"));
      var moved = line.getAttribute("points") !== before && slider.getAttribute("aria-valuetext")
        === document.getElementById(slider.id + "-out").textContent;
      ex.querySelector("button").click();
      var restored = line.getAttribute("points") === before
        && document.getElementById(slider.id + "-out").textContent === readout;
      document.getElementById("result").textContent = "moved=" + moved + " restored=" + restored;
    </script>"""
    page.write_text('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
                    + "".join(explorer_html(s) for s in specs) + probe + "</body></html>",
                    encoding="utf-8")
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--no-first-run", f"--user-data-dir={profile}", "--dump-dom", page.as_uri()],
            capture_output=True, text=True, timeout=120)
    dom = done.stdout
    n_sliders = sum(len(s["parameters"]) + 1 for s in specs)
    assert dom.count('type="range"') == n_sliders, done.stderr[-2000:]
    assert dom.count("<polyline") == 4 and dom.count('aria-live="polite"') == 2
    assert dom.count('id="ee3002-explorer-style"') == 1
    assert "steady state" in dom and "not settled within t_final" in dom
    assert "moved=true restored=true" in dom


@needs_node
def test_js_expm_matches_scipy_on_stiff_systems(tmp_path):
    from scipy.linalg import expm

    matrices = []
    for name, params in [("dc_motor", {}), ("dc_motor", {"Jm": 1e-7, "Kt": 0.2, "Ke": 0.2,
                                                         "Ra": 0.1, "La": 1e-4}),
                         ("gear_motor", {}), ("quarter_car", {"b": 0.0}),
                         ("disk_drive", {"I2": 1e-7, "k": 5000.0}),
                         ("bridged_tee", {"R1": 100.0, "R2": 100.0, "C1": 1e-9, "C2": 1e-9})]:
        model = ee3002.model(name)
        a, b, _, _, _ = model.ss_matrices(**params)
        n, dt = a.shape[0], model.t_final / 1000
        m = np.zeros((n + 1, n + 1))
        m[:n, :n], m[:n, n] = a * dt, b[:, 0] * dt
        matrices.append(m)
    driver = tmp_path / "expm.js"
    driver.write_text(
        "const {expm} = require(process.argv[2]);\n"
        "const ms = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
        "process.stdout.write(JSON.stringify(ms.map(m => Array.from(expm(m.flat(), m.length)))));\n",
        encoding="utf-8")
    data = tmp_path / "matrices.json"
    data.write_text(json.dumps([m.tolist() for m in matrices]), encoding="utf-8")
    done = subprocess.run([NODE, str(driver), str(RUNTIME), str(data)], capture_output=True,
                          text=True, check=True, timeout=60)
    for m, flat in zip(matrices, json.loads(done.stdout)):
        expected = expm(m)
        js = np.reshape(flat, m.shape)
        np.testing.assert_allclose(js, expected, rtol=1e-9, atol=1e-15 * np.max(np.abs(expected)))


# ------------------------------------------------------------ in a real page
@contextlib.contextmanager
def browser_page(tmp_path, specs, width=1000):
    """A Playwright page (Debian's Chromium) showing the explorers of
    `specs`; page errors are collected in ``page.errors``."""
    sync_api = pytest.importorskip("playwright.sync_api")
    if CHROMIUM is None:
        pytest.skip("chromium is not installed")
    page_file = tmp_path / "explorers.html"
    page_file.write_text('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
                         + "".join(explorer_html(s) for s in specs) + "</body></html>",
                         encoding="utf-8")
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=[
            "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"])
        try:
            page = browser.new_page(viewport={"width": width, "height": 800})
            page.errors = []
            page.on("pageerror", lambda exc: page.errors.append(str(exc)))
            page.goto(page_file.as_uri())
            yield page
        finally:
            browser.close()


#: Moves every explorer's sliders (big jumps and small nudges) and after each
#: move reads the plot back from the SVG alone: the polyline through the
#: samples' x, the y axis from its visible grid lines and labels.  Reports
#: every sample the curve does not show within rounding (0.05 px; only the
#: inner points of a horizontal run may be left out), data outside the axis
#: (clipped), an axis the data fill less than 40 % of, and a Reset that does
#: not restore the first picture.
PLOT_PROBE = r"""
({moves}) => {
  const E = window.ee3002Explorer, problems = [];
  const superscript = "⁻⁰¹²³⁴⁵⁶⁷⁸⁹", digits = "-0123456789";
  let seed = 12345;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  document.querySelectorAll("div.ee3002-explorer").forEach((el, e) => {
    const spec = JSON.parse(document.getElementById(el.id + "-spec").textContent);
    const handle = E.mount(el, spec);  // again, for its handle
    const svg = el.querySelector("svg"), initial = svg.innerHTML;
    const inputs = el.querySelectorAll("input[type=range]");
    const frame = svg.querySelector("rect.ee-axis"), num = (node, a) => Number(node.getAttribute(a));
    const left = num(frame, "x"), width = num(frame, "width");
    const top = num(frame, "y"), bottom = top + num(frame, "height");
    const time = E.stepResponse(spec, {}, null, 0).time, tf = spec.t_final;
    const xs = Array.from(time, t => Math.round((left + t / tf * width) * 10) / 10);
    for (let move = 0; move <= moves; move++) {
      const what = `explorer ${e} move ${move}`;
      if (move > 0) {
        const input = inputs[move % inputs.length], now = Number(input.value);
        input.value = String(move % 3 ? Math.round(random() * 1000)
          : Math.min(1000, Math.max(0, now + Math.round(10 * random()) - 5)));
        input.dispatchEvent(new Event("input", {bubbles: true}));
      }
      // the y axis: the grid lines across the plot and the labels next to them
      const grid = Array.from(svg.querySelectorAll("line.ee-grid")).filter(l => num(l, "y1") === num(l, "y2")
        && num(l, "x1") === left && num(l, "x2") === left + width).map(l => num(l, "y1"));
      const labels = Array.from(svg.querySelectorAll("text[text-anchor=end]")).filter(t => t.textContent);
      const title = Array.from(svg.querySelectorAll("text")).find(t => t.getAttribute("transform"));
      const sup = /×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)/.exec(title.textContent);
      const exp = sup ? Number(Array.from(sup[1], c => digits[superscript.indexOf(c)]).join("")) : 0;
      const valueAt = y => {
        const label = labels.reduce((a, b) => (Math.abs(num(a, "y") - 4 - y) <= Math.abs(num(b, "y") - 4 - y) ? a : b));
        return Number(label.textContent) * Math.pow(10, exp);
      };
      const yLow = Math.max(...grid), yHigh = Math.min(...grid);
      const vLow = valueAt(yLow), vHigh = valueAt(yHigh), perPx = (vHigh - vLow) / (yLow - yHigh);
      const value = y => vLow + (yLow - y) * perPx;
      if (!(yLow === bottom && yHigh === top && grid.length >= 2 && perPx > 0)) {
        problems.push(`${what}: axis ${[yLow, yHigh, grid.length, perPx]}`);
        continue;
      }
      const {params, amplitude} = handle.values();
      let dataLow = 0, dataHigh = 0;
      svg.querySelectorAll("polyline").forEach((line, c) => {
        const y = E.stepResponse(spec, params, amplitude, c).y;
        if (!y.every(Number.isFinite)) return;  // drawn along the bottom: not checked
        const points = line.getAttribute("points").trim().split(/\s+/).map(p => p.split(",").map(Number));
        let j = 0, runY = null, worst = 0;
        for (let k = 0; k < xs.length; k++) {
          let py;
          if (j < points.length && points[j][0] === xs[k]) {
            py = points[j++][1];
            if (runY !== null && py !== runY) problems.push(`${what} curve ${c}: left out sample ${k - 1} is off the run`);
            runY = null;
          } else {
            if (k === 0 || j === 0) { problems.push(`${what} curve ${c}: sample ${k} missing`); break; }
            py = runY = points[j - 1][1];  // only the inner points of a horizontal run may be left out
          }
          worst = Math.max(worst, Math.abs(value(py) - y[k]) / Math.abs(perPx));
          dataLow = Math.min(dataLow, y[k]);
          dataHigh = Math.max(dataHigh, y[k]);
        }
        if (j !== points.length || runY !== null) problems.push(`${what} curve ${c}: points do not match the samples`);
        if (!(worst <= 0.051)) problems.push(`${what} curve ${c}: a sample is drawn ${worst} px off`);
      });
      const span = vHigh - vLow, slack = 1e-9 * span;
      if (dataLow < vLow - slack || dataHigh > vHigh + slack) problems.push(`${what}: data clipped`);
      if (dataHigh - dataLow > 0 && dataHigh - dataLow < 0.4 * span - slack) problems.push(`${what}: data fill under 40 % of the axis`);
    }
    el.querySelector("button").click();
    if (svg.innerHTML !== initial) problems.push(`explorer ${e}: Reset did not restore the plot`);
    // a larger step widens the axis, which still fits the default response
    const step = inputs[inputs.length - 1];
    step.value = String(Math.min(1000, Math.round(1.4 * Number(step.value)) + 1));
    step.dispatchEvent(new Event("input", {bubbles: true}));
    el.querySelector("button").click();
    if (svg.innerHTML !== initial) problems.push(`explorer ${e}: Reset after a larger step did not restore the plot`);
  });
  return problems;
}
"""


def test_plot_shows_every_sample_on_an_axis_that_fits(tmp_path):
    specs = [explorer_spec(ee3002.model("pendulum"),
                           curves={"linear": {}, "nonlinear": {"linear": False}}),
             explorer_spec(ee3002.model("dc_motor"), curves={"La": {}, "La = 0": {"La": 0.0}}),
             explorer_spec(ee3002.model("satellite")),
             explorer_spec(ee3002.model("quarter_car"), output="x"),
             explorer_spec(ee3002.model("bridged_tee"))]
    with browser_page(tmp_path, specs) as page:
        problems = page.evaluate(PLOT_PROBE, {"moves": 60})
        assert page.errors == []
    assert problems == []


def test_explorer_box_is_contained_and_as_tall_as_its_content(tmp_path):
    """The explorer lays out inside a size-contained box (a relayout
    boundary) whose height a ResizeObserver keeps equal to the content's."""
    spec = explorer_spec(ee3002.model("pendulum"), curves={"linear": {}, "nonlinear": {"linear": False}})
    state = """async () => {
      await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
      const box = document.querySelector(".ee-box"), body = box.firstElementChild;
      return {contain: getComputedStyle(box).contain, box: box.getBoundingClientRect().height,
              body: body.getBoundingClientRect().height};
    }"""
    with browser_page(tmp_path, [spec], width=1000) as page:
        wide = page.evaluate(state)
        assert "size" in wide["contain"] and "layout" in wide["contain"]
        assert wide["box"] == wide["body"] > 300
        page.set_viewport_size({"width": 340, "height": 800})  # the key numbers wrap
        narrow = page.evaluate(state)
        assert narrow["box"] == narrow["body"] != wide["body"]
        page.evaluate("""() => { const s = document.querySelector("input[type=range]");
                                 s.value = "0"; s.dispatchEvent(new Event("input")); }""")
        moved = page.evaluate(state)
        assert moved["box"] == moved["body"]
        page.emulate_media(media="print")  # no fixed height on paper
        assert page.evaluate(state)["contain"] == "none"
        assert page.errors == []


def test_spec_nonlinear_code_computes_state_free_parts_once():
    import sympy as sp

    from ee3002.web.spec import _split_constants

    x, v = sp.symbols("x v")
    a, b, k, u = sp.symbols("a b k u", positive=True)
    exprs = [v, u / (a * b**2) - k * sp.sin(x) / b + a * v**2 * sp.cos(k * x + u)]
    rhs, constants = _split_constants(exprs, (x, v))
    assert all(not c.free_symbols & {x, v} for c in constants.values())
    assert [sp.simplify(r.xreplace(constants) - e) for r, e in zip(rhs, exprs)] == [0, 0]
    # lone symbols and numbers stay as they are
    assert set(constants.values()) == {u / (a * b**2), -k / b}
    nonlinear = explorer_spec(ee3002.model("pendulum"),
                              curves={"nonlinear": {"linear": False}})["nonlinear"]
    assert "Math.sin(x[0])" in nonlinear["rhs"] and "p[" not in nonlinear["rhs"]
    assert "Math.pow" not in nonlinear["rhs"] and "out[o + 1] = " in nonlinear["rhs"]


@needs_node
def test_js_nonlinear_pendulum_is_close_to_python(tmp_path):
    """The DOP853 integration agrees with python's far inside the 1e-6 of
    the general test, swinging and going over the top."""
    model = ee3002.model("pendulum")
    spec = explorer_spec(model, curves={"nonlinear": {"linear": False}})
    points = [({}, 1.0), ({}, 15.0), ({"m": 0.5, "l": 0.3, "g": 20.0}, 2.0),
              ({"m": 2.0, "l": 2.0, "g": 1.5}, 20.0)]
    cases = []
    for params, amplitude in points:
        resp = model.step(amplitude=amplitude, linear=False, **params)
        cases.append({"spec": 0, "params": params, "amplitude": amplitude, "curve": 0,
                      "time": resp.time.tolist(), "y": np.asarray(resp.outputs).tolist()})
    for case, result in zip(cases, run_node(tmp_path, [spec], cases)):
        py = np.asarray(case["y"])
        np.testing.assert_allclose(result["y"], py, rtol=1e-8, atol=1e-12 * np.max(np.abs(py)),
                                   err_msg=str(case["params"]))


def test_spec_carries_pythons_integrator_tableau():
    """The page steps with the coefficients python's integrator uses."""
    from scipy.integrate import DOP853

    tableau = explorer_spec(ee3002.model("pendulum"),
                            curves={"nonlinear": {"linear": False}})["nonlinear"]["tableau"]
    assert [len(row) for row in tableau["a"]] == list(range(1, 13))
    for s, row in enumerate(tableau["a"][:-1], start=1):
        assert row == DOP853.A[s, :s].tolist()
    assert tableau["a"][-1] == DOP853.B.tolist()
    assert tableau["e5"] == DOP853.E5[:12].tolist() and DOP853.E5[12] == 0
    assert tableau["e3"] == DOP853.E3[:12].tolist() and DOP853.E3[12] == 0
