/* ee3002 in-page step-response explorer: a dependency-free runtime (ES2017).
 *
 * A spec (made by python's ee3002.web.explorer_spec) carries the sliders and
 * the model's numerics as JavaScript source printed by sympy.  This file
 * evaluates it: linear curves exactly, by the matrix exponential of
 * [[A, B], [0, 0]] dt (Pade 13, scaling and squaring, as scipy's expm);
 * nonlinear curves by an adaptive Dormand-Prince 5(4) integrator; key numbers
 * by a port of ee3002.metrics.step_metrics.  mount() builds the sliders, an
 * SVG plot and a text alternative.  No network, no fonts, no libraries.
 */
(function () {
  "use strict";

  // ------------------------------------------------------------ linear algebra
  // Square matrices are row-major Float64Arrays of n * n numbers.
  function matmul(a, b, n) {
    const c = new Float64Array(n * n);
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < n; k++) {
        const aik = a[i * n + k];
        if (aik === 0) continue;
        for (let j = 0; j < n; j++) c[i * n + j] += aik * b[k * n + j];
      }
    }
    return c;
  }

  function combine(terms, n, identity) {
    // sum of coefficient * matrix, plus identity * I
    const c = new Float64Array(n * n);
    for (const [coef, m] of terms) for (let i = 0; i < n * n; i++) c[i] += coef * m[i];
    for (let i = 0; i < n; i++) c[i * n + i] += identity;
    return c;
  }

  function solve(a, b, n) {
    // a X = b by LU with partial pivoting; a and b are overwritten.
    for (let k = 0; k < n; k++) {
      let piv = k;
      for (let i = k + 1; i < n; i++) if (Math.abs(a[i * n + k]) > Math.abs(a[piv * n + k])) piv = i;
      if (piv !== k) {
        for (let j = 0; j < n; j++) {
          let t = a[k * n + j]; a[k * n + j] = a[piv * n + j]; a[piv * n + j] = t;
          t = b[k * n + j]; b[k * n + j] = b[piv * n + j]; b[piv * n + j] = t;
        }
      }
      const d = a[k * n + k];
      for (let i = k + 1; i < n; i++) {
        const f = a[i * n + k] / d;
        if (f === 0) continue;
        for (let j = k; j < n; j++) a[i * n + j] -= f * a[k * n + j];
        for (let j = 0; j < n; j++) b[i * n + j] -= f * b[k * n + j];
      }
    }
    for (let k = n - 1; k >= 0; k--) {
      const d = a[k * n + k];
      for (let j = 0; j < n; j++) {
        let s = b[k * n + j];
        for (let i = k + 1; i < n; i++) s -= a[k * n + i] * b[i * n + j];
        b[k * n + j] = s / d;
      }
    }
    return b;
  }

  const PADE13 = [64764752532480000, 32382376266240000, 7771770303897600, 1187353796428800,
    129060195264000, 10559470521600, 670442572800, 33522128640, 1323241920, 40840800, 960960,
    16380, 182, 1];
  const THETA13 = 5.371920351148152;

  function balance(a, n) {
    // Diagonal similarity by powers of 2 (Parlett-Reinsch, as LAPACK's
    // dgebal) so that badly scaled states (rad next to rad/s at 1e5 rad/s)
    // need fewer squarings; a is overwritten by D^-1 a D, D is returned.
    const d = new Float64Array(n).fill(1);
    for (let done = false; !done;) {
      done = true;
      for (let i = 0; i < n; i++) {
        let c = 0, r = 0;
        for (let j = 0; j < n; j++) {
          if (j !== i) { c += Math.abs(a[j * n + i]); r += Math.abs(a[i * n + j]); }
        }
        if (c === 0 || r === 0) continue;
        const total = c + r;
        let f = 1;
        while (c < r / 2) { f *= 2; c *= 4; }
        while (c >= r * 2) { f /= 2; c /= 4; }
        if ((c + r) / f < 0.95 * total) {
          done = false;
          d[i] *= f;
          for (let j = 0; j < n; j++) { a[i * n + j] /= f; a[j * n + i] *= f; }
        }
      }
    }
    return d;
  }

  /** exp(a) of an n x n row-major matrix: balancing, then Pade 13 with
   * scaling and squaring (Higham 2005). */
  function expm(a, n) {
    a = Float64Array.from(a);
    const d = balance(a, n);
    let norm = 0;
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.abs(a[i * n + j]);
      norm = Math.max(norm, s);
    }
    const squarings = norm > THETA13 ? Math.ceil(Math.log2(norm / THETA13)) : 0;
    const scale = Math.pow(2, -squarings);
    const b = PADE13;
    const A = a.map(v => v * scale);
    const A2 = matmul(A, A, n), A4 = matmul(A2, A2, n), A6 = matmul(A4, A2, n);
    const u1 = matmul(A6, combine([[b[13], A6], [b[11], A4], [b[9], A2]], n, 0), n);
    const U = matmul(A, combine([[1, u1], [b[7], A6], [b[5], A4], [b[3], A2]], n, b[1]), n);
    const v1 = matmul(A6, combine([[b[12], A6], [b[10], A4], [b[8], A2]], n, 0), n);
    const V = combine([[1, v1], [b[6], A6], [b[4], A4], [b[2], A2]], n, b[0]);
    let X = solve(combine([[1, V], [-1, U]], n, 0), combine([[1, V], [1, U]], n, 0), n);
    for (let k = 0; k < squarings; k++) X = matmul(X, X, n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) X[i * n + j] *= d[i] / d[j];
    return X;
  }

  // ---------------------------------------------------------------- responses
  function timeGrid(tFinal, count) {
    // numpy.linspace(0, tFinal, count), bit for bit
    const step = tFinal / (count - 1), t = new Float64Array(count);
    for (let k = 0; k < count; k++) t[k] = k * step;
    t[count - 1] = tFinal;
    return t;
  }

  function linearResponse(abcd, u, dt, count) {
    const [A, B, C, D] = abcd, n = B.length, y = new Float64Array(count);
    if (n === 0) return y.fill(D * u);
    const m = n + 1, M = new Float64Array(m * m);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) M[i * m + j] = A[i][j] * dt;
      M[i * m + n] = B[i] * dt;
    }
    const E = expm(M, m);
    let x = new Float64Array(n), next = new Float64Array(n);
    const du = D * u;
    y[0] = du;
    for (let k = 1; k < count; k++) {
      let out = du;
      for (let i = 0; i < n; i++) {
        let s = E[i * m + n] * u;
        for (let j = 0; j < n; j++) s += E[i * m + j] * x[j];
        next[i] = s;
        out += C[i] * s;
      }
      [x, next] = [next, x];
      y[k] = out;
    }
    return y;
  }

  // Dormand-Prince 5(4) tableau.
  const DP_A = [[], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]];
  const DP_E = [71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40];
  const RTOL = 1e-10, ATOL = 1e-12;

  /** Integrate the autonomous x' = f(x) through the sample times, calling
   * sample(k, x) at each; adaptive Dormand-Prince 5(4), steps end on samples. */
  function integrate(f, x, times, sample) {
    const n = x.length, k = new Array(7), xs = [];
    for (let s = 0; s < 7; s++) xs.push(new Float64Array(n));
    let t = times[0], h = (times[1] - times[0]) / 4, budget = 1e6;
    k[0] = f(x);
    sample(0, x);
    for (let i = 1; i < times.length; i++) {
      while (t < times[i]) {
        const last = t + h >= times[i], hs = last ? times[i] - t : h;
        for (let s = 1; s < 7; s++) {
          const a = DP_A[s], stage = xs[s];
          for (let c = 0; c < n; c++) {
            let v = 0;
            for (let j = 0; j < s; j++) v += a[j] * k[j][c];
            stage[c] = x[c] + hs * v;
          }
          k[s] = f(stage);
        }
        const x5 = xs[6];
        let err = 0;
        for (let c = 0; c < n; c++) {
          let e = 0;
          for (let j = 0; j < 7; j++) e += DP_E[j] * k[j][c];
          const sc = ATOL + RTOL * Math.max(Math.abs(x[c]), Math.abs(x5[c]));
          err += (hs * e / sc) ** 2;
        }
        err = Math.sqrt(err / n);
        const grow = err === 0 ? 5 : Math.min(5, Math.max(0.2, 0.9 * Math.pow(err, -0.2)));
        if (--budget < 0) return false;
        if (!(err <= 1)) {
          h = hs * Math.min(1, grow);
          if (!(h > 1e-14 * Math.abs(t))) return false;
          continue;
        }
        [x, xs[6]] = [x5, x];  // accept: recycle the old state's storage
        k[0] = k[6];
        t = last ? times[i] : t + hs;
        h = last ? Math.max(h, hs * grow) : hs * grow;
      }
      sample(i, x);
    }
    return true;
  }

  const compiled = new WeakMap();

  function compile(spec) {
    let c = compiled.get(spec);
    if (!c) {
      /* eslint-disable no-new-func */
      const nl = spec.nonlinear;
      c = {
        linear: spec.linear.variants.map(v => new Function("p", v.code)),
        rhs: nl && new Function("x", "u", "p", nl.rhs),
        output: nl && new Function("x", "u", "p", nl.output),
        initial: nl && new Function("p", nl.initial),
        time: timeGrid(spec.t_final, spec.n_points),
      };
      compiled.set(spec, c);
    }
    return c;
  }

  /** Step response of one curve of a spec.
   * params: {name: value} (defaults fill the rest, the curve's overrides
   * win); amplitude in the input's unit (default: the spec's).  Returns
   * {time [s], y [output unit]} as Float64Arrays. */
  function stepResponse(spec, params, amplitude, curveIndex) {
    const code = compile(spec), curve = spec.curves[curveIndex || 0];
    const p = {};
    for (const s of spec.parameters) p[s.name] = s.default;
    Object.assign(p, params || {}, curve.overrides);
    const u = amplitude == null ? spec.amplitude.default : Number(amplitude);
    const time = code.time, count = time.length;
    if (curve.linear) {
      const key = spec.linear.allow_zero.filter(name => p[name] === 0).join(",");
      const abcd = code.linear[spec.linear.select[key]](p);
      return {time: time.slice(), y: linearResponse(abcd, u, spec.t_final / (count - 1), count)};
    }
    const [x0, u0] = code.initial(p), inputs = u0.slice(), y = new Float64Array(count);
    inputs[spec.nonlinear.input_index] += u;
    const ok = integrate(x => code.rhs(x, inputs, p), Float64Array.from(x0), time,
      (k, x) => { y[k] = code.output(x, inputs, p); });
    if (!ok) y.fill(NaN);
    return {time: time.slice(), y};
  }

  // ------------------------------------------------------------------ metrics
  const SETTLING_BAND = 0.02, RISE_LIMITS = [0.1, 0.9];

  function firstIndex(y, test) {
    for (let i = 0; i < y.length; i++) if (test(y[i])) return i;
    return 0;  // as numpy.argmax of an all-false array
  }

  /** Port of ee3002.metrics.step_metrics: same keys, same definitions. */
  function metrics(time, y) {
    const len = y.length, yf = y[len - 1], change = yf;
    let kPeak = 0, best = -Infinity, finite = true;
    for (let i = 0; i < len; i++) {
      const a = Math.abs(y[i]);
      if (!Number.isFinite(y[i])) finite = false;
      if (Number.isNaN(a)) { if (best === best) { kPeak = i; best = NaN; } } else if (a > best) { kPeak = i; best = a; }
    }
    const result = {final: yf, peak: y[kPeak], settled: false,
      rise_time: null, settling_time: null, overshoot: null};
    if (change === 0 || !finite) return result;
    const band = SETTLING_BAND * Math.abs(change);
    for (let i = len - Math.max(2, Math.floor(len / 10)); i < len; i++) {
      if (Math.abs(y[i] - yf) > band) return result;
    }
    const fraction = Array.from(y, v => v / change);
    const low = firstIndex(fraction, v => v >= RISE_LIMITS[0]);
    const high = firstIndex(fraction, v => v >= RISE_LIMITS[1]);
    let lastOut = -1;
    for (let i = 0; i < len; i++) if (Math.abs(y[i] - yf) > band) lastOut = i;
    const kSettle = lastOut < 0 ? 0 : Math.min(lastOut + 1, len - 1);
    result.settled = true;
    result.rise_time = time[high] - time[low];
    result.settling_time = time[kSettle] - time[0];
    result.overshoot = Math.max(0, Math.max.apply(null, fraction) - 1) * 100;
    return result;
  }

  // ----------------------------------------------------------------------- UI
  const SVG = "http://www.w3.org/2000/svg", W = 560, H = 330;
  const BOX = {left: 64, right: 16, top: 30, bottom: 46};
  const STEPS = 1000;  // slider positions
  const CSS = `
.ee3002-explorer{--ee-accent:#1f6fb4;--ee-c0:#1f77b4;--ee-c1:#d95f02;--ee-c2:#2ca02c;--ee-c3:#9467bd;
 max-width:46rem;margin:1em 0;padding:.75em 1em;border:1px solid rgba(127,127,127,.45);border-radius:.4em}
html[data-theme=dark] .ee3002-explorer{--ee-accent:#6cb4f0;--ee-c0:#5fb0ec;--ee-c1:#f28e2b;--ee-c2:#59c259;--ee-c3:#b89ae0;
 color-scheme:dark;background:var(--pst-color-on-background,#1e1e1e);color:var(--pst-color-text-base,#ced6dd)}
.ee3002-explorer .ee-title{font-weight:600;margin:0 0 .5em}
.ee3002-explorer .ee-controls{display:grid;grid-template-columns:max-content minmax(8em,1fr) minmax(8em,max-content);gap:.2em .8em;align-items:center}
.ee3002-explorer label{white-space:nowrap}
.ee3002-explorer input[type=range]{width:100%;margin:0;accent-color:var(--ee-accent)}
.ee3002-explorer input:focus-visible,.ee3002-explorer button:focus-visible{outline:2px solid var(--ee-accent);outline-offset:2px}
.ee3002-explorer output{font-variant-numeric:tabular-nums;white-space:nowrap}
.ee3002-explorer button{font:inherit;margin:.5em 0 0;padding:.15em .9em;color:inherit;background:transparent;border:1px solid currentColor;border-radius:.3em;cursor:pointer}
.ee3002-explorer svg{display:block;width:100%;height:auto;margin-top:.5em}
.ee3002-explorer svg text{fill:currentColor;font-size:13px}
.ee3002-explorer .ee-axis{stroke:currentColor;fill:none}
.ee3002-explorer .ee-grid{stroke:currentColor;stroke-opacity:.15}
.ee3002-explorer .ee-curve{fill:none;stroke-width:2;stroke-linejoin:round}
.ee3002-explorer .ee-c0{stroke:var(--ee-c0)}.ee3002-explorer .ee-c1{stroke:var(--ee-c1);stroke-dasharray:8 4}
.ee3002-explorer .ee-c2{stroke:var(--ee-c2);stroke-dasharray:2 3}.ee3002-explorer .ee-c3{stroke:var(--ee-c3);stroke-dasharray:9 3 2 3}
.ee3002-explorer .ee-metrics{margin:.5em 0 0;padding-left:1.2em}`;

  function fmt(v) {
    if (v === 0) return "0";
    if (!Number.isFinite(v)) return String(v);
    const a = Math.abs(v);
    if (a >= 1e-3 && a < 1e5) return String(Number(v.toPrecision(3)));
    return v.toExponential(2).replace(/\.?0+e/, "e").replace("e+", "e");
  }

  function niceStep(span) {
    const p = Math.pow(10, Math.floor(Math.log10(span))), f = span / p;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
  }

  function superscript(n) {
    return String(n).replace(/[-0-9]/g, c => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)]);
  }

  function el(doc, tag, attrs, children, ns) {
    const e = ns ? doc.createElementNS(ns, tag) : doc.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    for (const c of children || []) e.append(c);
    return e;
  }

  function symbolNodes(doc, symbol, ns) {
    // [base, subscript] as text plus <sub> (HTML) or a shifted <tspan> (SVG)
    const [base, sub] = symbol;
    if (!sub) return [base];
    if (!ns) return [base, el(doc, "sub", {}, [sub])];
    return [base, el(doc, "tspan", {"baseline-shift": "sub", "font-size": "10px"}, [sub], ns),
      el(doc, "tspan", {"baseline-shift": "0"}, ["\u200b"], ns)];
  }

  // Slider positions 0..STEPS, as ee3002.explorer.slider_positions: "linear",
  // "log" (log10 of the value) or "log0" (0 at position 0, then log10 from
  // min_positive at position 1 to max).
  function toValue(s, pos) {
    if (pos <= 0) return s.min;
    if (pos >= STEPS) return s.max;
    const lg = Math.log10;
    if (s.scale === "log") return Math.pow(10, lg(s.min) + (pos / STEPS) * (lg(s.max) - lg(s.min)));
    if (s.scale === "log0") {
      const g = (pos - 1) / (STEPS - 1);
      return Math.pow(10, lg(s.min_positive) + g * (lg(s.max) - lg(s.min_positive)));
    }
    return s.min + (pos / STEPS) * (s.max - s.min);
  }

  function toPosition(s, v) {
    const lg = Math.log10, clamp = f => Math.min(1, Math.max(0, f));
    if (s.scale === "log") return Math.round(clamp((lg(v) - lg(s.min)) / (lg(s.max) - lg(s.min))) * STEPS);
    if (s.scale === "log0") {
      if (v <= 0) return 0;
      return 1 + Math.round(clamp((lg(v) - lg(s.min_positive)) / (lg(s.max) - lg(s.min_positive))) * (STEPS - 1));
    }
    return Math.round(clamp((v - s.min) / (s.max - s.min)) * STEPS);
  }

  let mounted = 0;

  /** Build the explorer UI for spec inside element (its content is
   * replaced); returns {update, reset, values}, values() giving
   * {params, amplitude}. */
  function mount(element, spec) {
    const doc = element.ownerDocument;
    if (!doc.getElementById("ee3002-explorer-style")) {
      doc.head.append(el(doc, "style", {id: "ee3002-explorer-style"}, [CSS]));
    }
    const uid = (element.id || "ee3002-explorer") + "-" + (++mounted);
    element.classList.add("ee3002-explorer");
    element.textContent = "";
    const out = spec.output, inp = spec.input, unit = u => (u ? " [" + u + "]" : "");
    element.append(el(doc, "p", {class: "ee-title"},
      [spec.title + ": step response of the " + out.description + " to a step in the " + inp.description]));

    const sliders = spec.parameters.concat([Object.assign({}, spec.amplitude, {amplitude: true})]);
    const values = [], inputs = [], readouts = [], nParams = spec.parameters.length;
    const controls = el(doc, "div", {class: "ee-controls", role: "group", "aria-label": "parameters"});
    sliders.forEach((s, i) => {
      const id = uid + "-" + i;
      const label = el(doc, "label", {for: id, title: s.description},
        (s.amplitude ? ["step "] : []).concat(symbolNodes(doc, s.symbol), [unit(s.unit)]));
      const input = el(doc, "input", {type: "range", id, min: 0, max: STEPS, step: 1,
        "aria-describedby": id + "-out"});
      const readout = el(doc, "output", {id: id + "-out", for: id});
      input.addEventListener("input", () => {
        values[i] = toValue(s, Number(input.value));
        show(i);
        update();
      });
      inputs.push(input);
      readouts.push(readout);
      controls.append(label, input, readout);
    });
    function show(i) {
      const s = sliders[i], text = fmt(values[i]) + (s.unit ? " " + s.unit : "");
      readouts[i].textContent = text;
      inputs[i].setAttribute("aria-valuetext", text);
    }
    const resetButton = el(doc, "button", {type: "button"}, ["Reset"]);
    resetButton.addEventListener("click", reset);

    const time = compile(spec).time, tf = spec.t_final;
    const tScale = tf <= 5e-5 ? 1e6 : tf <= 0.05 ? 1e3 : 1;
    const tUnit = {1: "s", 1e3: "ms", 1e6: "µs"}[tScale];
    const svg = el(doc, "svg", {viewBox: `0 0 ${W} ${H}`, role: "img",
      "aria-label": `Plot of ${out.name}${unit(out.unit)} against time t [${tUnit}]; key numbers below`},
      [], SVG);
    const axes = el(doc, "g", {}, [], SVG);
    const legend = el(doc, "g", {}, [], SVG);
    svg.append(axes, legend);
    let legendX = BOX.left;
    const lines = spec.curves.map((c, i) => {
      const cls = "ee-curve ee-c" + (i % 4);
      legend.append(el(doc, "line", {class: cls, x1: legendX, x2: legendX + 24, y1: 12, y2: 12}, [], SVG),
        el(doc, "text", {x: legendX + 30, y: 16}, [c.label], SVG));
      legendX += 48 + 7 * c.label.length;
      return el(doc, "polyline", {class: cls}, [], SVG);
    });
    svg.append.apply(svg, lines);
    const text = el(doc, "ul", {class: "ee-metrics", "aria-live": "polite"});
    element.append(controls, resetButton, svg, text);

    let axesKey = "";

    function drawAxes(lo, hi, step) {
      const key = [lo, hi, step].join();
      if (key === axesKey) return;
      axesKey = key;
      axes.textContent = "";
      const x0 = BOX.left, x1 = W - BOX.right, y0 = H - BOX.bottom, y1 = BOX.top;
      const big = Math.max(Math.abs(lo), Math.abs(hi));
      const exp = big < 1e-2 || big >= 1e4 ? 3 * Math.floor(Math.log10(big) / 3) : 0;
      const yDecimals = Math.max(0, -Math.floor(Math.log10(step / Math.pow(10, exp)) + 1e-9));
      for (let v = lo, k = 0; v <= hi + step / 2; v = lo + (++k) * step) {
        const y = y0 - (v - lo) / (hi - lo) * (y0 - y1);
        axes.append(el(doc, "line", {class: "ee-grid", x1: x0, x2: x1, y1: y, y2: y}, [], SVG),
          el(doc, "text", {x: x0 - 6, y: y + 4, "text-anchor": "end"},
            [(v / Math.pow(10, exp)).toFixed(yDecimals).replace(/^-(0\.?0*)$/, "$1")], SVG));
      }
      const tStep = niceStep(tf * tScale / 5);
      const tDecimals = Math.max(0, -Math.floor(Math.log10(tStep) + 1e-9));
      for (let v = 0, k = 0; v <= tf * tScale * (1 + 1e-9); v = (++k) * tStep) {
        const x = x0 + v / (tf * tScale) * (x1 - x0);
        axes.append(el(doc, "line", {class: "ee-grid", x1: x, x2: x, y1: y0, y2: y1}, [], SVG),
          el(doc, "text", {x, y: y0 + 16, "text-anchor": "middle"}, [v.toFixed(tDecimals)], SVG));
      }
      axes.append(el(doc, "rect", {class: "ee-axis", x: x0, y: y1, width: x1 - x0, height: y0 - y1}, [], SVG),
        el(doc, "text", {x: (x0 + x1) / 2, y: H - 6, "text-anchor": "middle"}, [`time t [${tUnit}]`], SVG),
        el(doc, "text", {transform: `translate(14 ${(y0 + y1) / 2}) rotate(-90)`, "text-anchor": "middle"},
          symbolNodes(doc, out.symbol, SVG).concat(
            [" [" + (exp ? "×10" + superscript(exp) + (out.unit ? " " : "") : "") + out.unit + "]"]), SVG));
    }

    function update() {
      const {params, amplitude} = current();
      const ys = spec.curves.map((c, i) => stepResponse(spec, params, amplitude, i).y);
      let lo = 0, hi = 0;
      for (const y of ys) for (const v of y) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
      if (hi - lo === 0) { hi = 1; lo = -1; }
      const step = niceStep((hi - lo) / 5);
      lo = Math.floor(lo / step + 1e-9) * step;
      hi = Math.ceil(hi / step - 1e-9) * step;
      drawAxes(lo, hi, step);
      const sx = (W - BOX.left - BOX.right) / tf, sy = (H - BOX.top - BOX.bottom) / (hi - lo);
      const items = [];
      ys.forEach((y, i) => {
        const pts = new Array(y.length);
        for (let k = 0; k < y.length; k++) {
          const v = Number.isFinite(y[k]) ? Math.min(hi, Math.max(lo, y[k])) : lo;
          pts[k] = Math.round((BOX.left + time[k] * sx) * 10) / 10 + "," +
            Math.round((H - BOX.bottom - (v - lo) * sy) * 10) / 10;
        }
        lines[i].setAttribute("points", pts.join(" "));
        const m = metrics(time, y), u = out.unit ? " " + out.unit : "";
        items.push(spec.curves[i].label + ": " + (!Number.isFinite(m.final)
          ? "no result (the numbers overflowed or the integration did not finish)"
          : m.settled
          ? `steady state ${fmt(m.final)}${u}, rise time ${fmt(m.rise_time)} s, ` +
            `settling time (2 %) ${fmt(m.settling_time)} s, overshoot ${fmt(m.overshoot)} %`
          : `not settled within t_final (integrating or undamped): ` +
            `t_final = ${fmt(tf)} s, last sample ${fmt(m.final)}${u}, peak ${fmt(m.peak)}${u}`));
      });
      items.forEach((s, i) => {
        const li = text.children[i] || text.appendChild(el(doc, "li"));
        if (li.textContent !== s) li.textContent = s;
      });
    }

    function reset() {
      sliders.forEach((s, i) => {
        values[i] = s.default;
        inputs[i].value = toPosition(s, s.default);
        show(i);
      });
      update();
    }

    function current() {
      const params = {};
      spec.parameters.forEach((s, i) => { params[s.name] = values[i]; });
      return {params, amplitude: values[nParams]};
    }

    reset();
    return {update, reset, values: current};
  }

  const api = {mount, stepResponse, metrics, expm, toValue, toPosition};
  if (typeof module === "object" && module.exports) module.exports = api;
  if (typeof window !== "undefined") window.ee3002Explorer = api;
})();
