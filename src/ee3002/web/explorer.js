/* ee3002 in-page step-response explorer: a dependency-free runtime (ES2017).
 *
 * A spec (python's ee3002.web.explorer_spec: the UI-neutral description of
 * ee3002.explorer_description plus numerics) carries the sliders and the
 * model's numerics as JavaScript source printed by sympy.  This file
 * evaluates it: linear curves exactly, by the matrix exponential of
 * [[A, B u], [0, 0]] dt (Pade 13, scaling and squaring, as python's);
 * nonlinear curves by an adaptive Dormand-Prince 8(5,3) integrator (as
 * python's); poles and zeros as the eigenvalues of companion matrices
 * (balancing, then Hessenberg QR: EISPACK's hqr); key numbers, the time
 * window and the words by ports of ee3002.metrics and
 * ee3002.explorer_description.  mount() builds the sliders, canvas plots
 * (step responses, a log-polar pole-zero map, a Bode view) and the key
 * numbers as text and as data-key elements.  No network, no fonts, no
 * libraries.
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
  let lastGrid = null;
  function timeGrid(tFinal, count) {
    // numpy.linspace(0, tFinal, count), bit for bit; the last one is kept
    // and returned again (nothing writes to a time grid)
    if (lastGrid && lastGrid[0] === tFinal && lastGrid[1].length === count) return lastGrid[1];
    const step = tFinal / (count - 1), t = new Float64Array(count);
    lastGrid = [tFinal, t];
    for (let k = 0; k < count; k++) t[k] = k * step;
    t[count - 1] = tFinal;
    return t;
  }


  // Dormand-Prince 8(5,3) (Hairer, Norsett and Wanner, Solving Ordinary
  // Differential Equations I, II.10).  Its tableau comes with the spec
  // (spec.nonlinear.tableau), python's own (ee3002.integrate, scipy's
  // DOP853): a[s - 1] combines the stages before stage s, its last row is
  // the 8th-order solution; e5 and e3 give the 5th- and 3rd-order error
  // estimates.
  // Far below what the plot shows (1e-4) and than agreement with python
  // needs (1e-6; python's tolerances: rtol 1e-11, atol 1e-14).
  const RTOL = 1e-9, ATOL = 1e-12;

  /** Source of one DOP853 step attempt for n states: the tableau's non-zero
   * coefficients written out as literals (twice as fast as loops over it).
   * k holds 13 stages of n derivatives, k[0..n) = rhs(x) on entry; the
   * function writes the stages and the new state xn and returns the error
   * norm (scipy's: the 5th-order estimate damped by the 3rd-order one). */
  function stepSource(n, tableau) {
    const sum = (coefs, m) => coefs.map((a, j) => (a ? `${a} * k[${j * n + m}]` : ""))
      .filter(Boolean).join(" + ");
    let src = "";
    tableau.a.forEach((row, i) => {
      const s = i + 1, into = s < 12 ? "stage" : "xn";
      for (let m = 0; m < n; m++) src += `${into}[${m}] = x[${m}] + h * (${sum(row, m)});\n`;
      src += `rhs(${into}, c, k, ${s * n});\n`;  // stage 12 is rhs(xn), the next step's first
    });
    src += "let e5 = 0, e3 = 0, scale, d5, d3;\n";
    for (let m = 0; m < n; m++) {
      src += `scale = ${ATOL} + ${RTOL} * Math.max(Math.abs(x[${m}]), Math.abs(xn[${m}]));\n` +
        `d5 = (${sum(tableau.e5, m)}) / scale;\nd3 = (${sum(tableau.e3, m)}) / scale;\n` +
        "e5 += d5 * d5;\ne3 += d3 * d3;\n";
    }
    return src + `return e5 === 0 && e3 === 0 ? 0 : h * e5 / Math.sqrt((e5 + 0.01 * e3) * ${n});`;
  }

  /** Integrate the autonomous x' = rhs(x, c) from x0 through the sample
   * times, calling sample(k, x) at each; adaptive DOP853 with every step
   * ending on a sample (as python's, so samples are never interpolated).
   * False if the step size collapsed or the step budget ran out. */
  function integrate(code, c, x0, times, sample) {
    const n = x0.length, k = new Float64Array(13 * n), stage = new Float64Array(n);
    let x = Float64Array.from(x0), xn = new Float64Array(n);
    let t = times[0], h = (times[1] - times[0]) / 4, budget = 1e6;
    code.rhs(x, c, k, 0);
    sample(0, x);
    for (let i = 1; i < times.length; i++) {
      const ti = times[i];
      while (t < ti) {
        const last = t + h >= ti, hs = last ? ti - t : h;
        const err = code.step(code.rhs, c, x, xn, stage, k, hs);
        // err^(-1/8) by square roots: Math.pow took a sixth of the time
        const factor = 0.9 / Math.sqrt(Math.sqrt(Math.sqrt(err)));
        if (--budget < 0) return false;
        // rejected (or NaN): shrink and retry
        if (!(err <= 1)) {
          h = hs * (Number.isFinite(err) ? Math.max(0.2, factor) : 0.2);
          if (!(h > 1e-14 * Math.max(Math.abs(t), Math.abs(ti)))) return false;
          continue;
        }
        const grow = err === 0 ? 10 : Math.min(10, factor);
        const old = x;
        x = xn;
        xn = old;
        for (let j = 0; j < n; j++) k[j] = k[12 * n + j];
        t = last ? ti : t + hs;
        h = last ? Math.max(h, hs * grow) : hs * grow;
      }
      // stopped by the caller
      if (sample(i, x) === false) return true;
    }
    return true;
  }


  /** States' step response: x(k dt) for the constant input B u, exactly,
   * through exp([[A, B u], [0, 0]] dt); returns y[o][k] = C_o x + D_o u. */
  function linearResponses(abcd, u, dt, count) {
    const [A, B, C, D] = abcd, n = A.length, k = C.length;
    const ys = Array.from({length: k}, () => new Float64Array(count));
    const du = D.map(row => row.reduce((s, d, j) => s + d * u[j], 0));
    if (n === 0) { ys.forEach((y, o) => y.fill(du[o])); return ys; }
    const m = n + 1, M = new Float64Array(m * m);
    for (let i = 0; i < n; i++) {
      let bu = 0;
      for (let j = 0; j < u.length; j++) bu += B[i][j] * u[j];
      for (let j = 0; j < n; j++) M[i * m + j] = A[i][j] * dt;
      M[i * m + n] = bu * dt;
    }
    const E = expm(M, m);
    let x = new Float64Array(n), next = new Float64Array(n);
    for (let o = 0; o < k; o++) ys[o][0] = du[o];
    for (let t = 1; t < count; t++) {
      for (let i = 0; i < n; i++) {
        let s = E[i * m + n];
        for (let j = 0; j < n; j++) s += E[i * m + j] * x[j];
        next[i] = s;
      }
      const swap = x;
      x = next;
      next = swap;
      for (let o = 0; o < k; o++) {
        let s = du[o];
        const c = C[o];
        for (let i = 0; i < n; i++) s += c[i] * x[i];
        ys[o][t] = s;
      }
    }
    return ys;
  }

  // ------------------------------------------------------ polynomial roots
  /** Eigenvalues of an upper Hessenberg matrix (a[1..n][1..n], overwritten)
   * by the shifted QR algorithm (EISPACK hqr; Numerical Recipes 11.6).
   * Returns [[re, im], ...] or null if it does not converge. */
  function hqr(a, n) {
    const out = [];
    let anorm = 0, nn = n, t = 0, p = 0, q = 0, r = 0, s = 0, w = 0, x = 0, y = 0, z = 0;
    for (let i = 1; i <= n; i++) for (let j = Math.max(i - 1, 1); j <= n; j++) anorm += Math.abs(a[i][j]);
    while (nn >= 1) {
      let its = 0, l;
      do {
        for (l = nn; l >= 2; l--) {
          s = Math.abs(a[l - 1][l - 1]) + Math.abs(a[l][l]);
          if (s === 0) s = anorm;
          if (Math.abs(a[l][l - 1]) + s === s) { a[l][l - 1] = 0; break; }
        }
        x = a[nn][nn];
        if (l === nn) {
          out.push([x + t, 0]);
          nn--;
        } else {
          y = a[nn - 1][nn - 1];
          w = a[nn][nn - 1] * a[nn - 1][nn];
          if (l === nn - 1) {
            p = 0.5 * (y - x);
            q = p * p + w;
            z = Math.sqrt(Math.abs(q));
            x += t;
            if (q >= 0) {
              z = p + (p >= 0 ? Math.abs(z) : -Math.abs(z));
              out.push([x + z, 0], [z ? x - w / z : x + z, 0]);
            } else {
              out.push([x + p, z], [x + p, -z]);
            }
            nn -= 2;
          } else {
            if (its === 60) return null;
            if (its === 10 || its === 20) {
              t += x;
              for (let i = 1; i <= nn; i++) a[i][i] -= x;
              s = Math.abs(a[nn][nn - 1]) + Math.abs(a[nn - 1][nn - 2]);
              y = x = 0.75 * s;
              w = -0.4375 * s * s;
            }
            ++its;
            let m;
            for (m = nn - 2; m >= l; m--) {
              z = a[m][m];
              r = x - z;
              s = y - z;
              p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
              q = a[m + 1][m + 1] - z - r - s;
              r = a[m + 2][m + 1];
              s = Math.abs(p) + Math.abs(q) + Math.abs(r);
              p /= s; q /= s; r /= s;
              if (m === l) break;
              const u = Math.abs(a[m][m - 1]) * (Math.abs(q) + Math.abs(r));
              const v = Math.abs(p) * (Math.abs(a[m - 1][m - 1]) + Math.abs(z) + Math.abs(a[m + 1][m + 1]));
              if (u + v === v) break;
            }
            for (let i = m + 2; i <= nn; i++) {
              a[i][i - 2] = 0;
              if (i !== m + 2) a[i][i - 3] = 0;
            }
            for (let k = m; k <= nn - 1; k++) {
              if (k !== m) {
                p = a[k][k - 1];
                q = a[k + 1][k - 1];
                r = k !== nn - 1 ? a[k + 2][k - 1] : 0;
                if ((x = Math.abs(p) + Math.abs(q) + Math.abs(r)) !== 0) { p /= x; q /= x; r /= x; }
              }
              const norm = Math.sqrt(p * p + q * q + r * r);
              if ((s = p >= 0 ? norm : -norm) !== 0) {
                if (k === m) {
                  if (l !== m) a[k][k - 1] = -a[k][k - 1];
                } else a[k][k - 1] = -s * x;
                p += s;
                x = p / s; y = q / s; z = r / s; q /= p; r /= p;
                for (let j = k; j <= nn; j++) {
                  p = a[k][j] + q * a[k + 1][j];
                  if (k !== nn - 1) { p += r * a[k + 2][j]; a[k + 2][j] -= p * z; }
                  a[k + 1][j] -= p * y;
                  a[k][j] -= p * x;
                }
                const mmin = nn < k + 3 ? nn : k + 3;
                for (let i = l; i <= mmin; i++) {
                  p = x * a[i][k] + y * a[i][k + 1];
                  if (k !== nn - 1) { p += z * a[i][k + 2]; a[i][k + 2] -= p * r; }
                  a[i][k + 1] -= p * q;
                  a[i][k] -= p;
                }
              }
            }
          }
        }
      } while (l < nn - 1);
    }
    return out;
  }

  // Roots found, by coefficients (at most 65 kept): a model's outputs share
  // their denominator, and a move changes few of a spec's polynomials.
  const rootsFound = new Map();
  /** Roots of c[0] s^n + ... + c[n] as [[re, im], ...], as numpy.roots:
   * trailing zero coefficients give roots at 0, the rest are the
   * eigenvalues of the balanced companion matrix. */
  function roots(coeffs) {
    const key = coeffs.join();
    let found = rootsFound.get(key);
    if (!found) {
      if (rootsFound.size > 64) rootsFound.clear();
      rootsFound.set(key, found = polynomialRoots(coeffs));
    }
    return found.map(p => p.slice());
  }
  function polynomialRoots(coeffs) {
    let c = Array.from(coeffs, Number), lead = 0;
    while (lead < c.length && c[lead] === 0) lead++;
    c = c.slice(lead);
    const result = [];
    while (c.length > 1 && c[c.length - 1] === 0) { c.pop(); result.push([0, 0]); }
    const n = c.length - 1;
    if (n < 1) return result;
    const flat = new Float64Array(n * n);
    for (let j = 0; j < n; j++) flat[j] = -c[j + 1] / c[0];
    for (let i = 1; i < n; i++) flat[i * n + i - 1] = 1;
    balance(flat, n);
    const a = Array.from({length: n + 1}, (_, i) => {
      const row = new Float64Array(n + 1);
      if (i) for (let j = 1; j <= n; j++) row[j] = flat[(i - 1) * n + j - 1];
      return row;
    });
    const eig = hqr(a, n) || Array.from({length: n}, () => [NaN, NaN]);
    return result.concat(eig);
  }

  // ----------------------------------------------- key numbers (ee3002.metrics)
  const SETTLING_BAND = 0.02, RISE_LIMITS = [0.1, 0.9], POLE_TOLERANCE = 1e-9, OVERSHOOT_FLOOR = 1e-6;
  const size = p => Math.hypot(p[0], p[1]);
  const poleTolerance = ps => POLE_TOLERANCE * ps.reduce((m, p) => Math.max(m, size(p)), 0);
  const sortPoles = ps => ps.slice().sort((a, b) => size(a) - size(b) || a[1] - b[1]);
  const atZero = (ps, eps) => ps.filter(p => size(p) <= eps).length;

  /** A transfer function {num, den, poles, zeros} from its coefficients,
   * the denominator made monic (as ee3002's Model.tf). */
  function transfer(numDen) {
    let [num, den] = numDen;
    const lead = den[0];
    num = num.map(v => v / lead);
    den = den.map(v => v / lead);
    return {num, den, poles: roots(den), zeros: roots(num)};
  }

  const dcOf = g => g.num[g.num.length - 1] / g.den[g.den.length - 1];

  /** control.step_info's rise time, settling time and overshoot with the
   * final value given (NaN where it gives NaN). */
  function stepInfo(time, y, final) {
    const sgn = Math.sign(final), len = y.length, nan = {rise: NaN, settle: NaN, overshoot: NaN};
    let low = -1, high = -1, lastOut = -1, top = -Infinity;
    for (let k = 0; k < len; k++) {
      if (low < 0 && sgn * (y[k] - RISE_LIMITS[0] * final) >= 0) low = k;
      if (high < 0 && sgn * (y[k] - RISE_LIMITS[1] * final) >= 0) high = k;
      if (Math.abs(y[k] / final - 1) >= SETTLING_BAND) lastOut = k;
      if (sgn * y[k] > top) top = sgn * y[k];
    }
    if (low < 0 || high < 0) return nan;
    const settled = lastOut + 1, dy = Math.abs(top) - Math.abs(final);
    return {rise: time[high] - time[low], settle: settled < len ? time[settled] : NaN,
      overshoot: dy > 0 ? Math.abs(100 * dy / final) : 0};
  }

  /** Port of ee3002.metrics.key_numbers; systems: [{input, tf}] main first. */
  function keyNumbers(time, y, systems, steps, rails, stopped) {
    const active = systems.filter(s => steps[s.input] !== 0);
    const use = active.length ? active : systems.slice(0, 1);
    const poles = sortPoles([].concat(...use.map(s => s.tf.poles)));
    const main = systems[0].tf, dc = dcOf(main);
    const r = {behaviour: "flat", steady_state: null, settled: null, rise_time: null,
      settling_time: null, overshoot: null, peak: null, peak_time: null, jump: null,
      dc_gain: Number.isFinite(dc) ? dc : null, poles, zeros: sortPoles(main.zeros),
      final_rate: null, rate_order: null, frequency: null, saturated: false,
      saturation_time: null, stop_time: stopped === undefined ? null : stopped, t_final: time[time.length - 1]};
    const finite = y.every(Number.isFinite);
    if (!active.length || (finite && y.every(v => v === 0))) return r;
    if (finite) {
      let k = 0;
      for (let i = 1; i < y.length; i++) if (Math.abs(y[i]) > Math.abs(y[k])) k = i;
      r.peak = y[k]; r.peak_time = time[k]; r.jump = y[0] !== 0 ? y[0] : null;
    }
    const eps = poleTolerance(poles);
    if (rails) {
      const k = y.findIndex(v => v <= rails[0] || v >= rails[1]);
      if (k >= 0) { r.saturated = true; r.saturation_time = time[k]; }
    }
    const steady = () => active.reduce((s, a) => s + steps[a.input] * dcOf(a.tf), 0);
    const undamped = poles.filter(p => Math.abs(p[0]) <= eps && eps < Math.abs(p[1]));
    if (!poles.length) {
      Object.assign(r, {behaviour: "static", settled: true, steady_state: steady()});
    } else if (poles.some(p => p[0] > eps)) {
      Object.assign(r, {behaviour: "unstable", settled: false});
    } else if (undamped.length) {
      Object.assign(r, {behaviour: "oscillates", settled: false,
        frequency: Math.min(...undamped.map(p => Math.abs(p[1])))});
    } else if (atZero(poles, eps)) {
      const order = Math.max(...active.map(a => atZero(a.tf.poles, eps)));
      let rate = 0;
      for (const a of active) {
        if (atZero(a.tf.poles, eps) !== order) continue;
        const {num, den} = a.tf;
        rate += steps[a.input] * num[num.length - 1] / den[den.length - 1 - order];
      }
      Object.assign(r, {behaviour: "grows", settled: false, final_rate: rate, rate_order: order});
    } else {
      const final = steady();
      Object.assign(r, {behaviour: "settles", steady_state: final});
      if (final !== 0 && finite) {
        const info = stepInfo(time, y, final);
        r.settled = Number.isFinite(info.settle);
        r.rise_time = Number.isFinite(info.rise) ? info.rise : null;
        r.settling_time = r.settled ? info.settle : null;
        r.overshoot = Number.isFinite(info.overshoot) ? (info.overshoot < OVERSHOOT_FLOOR ? 0 : info.overshoot) : null;
      } else r.settled = true;
    }
    if (r.saturated) {
      const ss = r.steady_state, rate = r.final_rate;
      if ((ss !== null && !(rails[0] < ss && ss < rails[1])) || (rate !== null && rate !== 0)) {
        Object.assign(r, {behaviour: "saturates", steady_state: (ss !== null ? ss : rate) > 0 ? rails[1] : rails[0],
          settled: null, rise_time: null, settling_time: null, overshoot: null});
      }
    }
    return r;
  }

  // ------------------------------------ the window (ee3002.explorer_description)
  function niceCeil(x) {
    x *= 1 - 1e-9;
    const e = Math.floor(Math.log10(x));
    for (const m of [1, 2, 5, 10]) if (m * Math.pow(10, e) >= x) return Number((m * Math.pow(10, e)).toPrecision(12));
    return Number(Math.pow(10, e + 1).toPrecision(12));
  }

  function timeWindow(poles, modelT) {
    const eps = poleTolerance(poles);
    if (poles.some(p => p[0] > eps)) return modelT;
    const spans = poles.filter(p => p[0] < -eps).map(p => 6 / -p[0])
      .concat(poles.filter(p => Math.abs(p[0]) <= eps && Math.abs(p[1]) > eps).map(p => 4 * 2 * Math.PI / Math.abs(p[1])));
    return spans.length ? niceCeil(Math.max(...spans)) : modelT;
  }

  const compiled = new WeakMap();

  function compile(spec) {
    let c = compiled.get(spec);
    if (!c) {
      /* eslint-disable no-new-func */
      const nl = spec.nonlinear, tf = {};
      for (const key in spec.tf.code) tf[key] = new Function("p", spec.tf.code[key]);
      c = {
        linear: spec.linear.variants.map(v => new Function("p", v.code)),
        tf,
        constants: nl && new Function("u", "p", nl.constants),
        rhs: nl && new Function("x", "c", "out", "o", nl.rhs),
        // one per spec, so that its calls of rhs stay monomorphic (inlined)
        step: nl && new Function("rhs", "c", "x", "xn", "stage", "k", "h", stepSource(nl.n_states, nl.tableau)),
        outputs: nl && new Function("x", "u", "p", nl.outputs),
        initial: nl && new Function("p", nl.initial),
      };
      compiled.set(spec, c);
    }
    return c;
  }

  /** Slider values (parameters and steps by name, "tied") -> parameter values. */
  function parameterValues(spec, values) {
    const p = {};
    for (const s of spec.sliders) if (s.kind === "parameter") p[s.name] = s.name in values ? Number(values[s.name]) : s.default;
    if (spec.tie && values.tied !== false) p[spec.tie[1]] = p[spec.tie[0]];
    return p;
  }

  /** Everything a view shows at the given slider values (port of
   * ee3002.explorer.evaluate): {time, y[curve][output], numbers[curve][output],
   * systems[curve][output], t_final}. */
  function evaluate(spec, values, span) {
    values = values || {};
    const code = compile(spec), params = parameterValues(spec, values);
    const steps = {};
    for (const s of spec.sliders) if (s.kind === "step") steps[s.name] = s.name in values ? Number(values[s.name]) : s.default;
    const inputs = spec.inputs.map(i => i.name), u = inputs.map(n => steps[n]);
    const windows = [], systems = spec.curves.map(curve => {
      const p = Object.assign({}, params, curve.overrides);
      const key = spec.tf.allow_zero.filter(n => p[n] === 0).join(",");
      return code.tf[key](p).map(perInput => {
        const pairs = perInput.map((nd, i) => ({input: inputs[i], tf: transfer(nd)}));
        const act = pairs.filter(s => steps[s.input] !== 0);
        windows.push(timeWindow([].concat(...(act.length ? act : pairs.slice(0, 1)).map(s => s.tf.poles)), spec.model_t_final));
        return pairs;
      });
    });
    const tFinal = span || spec.t_final || Math.max(...windows), count = spec.n_points;
    const time = timeGrid(tFinal, count), dt = tFinal / (count - 1);
    const stops = spec.curves.map(() => null);
    const y = spec.curves.map((curve, ci) => {
      const p = Object.assign({}, params, curve.overrides);
      let ys;
      if (curve.linear) {
        const key = spec.linear.allow_zero.filter(n => p[n] === 0).join(",");
        ys = linearResponses(code.linear[spec.linear.select[key]](p), u, dt, count);
      } else {
        const [x0, u0] = code.initial(p), inp = u0.slice();
        inp[spec.nonlinear.input_index] += u[0];
        ys = spec.outputs.map(() => new Float64Array(count).fill(NaN));
        // the model's stop (the pendulum over the top): NaN from the first
        // sample past the bound, as python's
        const si = spec.stop ? spec.outputs.findIndex(o => o.name === spec.stop.output) : -1;
        let at = null;
        const ok = integrate(code, code.constants(inp, p), x0, time, (k, x) => {
          const o = code.outputs(x, inp, p);
          if (si >= 0 && Math.abs(o[si]) >= spec.stop.bound) { at = k; return false; }
          for (let j = 0; j < ys.length; j++) ys[j][k] = o[j];
        });
        if (!ok) ys.forEach(a => a.fill(NaN));
        stops[ci] = at === null ? null : time[at];
      }
      spec.outputs.forEach((o, j) => {
        const rail = spec.rails[o.name];
        if (rail) for (let k = 0; k < count; k++) ys[j][k] = Math.min(rail[1], Math.max(rail[0], ys[j][k]));
      });
      return ys;
    });
    const numbers = y.map((ys, ci) => ys.map((yo, j) => keyNumbers(time, yo, systems[ci][j], steps, spec.rails[spec.outputs[j].name], stops[ci])));
    return {time, y, numbers, systems, t_final: tFinal};
  }

  // --------------------------------------------- words (ee3002.explorer_description)
  const PREFIXES = {"-4": "p", "-3": "n", "-2": "µ", "-1": "m", "0": "", "1": "k", "2": "M", "3": "G"};
  const superscript = n => String(n).replace(/[-0-9]/g, c => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)]);
  const minus = t => t.replace(/-/g, "−");

  function gfmt(v, digits) {
    // python's f"{v:.{digits}g}"
    if (v === 0) return "0";
    const e = Math.floor(Math.log10(Math.abs(Number(v.toPrecision(digits)))));
    if (e < -4 || e >= digits) {
      const [m, x] = v.toExponential(digits - 1).split("e");
      return m.replace(/\.?0+$/, "") + "e" + (x[0] === "-" ? "-" : "+") + String(Math.abs(Number(x))).padStart(2, "0");
    }
    const d = Math.max(0, digits - 1 - e), f = Math.pow(10, d), scaled = v * f;
    // an exact tie rounds to even, as python (toFixed rounds it up); with at
    // most 10 binary fraction digits, v * f is exact and the test is sound
    if (Number.isInteger(v * 1024) && !Number.isInteger(scaled) && Number.isInteger(2 * scaled)) {
      const down = Math.floor(scaled), n = down % 2 === 0 ? down : down + 1;
      return String(Number((n / f).toFixed(d)));
    }
    return String(Number(v.toFixed(d)));
  }

  /** Port of ee3002.explorer_description.engineering. */
  function engineering(value, unit, digits) {
    unit = unit || ""; digits = digits || 3;
    const space = unit ? " " : "";
    if (value === 0 || !Number.isFinite(value)) {
      const text = value === 0 ? "0" : value === Infinity ? "∞" : value === -Infinity ? "−∞" : "—";
      return text + space + unit;
    }
    const power = Math.floor(Math.log10(Math.abs(Number(Math.abs(value).toExponential(digits - 1)))));
    const group = Math.floor(power / 3);
    const prefixed = !!unit && !/^(kg|%|°)/.test(unit) && String(group) in PREFIXES;
    let mantissa, suffix;
    if (prefixed) { mantissa = value / Math.pow(10, 3 * group); suffix = " " + PREFIXES[group] + unit; }
    else if (power >= -3 && power < 4) { mantissa = value; suffix = space + unit; }
    else { mantissa = value / Math.pow(10, 3 * group); suffix = " × 10" + superscript(3 * group) + space + unit; }
    const text = Math.abs(mantissa) < Math.pow(10, digits) ? gfmt(mantissa, digits) : mantissa.toFixed(0);
    if (text.includes("e")) return engineering(Number(value.toExponential(digits - 1)), unit, digits);
    return minus(text) + suffix;
  }

  function plain(v) {
    if (v === 0) return "0";
    if (Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5) return minus(String(Number(gfmt(v, 3))));
    const [m, e] = v.toExponential(2).split("e");
    return minus(m.replace(/\.?0+$/, "") + "·10" + superscript(Number(e)));
  }

  function rateUnit(unit, order) {
    if (order <= 0) return unit;
    if (unit.endsWith("/s")) return order === 1 ? unit + "²" : unit + superscript(order + 1);
    return unit + "/s" + (order === 1 ? "" : superscript(order));
  }

  function poleText(p) {
    const eps = POLE_TOLERANCE * size(p);
    if (size(p) <= eps || size(p) === 0) return "0";
    if (Math.abs(p[1]) <= eps) return `${plain(p[0])} (τ = ${engineering(1 / Math.abs(p[0]), "s")})`;
    return `${plain(p[0])} ± ${plain(Math.abs(p[1]))}j (ωn = ${engineering(size(p), "rad/s")}, ζ = ${engineering(-p[0] / size(p))})`;
  }

  /** Port of ee3002.explorer_description.sentences. */
  function sentences(n, unit, inputUnit, meaning) {
    // the sample interval: the window over N_POINTS - 1 = 1000 intervals
    const e = engineering, kind = n.behaviour, out = [], dt = n.t_final / 1000;
    if (kind === "flat") out.push(`no step: the output stays at ${e(0, unit)}`);
    else if (kind === "static") out.push(`static gain: the output is ${e(n.steady_state, unit)} at once (no dynamics: no rise or settling time)`);
    else if (kind === "settles") {
      let text = `steady state ${e(n.steady_state, unit)}`;
      if (n.jump !== null && n.rise_time === 0) text += `; jumps at t = 0 to ${e(n.jump, unit)} (direct feed-through: no rise time)`;
      else if (n.rise_time === 0) text += `; rises within one sample interval (< ${e(dt, "s")})`;
      else if (n.rise_time !== null) text += `; rise time (10–90 %) ${e(n.rise_time, "s")}`;
      if (n.settled && n.settling_time !== null) text += `; settling time (2 %) ${e(n.settling_time, "s")}`;
      else if (n.steady_state !== 0) text += `; not yet within 2 % at the end of the ${e(n.t_final, "s")} window`;
      if (n.overshoot !== null) text += `; overshoot ${e(n.overshoot)} %`;
      out.push(text);
    } else if (kind === "grows") {
      const what = n.rate_order === 1 ? "rate" : n.rate_order === 2 ? "acceleration" : `derivative of order ${n.rate_order}`;
      out.push(`grows without bound (pole at s = 0): final ${what} ${e(n.final_rate, rateUnit(unit, n.rate_order))}`);
    } else if (kind === "oscillates") {
      out.push(`oscillates without decaying (poles on the jω axis) at ${e(n.frequency, "rad/s")} (${e(n.frequency / (2 * Math.PI), "Hz")})`);
    } else if (kind === "unstable") out.push("unstable: a pole in the right half plane, the response grows without bound");
    else if (kind === "saturates") out.push(`saturates: reaches the ${e(n.steady_state, unit)} rail at t = ${e(n.saturation_time, "s")} and stays there`);
    // a peak faster than the grid (the motor's current): not when within it
    if (kind !== "flat" && kind !== "static" && n.peak !== null) {
      out[out.length - 1] += `; peak ${e(n.peak, unit)} ` + (n.peak_time > 0 && n.peak_time <= dt * (1 + 1e-9)
        ? `within the first sample interval (t ≤ ${e(dt, "s")})` : `at t = ${e(n.peak_time, "s")}`);
    }
    if (n.stop_time !== null && n.stop_time !== undefined) out[out.length - 1] = `${meaning || "the curve left its bound"}: it stops at t = ${e(n.stop_time, "s")}`;
    const upper = n.poles.filter(p => p[1] >= 0);
    out.push(upper.length ? "poles: s = " + upper.map(poleText).join(", ") + " rad/s" : "no poles");
    const zeros = n.zeros.filter(p => p[1] >= 0);
    if (zeros.length) out.push("zeros: s = " + zeros.map(p => poleText(p).split(" (")[0]).join(", ") + " rad/s");
    if (n.dc_gain !== null) out.push(`DC gain ${e(n.dc_gain, unit)} per ${inputUnit}`.trim());
    return out;
  }

  // -------------------------------------------------- views (log-polar, Bode)
  function logPolarFrame(points) {
    const big = points.reduce((m, p) => Math.max(m, size(p)), 0);
    const sizes = points.map(size).filter(a => a > 1e-9 * big);
    if (!sizes.length) return [-1, 1];
    const low = Math.floor(Math.log10(Math.min(...sizes)) + 1e-9);
    const high = Math.ceil(Math.log10(Math.max(...sizes)) - 1e-9);
    return [low, Math.max(high, low + 1)];
  }

  const INNER = 0.2;

  function logPolar(p, frame) {
    const [low, high] = frame, a = size(p);
    if (a <= 1e-300 || Math.log10(a) < low - 1) return [0, 0];
    const r = Math.max(0, INNER + (1 - INNER) * (Math.log10(a) - low) / (high - low));
    return [r * p[0] / a, r * p[1] / a];
  }

  /** Magnitude [dB] and phase [°] of num/den at s = jω (phase as
   * ee3002.explorer_description.unwrapped_phase). */
  function bode(tf, omega) {
    const mag = new Float64Array(omega.length), phase = new Float64Array(omega.length);
    const at = (c, w) => {
      let re = 0, im = 0;
      for (const v of c) { const t = re * 0 - im * w; im = re * w + im * 0; re = t + v; }
      return [re, im];
    };
    let last = 0;
    omega.forEach((w, k) => {
      const [nr, ni] = at(tf.num, w), [dr, di] = at(tf.den, w), d2 = dr * dr + di * di;
      const re = (nr * dr + ni * di) / d2, im = (ni * dr - nr * di) / d2;
      mag[k] = 20 * Math.log10(Math.hypot(re, im));
      let ph = Math.atan2(im, re) * 180 / Math.PI;
      if (k) ph += 360 * Math.round((last - ph) / 360);
      phase[k] = last = ph;
    });
    const shift = 360 * Math.ceil((phase[0] - 90) / 360);
    for (let k = 0; k < phase.length; k++) phase[k] -= shift;
    return {mag, phase};
  }

  function bodeFrequencies(points, count) {
    const [low, high] = logPolarFrame(points), n = count || 200, w = new Float64Array(n);
    for (let k = 0; k < n; k++) w[k] = Math.pow(10, low - 1 + (high - low + 2) * k / (n - 1));
    return w;
  }

  // ----------------------------------------------------------------------- UI
  const SVG = "http://www.w3.org/2000/svg", STEPS = 1000;
  const KEYS = ["behaviour", "steady_state", "settled", "rise_time", "settling_time", "overshoot",
    "peak", "peak_time", "jump", "dc_gain", "poles", "zeros", "final_rate", "rate_order",
    "frequency", "saturated", "saturation_time", "stop_time", "t_final"];
  // "&" stands for the explorer's class
  const CSS = `
&{--ee-c0:#1f77b4;--ee-c1:#d95f02;--ee-c2:#2ca02c;--ee-c3:#9467bd;--ee-accent:#1f6fb4;
 max-width:60rem;margin:1em 0;padding:.6em .8em;border:1px solid rgba(127,127,127,.45);border-radius:.4em;box-sizing:border-box;overflow-wrap:anywhere}
html[data-theme=dark] &{--ee-c0:#5fb0ec;--ee-c1:#f28e2b;--ee-c2:#59c259;--ee-c3:#b89ae0;--ee-accent:#6cb4f0;
 color-scheme:dark;background:var(--pst-color-background,#121212);color:var(--pst-color-text-base,#ced6dd)}
html[data-theme=dark] .cell_output:has(.ee3002-explorer),html[data-theme=dark] .output:has(> .ee3002-explorer){background:transparent!important}
& .ee-title{font-weight:600;margin:0 0 .5em}
& .ee-controls{display:grid;grid-template-columns:max-content minmax(6em,1fr) max-content;gap:.15em .8em;align-items:center}
& label{white-space:nowrap}
& input[type=range]{width:100%;margin:0;accent-color:var(--ee-accent)}
& input[type=number]{width:7em;font:inherit;color:inherit;background:transparent;border:1px solid rgba(127,127,127,.6);border-radius:.2em}
& input:focus-visible,& button:focus-visible{outline:2px solid var(--ee-accent);outline-offset:2px}
& output{font-variant-numeric:tabular-nums;white-space:nowrap}
& .ee-row{display:flex;flex-wrap:wrap;gap:.4em 1.2em;align-items:center;margin:.4em 0 0}
& button{font:inherit;padding:.15em .9em;color:inherit;background:transparent;border:1px solid currentColor;border-radius:.3em;cursor:pointer}
& .ee-plots{display:flex;flex-wrap:wrap;gap:.3em .8em;margin-top:.4em}
& .ee-step{min-width:0}& .ee-pz{flex:1 1 12em;min-width:0;max-width:22em}& .ee-bode{flex:1 1 100%}
& canvas{display:block;width:100%;height:auto}
& .ee-curve{fill:none;stroke-width:2}
& .ee-c0{stroke:var(--ee-c0)}& .ee-c1{stroke:var(--ee-c1);stroke-dasharray:8 4}
& .ee-c2{stroke:var(--ee-c2);stroke-dasharray:2 3}& .ee-c3{stroke:var(--ee-c3);stroke-dasharray:9 3 2 3}
& .ee-legend{list-style:none;margin:.2em 0 0;padding:0;display:flex;flex-wrap:wrap;gap:0 1.2em;font-size:.9em}
& .ee-legend svg{display:inline;width:28px;height:10px;vertical-align:middle;margin-right:.3em}
& .ee-numbers{margin:.5em 0 0;padding-left:1.2em}& .ee-numbers small{display:block;opacity:.85}
& .ee-box{margin:0;padding:0;border:0}& .ee-body{display:flow-root}
& .ee-sized{contain:size layout}
& .ee-slider{display:contents}& .ee-steps{flex:2 1 22em;min-width:0;display:grid;gap:.3em}
@media (max-width:40rem){& .ee-controls{display:block}& .ee-slider{display:grid;grid-template-columns:1fr max-content;gap:0 .5em;margin:.1em 0 .35em}
 & .ee-slider input[type=range]{grid-column:1/-1;grid-row:2}& label{white-space:normal}}
@media print{& .ee-box{contain:none;height:auto!important}}`.replace(/&/g, ".ee3002-explorer");

  function el(doc, tag, attrs, children, ns) {
    const e = ns ? doc.createElementNS(ns, tag) : doc.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    for (const c of children || []) e.append(c);
    return e;
  }

  function symbolNodes(doc, symbol) {
    // [base, subscript] as text plus <sub>
    const [base, sub] = symbol;
    return sub ? [base, el(doc, "sub", {}, [sub])] : [base];
  }

  // Slider positions 0..STEPS, as ee3002.explorer_description.slider_positions.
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

  function niceStep(span) {
    const p = Math.pow(10, Math.floor(Math.log10(span))), f = span / p;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
  }

  /** Limits on ticks around the data with a margin (as python's), so that a
   * curve on a limit never hides under the frame. */
  function yLimits(ys) {
    let lo = 0, hi = 0;
    for (const y of ys) for (const v of y) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    if (hi - lo === 0) { lo = -1; hi = 1; }
    const pad = 0.04 * (hi - lo);
    if (lo < 0) lo -= pad;
    if (hi > 0) hi += pad;
    const step = niceStep((hi - lo) / 5);
    return {lo: Math.floor(lo / step + 1e-9) * step, hi: Math.ceil(hi / step - 1e-9) * step, step};
  }

  /** The scale an axis unit takes for numbers up to `big`: SI prefix where
   * the unit takes one, else × 10^n. */
  function axisScale(big, unit) {
    if (!(big > 0)) return {factor: 1, unit};
    const group = Math.floor(Math.log10(big * (1 + 1e-9)) / 3);
    if (group === 0 || group < -4 || group > 3) return {factor: 1, unit};
    if (unit && !/^(kg|%|°)/.test(unit)) return {factor: Math.pow(10, -3 * group), unit: PREFIXES[group] + unit};
    return {factor: Math.pow(10, -3 * group), unit: "×10" + superscript(3 * group) + (unit ? " " + unit : "")};
  }

  /** One plot frame on a canvas: its ticks, [position px, label], per axis
   * and the mapping of values to pixels; paint() draws it. */
  function Frame(box, xLog) {
    const frame = {box, x: null, y: null, ticks: {x: [], y: []},
      setX(lo, hi, scale) {
        frame.x = {lo, hi, scale};
        const list = frame.ticks.x = [];
        if (xLog) {
          for (let e = Math.ceil(Math.log10(lo) - 1e-9); e <= Math.log10(hi) + 1e-9; e++) list.push([frame.px(Math.pow(10, e)), "10" + superscript(e)]);
        } else {
          const step = niceStep((hi - lo) * scale / 5), dec = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
          for (let k = 0, v = 0; v <= (hi - lo) * scale * (1 + 1e-9); v = (++k) * step) list.push([frame.px(lo + v / scale), v.toFixed(dec)]);
        }
      },
      setY(lim, factor) {
        frame.y = lim;
        const list = frame.ticks.y = [], dec = Math.max(0, -Math.floor(Math.log10(lim.step * factor) + 1e-9));
        for (let k = 0, v = lim.lo; v <= lim.hi + lim.step / 2; v = lim.lo + (++k) * lim.step) {
          list.push([frame.py(v), minus((v * factor).toFixed(dec).replace(/^-(0\.?0*)$/, "$1"))]);
        }
      },
      px(v) {
        const {lo, hi} = frame.x;
        return xLog ? box.x0 + (Math.log10(v) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo)) * (box.x1 - box.x0)
          : box.x0 + (v - lo) / (hi - lo) * (box.x1 - box.x0);
      },
      py(v) { return box.y0 - (v - frame.y.lo) / (frame.y.hi - frame.y.lo) * (box.y0 - box.y1); },
      /** [x px, y px] of (xs, ys), y clamped to the frame (a curve on a
       * limit is drawn on the frame, never outside it); x kept per x range. */
      points(xs, ys) {
        const n = xs.length, {lo, hi} = frame.y, s = (box.y0 - box.y1) / (hi - lo), key = frame.x.lo + "," + frame.x.hi + "," + n;
        if (frame.xKey !== key) {
          frame.xKey = key;
          frame.xs = new Float64Array(n);
          for (let k = 0; k < n; k++) frame.xs[k] = frame.px(xs[k]);
        }
        const py = new Float64Array(n);
        for (let k = 0; k < n; k++) {
          const v = ys[k];
          py[k] = box.y0 - ((Number.isFinite(v) ? (v < lo ? lo : v > hi ? hi : v) : lo) - lo) * s;
        }
        return [frame.xs, py];
      },
      paint(g) {
        const {x0, x1, y0, y1} = box;
        g.globalAlpha = 0.15;
        g.beginPath();
        for (const [at] of frame.ticks.x) { g.moveTo(at, y1); g.lineTo(at, y0); }
        for (const [at] of frame.ticks.y) { g.moveTo(x0, at); g.lineTo(x1, at); }
        g.stroke();
        g.globalAlpha = 1;
        g.strokeRect(x0, y1, x1 - x0, y0 - y1);
        g.textAlign = "center";
        for (const [at, label] of frame.ticks.x) g.fillText(label, at, y0 + 15);
        g.textAlign = "end";
        for (const [at, label] of frame.ticks.y) g.fillText(label, x0 - 5, at + 4);
      }};
    return frame;
  }

  // the curves' dashes, as the legend's .ee-c0..3 in CSS
  const DASHES = [[], [8, 4], [2, 3], [9, 3, 2, 3]];

  /** A curve [xs, ys] (pixels) in the colour and dash of curve number c. */
  function stroke(g, [xs, ys], c, ink) {
    g.save();
    g.strokeStyle = ink.c[c];
    g.lineWidth = 2;
    g.lineJoin = "round";
    g.setLineDash(DASHES[c]);
    g.beginPath();
    // a point less than a pixel right of and half a pixel level with the
    // last one drawn is left out (the samples are 0.3-0.7 px apart)
    let x = xs[0], y = ys[0];
    g.moveTo(x, y);
    for (let k = 1, n = xs.length - 1; k <= n; k++) {
      if (k === n || xs[k] - x >= 1 || Math.abs(ys[k] - y) >= 0.5) g.lineTo(x = xs[k], y = ys[k]);
    }
    g.stroke();
    g.restore();
  }

  /** Text runs [[text, subscript?], ...] centred at (x, y), turned by angle. */
  function runs(g, parts, x, y, angle, ink) {
    g.save();
    g.translate(x, y);
    g.rotate(angle);
    g.textAlign = "left";
    const widths = parts.map(([t, sub]) => { g.font = ink.font[+!!sub]; return g.measureText(t).width; });
    let at = -widths.reduce((a, b) => a + b, 0) / 2;
    parts.forEach(([t, sub], k) => {
      g.font = ink.font[+!!sub];
      g.fillText(t, at, sub ? 3 : 0);
      at += widths[k];
    });
    g.restore();
  }

  /** A plot: a canvas of W x H drawing units (CSS pixels at full size) whose
   * backing store follows its size on screen and the device's pixel ratio;
   * paint(g, ink) is the view's drawing.  Canvas, not SVG: rewriting the
   * SVG plots (ticks, polylines, pole-zero paths) was over a third of a
   * slider move, most of it in style and layout (Chromium traces, the DC
   * motor's two curves and two outputs: 1.8 ms a move, 1.1 ms with no SVG
   * update); in the book, old and new run alternately, that explorer took
   * 2.8-5.6 ms a move with SVG plots and 1.7-1.8 ms with canvases. */
  function Plot(doc, W, H, label, font) {
    const canvas = el(doc, "canvas", {width: W, height: H, role: "img", "aria-label": label, "data-width": W, "data-font-size": font || 12});
    const plot = {canvas, W, H, shown: W, paint: null, boxes: [], curves: [],
      draw(ink, scale) {
        const g = canvas.getContext("2d");
        if (!g || !plot.paint) return;
        const k = Math.max(1, plot.shown / W * scale), w = Math.round(W * k), h = Math.round(H * k);
        if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
        // every drawing from the context's initial state
        g.save();
        g.setTransform(1, 0, 0, 1, 0, 0);
        g.clearRect(0, 0, w, h);
        g.setTransform(w / W, 0, 0, h / H, 0, 0);
        g.font = ink.font[0];
        g.fillStyle = g.strokeStyle = ink.text;
        plot.paint(g, ink);
        g.restore();
      }};
    canvas.eePlot = plot;
    return plot;
  }

  let mounted = 0;

  /** Build the explorer for spec inside element (its content is replaced);
   * returns {update, reset, values, set, result}. */
  function mount(element, spec) {
    const doc = element.ownerDocument;
    if (!doc.getElementById("ee3002-explorer-style")) doc.head.append(el(doc, "style", {id: "ee3002-explorer-style"}, [CSS]));
    const uid = (element.id || "ee3002-explorer") + "-" + (++mounted);
    element.classList.add("ee3002-explorer");
    element.textContent = "";
    element.setAttribute("data-explorer", spec.model);
    element.setAttribute("data-output", spec.outputs[0].name);
    const box = el(doc, "div", {class: "ee-box"}), body = el(doc, "div", {class: "ee-body"});
    box.append(body);
    element.append(box);
    const unitText = u => (u ? " [" + u + "]" : "");
    const outNames = spec.outputs.map(o => o.description).join(", ");
    body.append(el(doc, "p", {class: "ee-title"}, [spec.title + ": step response of the " + outNames]));

    const state = {values: {}, tied: !!spec.tie, span: null};
    const controls = el(doc, "div", {class: "ee-controls", role: "group", "aria-label": "parameters and steps"});
    const rows = spec.sliders.map((s, i) => {
      const id = uid + "-" + i;
      const label = el(doc, "label", {for: id, title: s.description},
        (s.kind === "step" ? ["step in "] : []).concat(symbolNodes(doc, s.symbol)));
      const tieText = doc.createTextNode("");
      label.append(tieText, unitText(s.unit));
      const input = el(doc, "input", {type: "range", id, min: 0, max: STEPS, step: 1, "data-parameter": s.name, "aria-describedby": id + "-out"});
      const readout = doc.createTextNode("");
      const out = el(doc, "output", {id: id + "-out", for: id}, [readout]);
      input.addEventListener("input", () => {
        state.values[s.name] = toValue(s, Number(input.value));
        show(i);
        update();
      });
      controls.append(el(doc, "div", {class: "ee-slider"}, [label, input, out]));
      return {s, label, input, readout, out, tieText};
    });
    function show(i) {
      const {s, input, readout} = rows[i], v = state.values[s.name], text = engineering(v, s.unit);
      readout.data = text;
      input.setAttribute("aria-valuetext", text);
      input.setAttribute("data-value", String(v));
    }
    const extra = el(doc, "div", {class: "ee-row"});
    let tieBox = null;
    if (spec.tie) {
      const [a, b] = spec.tie.map(n => rows.find(r => r.s.name === n));
      tieBox = el(doc, "input", {type: "checkbox", id: uid + "-tie", "data-tie": spec.tie.join(",")});
      tieBox.checked = true;
      tieBox.addEventListener("change", () => { state.tied = tieBox.checked; showTie(); update(); });
      extra.append(el(doc, "label", {for: uid + "-tie"}, [tieBox, " tie "].concat(symbolNodes(doc, a.s.symbol), [" = "],
        symbolNodes(doc, b.s.symbol), [" (equal in SI units)"])));
    }
    function showTie() {
      if (!spec.tie) return;
      const a = rows.find(r => r.s.name === spec.tie[0]), b = rows.find(r => r.s.name === spec.tie[1]);
      a.tieText.data = state.tied ? " = " + b.s.symbol[0] + (b.s.symbol[1] ? b.s.symbol[1].replace(/./g, c => "ₐₑₜₘₗ"["aetml".indexOf(c)] || c) : "") : "";
      for (const node of [b.label, b.input, b.out]) node.hidden = state.tied;
      if (state.tied) { state.values[b.s.name] = state.values[a.s.name]; show(rows.indexOf(b)); }
    }
    const spanInput = el(doc, "input", {type: "number", id: uid + "-span", min: 0, step: "any", placeholder: "auto", "data-span": ""});
    spanInput.addEventListener("change", () => {
      const v = Number(spanInput.value);
      state.span = spanInput.value !== "" && v > 0 && Number.isFinite(v) ? v : null;
      update();
    });
    const resetButton = el(doc, "button", {type: "button"}, ["Reset"]);
    resetButton.addEventListener("click", reset);
    extra.append(el(doc, "label", {for: uid + "-span"}, ["window [s] "]), spanInput, resetButton);
    body.append(controls, extra);

    // ------------------------------------------------------------ plots
    const plotsDiv = el(doc, "div", {class: "ee-plots"});
    const numbersList = el(doc, "ul", {class: "ee-numbers", "aria-live": "polite"});
    const keysDiv = el(doc, "div", {class: "ee-keys", hidden: ""});
    body.append(plotsDiv, numbersList, keysDiv);
    let views = null;

    function build() {
      plotsDiv.textContent = "";
      const stepsDiv = el(doc, "div", {class: "ee-steps"});
      plotsDiv.append(stepsDiv);
      const width = Math.max(280, element.clientWidth - 24 || 560);
      const wide = width >= 600 && spec.views.includes("poles");
      const W = Math.round(Math.min(720, wide ? width * 0.62 : width)), Wp = Math.round(Math.min(340, wide ? width * 0.34 : width));
      views = {steps: [], pz: null, bode: null, plots: []};
      spec.plots.forEach(group => {
        const H = Math.round(Math.min(300, Math.max(200, W * 0.5)));
        const outs = group.map(n => spec.outputs.findIndex(o => o.name === n));
        const wrap = el(doc, "div", {class: "ee-step"});
        const legend = el(doc, "ul", {class: "ee-legend"});
        const plot = Plot(doc, W, H, `Plot of ${group.join(", ")}${unitText(spec.outputs[outs[0]].unit)} against time; key numbers below`);
        const frame = Frame({x0: 58, x1: W - 12, y0: H - 38, y1: 8}, false);
        plot.boxes = [frame.box];
        const yParts = [];
        outs.forEach((o, j) => { if (j) yParts.push([", "]); const [base, sub] = spec.outputs[o].symbol; yParts.push([base]); if (sub) yParts.push([sub, 1]); });
        const lines = [];
        spec.curves.forEach((c, ci) => outs.forEach((o, j) => {
          lines.push({ci, o, c: (ci + j) % 4, xy: null});
          if (spec.curves.length > 1 || outs.length > 1) {
            const sample = el(doc, "svg", {viewBox: "0 0 28 10", "aria-hidden": "true"}, [el(doc, "line", {class: "ee-curve ee-c" + (ci + j) % 4, x1: 0, x2: 28, y1: 5, y2: 5}, [], SVG)], SVG);
            const name = (spec.curves.length > 1 ? c.label : "") + (outs.length > 1 ? (spec.curves.length > 1 ? ": " : "") : "");
            const item = el(doc, "li", {}, [sample, name]);
            if (outs.length > 1) item.append(...symbolNodes(doc, spec.outputs[o].symbol));
            legend.append(item);
          }
        }));
        const view = {frame, lines, yParts, xLabel: "", yUnit: "", unit: spec.outputs[outs[0]].unit};
        plot.paint = (g, ink) => {
          frame.paint(g);
          g.textAlign = "center";
          g.fillText(view.xLabel, (58 + W - 12) / 2, H - 5);
          runs(g, yParts.concat([[view.yUnit]]), 13, (H - 30) / 2, -Math.PI / 2, ink);
          for (const l of lines) if (l.xy) stroke(g, l.xy, l.c, ink);
          plot.curves = lines.map(l => l.xy);
        };
        if (legend.children.length) wrap.append(legend);
        wrap.append(plot.canvas);
        stepsDiv.append(wrap);
        views.steps.push(view);
        views.plots.push(plot);
      });
      if (spec.views.includes("poles")) {
        const S = Wp, wrap = el(doc, "div", {class: "ee-pz"}), c = S / 2, R = S / 2 - 14;
        const plot = Plot(doc, S, S + 30, "log-polar map of the poles (×) and zeros (○); values in the key numbers below", 11);
        const pz = views.pz = {c, R, frame: null, poles: [], zeros: []};
        plot.paint = (g, ink) => {
          const [k0, k1] = pz.frame, every = Math.ceil((k1 - k0 + 1) / 4), radius = ring => (INNER + (1 - INNER) * (ring - k0) / (k1 - k0)) * R;
          g.globalAlpha = 0.35;
          g.beginPath();
          g.moveTo(c - R - 6, c); g.lineTo(c + R + 6, c); g.moveTo(c, c - R - 6); g.lineTo(c, c + R + 6);
          for (let ring = k0; ring <= k1; ring++) {
            g.moveTo(c + radius(ring), c);
            g.arc(c, c, radius(ring), 0, 2 * Math.PI);
          }
          g.stroke();
          g.globalAlpha = 1;
          g.font = ink.font[2];
          g.textAlign = "left";
          for (let ring = k0; ring <= k1; ring++) {
            if ((ring - k0) % every === 0 || ring === k1) g.fillText("10" + superscript(ring), c + 0.71 * radius(ring) + 2, c - 0.71 * radius(ring) - 2);
          }
          g.font = ink.font[0];
          g.lineWidth = 2.2;
          g.strokeStyle = ink.c[1];
          g.beginPath();
          for (const [x, y] of pz.poles) { g.moveTo(x - 5, y - 5); g.lineTo(x + 5, y + 5); g.moveTo(x + 5, y - 5); g.lineTo(x - 5, y + 5); }
          g.stroke();
          g.lineWidth = 2;
          g.strokeStyle = ink.c[0];
          g.beginPath();
          for (const [x, y] of pz.zeros) { g.moveTo(x + 5, y); g.arc(x, y, 5, 0, 2 * Math.PI); }
          g.stroke();
          g.textAlign = "center";
          if (!pz.poles.length && !pz.zeros.length) g.fillText("no poles, no zeros", c, c - 8);
          g.textAlign = "left";
          g.fillText("poles × zeros ○, log-polar:", 2, S + 12);
          g.fillText("a ring a decade (rad/s), left = stable", 2, S + 26);
        };
        wrap.append(plot.canvas);
        plotsDiv.append(wrap);
        views.plots.push(plot);
      }
      if (spec.views.includes("bode")) {
        const Wb = Math.round(Math.min(720, width)), H = 200, wrap = el(doc, "div", {class: "ee-bode"});
        const half = width >= 600, Hb = half ? H : 2 * H;
        const plot = Plot(doc, Wb, Hb, "Bode plot: magnitude and phase of the first output over the main input");
        const boxes = half ? [{x0: 52, x1: Wb / 2 - 10, y0: H - 38, y1: 8}, {x0: Wb / 2 + 48, x1: Wb - 10, y0: H - 38, y1: 8}]
          : [{x0: 52, x1: Wb - 10, y0: H - 38, y1: 8}, {x0: 52, x1: Wb - 10, y0: 2 * H - 38, y1: H + 8}];
        const bodeView = views.bode = {frames: boxes.map(b => Frame(b, true)), xy: [null, null]};
        plot.boxes = boxes;
        plot.paint = (g, ink) => {
          boxes.forEach((b, k) => {
            bodeView.frames[k].paint(g);
            g.textAlign = "center";
            g.fillText("ω [rad/s]", (b.x0 + b.x1) / 2, b.y0 + 32);
            runs(g, [[k ? "phase [°]" : "|G(jω)| [dB]"]], b.x0 - 40, (b.y0 + b.y1) / 2, -Math.PI / 2, ink);
            if (bodeView.xy[k]) stroke(g, bodeView.xy[k], 0, ink);
          });
          plot.curves = bodeView.xy;
        };
        wrap.append(plot.canvas);
        plotsDiv.append(wrap);
        views.plots.push(plot);
      }
      watchPlots();
      // key numbers: a sentence list, and machine-readable data elements
      numbersList.textContent = "";
      keysDiv.textContent = "";
      views.items = [];
      spec.curves.forEach((c, ci) => spec.outputs.forEach((o, oi) => {
        const head = el(doc, "span"), main = doc.createTextNode(""), rest = doc.createTextNode("");
        const li = el(doc, "li", {}, [head, main, el(doc, "small", {}, [rest])]);
        if (spec.curves.length > 1) head.append(c.label + (spec.outputs.length > 1 ? ", " : ": "));
        if (spec.outputs.length > 1) head.append(...symbolNodes(doc, o.symbol), ": ");
        numbersList.append(li);
        const data = {};
        for (const key of KEYS) {
          const d = el(doc, "data", {"data-key": key, "data-value": "", value: "", "data-curve": c.label, "data-output": o.name});
          keysDiv.append(d);
          data[key] = d;
        }
        views.items.push({ci, oi, main, rest, data, text: ""});
      }));
    }

    function keyValue(v) {
      if (v === null || v === undefined) return "";
      if (Array.isArray(v)) return JSON.stringify(v);
      return String(v);
    }

    let result = null;

    function update() {
      if (!views) { draw(); return; }
      const values = Object.assign({tied: state.tied}, state.values);
      result = evaluate(spec, values, state.span);
      const {time, y, numbers, t_final: tf} = result;
      const tScale = tf <= 5e-5 ? 1e6 : tf <= 0.05 ? 1e3 : 1, tUnit = {1: "s", 1e3: "ms", 1e6: "µs"}[tScale];
      for (const v of views.steps) {
        v.frame.setX(0, tf, tScale);
        v.xLabel = `time t [${tUnit}]`;
        const lim = yLimits(v.lines.map(l => y[l.ci][l.o]));
        const sc = axisScale(Math.max(Math.abs(lim.lo), Math.abs(lim.hi)), v.unit);
        v.frame.setY(lim, sc.factor);
        v.yUnit = sc.unit ? " [" + sc.unit + "]" : "";
        for (const l of v.lines) l.xy = v.frame.points(time, y[l.ci][l.o]);
      }
      const first = numbers[0][0];
      if (views.pz) {
        const pz = views.pz, frame = pz.frame = logPolarFrame(first.poles.concat(first.zeros));
        const at = p => logPolar(p, frame).map((v, k) => pz.c + (k ? -v : v) * pz.R);
        pz.poles = first.poles.map(at);
        pz.zeros = first.zeros.map(at);
      }
      if (views.bode) {
        const g = result.systems[0][0][0].tf, w = bodeFrequencies(first.poles.concat(first.zeros)), {mag, phase} = bode(g, w);
        [mag, phase].forEach((data, k) => {
          const f = views.bode.frames[k], unit = k ? 45 : 20;
          let lo = Infinity, hi = -Infinity;
          for (const v of data) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
          if (!(hi >= lo)) { lo = -1; hi = 1; }
          lo = Math.floor(lo / unit - 0.05) * unit; hi = Math.ceil(hi / unit + 0.05) * unit;
          const step = Math.max(unit, niceStep((hi - lo) / 5 / unit) * unit);
          lo = Math.floor(lo / step + 1e-9) * step; hi = Math.ceil(hi / step - 1e-9) * step;
          f.setX(w[0], w[w.length - 1], 1);
          f.setY({lo, hi, step}, 1);
          views.bode.xy[k] = f.points(w, data);
        });
      }
      paint();
      const inputUnit = spec.inputs[0].unit;
      for (const item of views.items) {
        const n = numbers[item.ci][item.oi], words = sentences(n, spec.outputs[item.oi].unit, inputUnit, spec.stop && spec.stop.meaning);
        const main = words[0], rest = words.slice(1).join("; ");
        if (item.main.data !== main) item.main.data = main;
        if (item.rest.data !== rest) item.rest.data = rest;
        for (const key of KEYS) {
          const v = keyValue(key === "poles" || key === "zeros" ? n[key].map(p => [p[0], p[1]]) : n[key]);
          const d = item.data[key];
          if (d.getAttribute("data-value") !== v) { d.setAttribute("data-value", v); d.setAttribute("value", v); }
        }
      }
    }

    function defaults() {
      rows.forEach((r, i) => {
        state.values[r.s.name] = r.s.default;
        r.input.value = toPosition(r.s, r.s.default);
        show(i);
      });
      state.tied = !!spec.tie;
      if (tieBox) tieBox.checked = true;
      state.span = null;
      spanInput.value = "";
      showTie();
    }

    function reset() {
      defaults();
      update();
    }

    function set(values) {
      for (const name in values) {
        if (name === "tied") { state.tied = !!values.tied; if (tieBox) tieBox.checked = state.tied; continue; }
        if (name === "span") { state.span = values.span || null; spanInput.value = state.span ? String(state.span) : ""; continue; }
        const i = rows.findIndex(r => r.s.name === name);
        if (i < 0) throw new Error("unknown slider " + name);
        state.values[name] = Number(values[name]);
        rows[i].input.value = toPosition(rows[i].s, state.values[name]);
        show(i);
      }
      showTie();
      update();
    }

    // The first draw (plots, key numbers) waits until the explorer comes
    // within a screen of the viewport or the page has loaded (then one task
    // an explorer), whichever is first; a slider or an API call never waits
    // (update() draws at once), and the key numbers are in the page once it
    // has loaded.  Measured: drawn while the page was parsed, each explorer
    // was a 100-850 ms task under Lighthouse's 4x CPU slowdown, ahead of the
    // first paint (simulated first paint 2.9-3.2 s against 1.8-2.1 s).
    let pending = null;
    function draw() {
      if (pending) pending();
      if (views) return;
      build();
      update();
      watchSize();
    }
    // Colours and font of the plots from the page's CSS (the text colour,
    // the curves' --ee-c0..3), read when the plots are first painted and
    // again when the theme changes or the page is printed: never on a move.
    let ink = null, printing = false, sizes = null;
    const win = doc.defaultView;
    function readInk() {
      const cs = win.getComputedStyle(element), family = cs.fontFamily;
      ink = {text: cs.color, c: [0, 1, 2, 3].map(k => cs.getPropertyValue("--ee-c" + k).trim()), font: [12, 10, 11].map(px => px + "px " + family)};
    }
    const scale = () => (win.devicePixelRatio || 1) * (printing ? 3 : 1);
    function paint() {
      if (!ink) readInk();
      for (const p of views.plots) p.draw(ink, scale());
    }
    function repaint() {
      ink = null;
      if (views) paint();
    }
    // A canvas's backing store follows its width on screen.
    function watchPlots() {
      if (typeof ResizeObserver !== "function") return;
      if (sizes) sizes.disconnect();
      sizes = new ResizeObserver(entries => {
        for (const e of entries) {
          const p = e.target.eePlot, w = e.contentRect.width;
          if (w && p.shown !== w) { p.shown = w; if (ink) p.draw(ink, scale()); }
        }
      });
      for (const p of views.plots) sizes.observe(p.canvas);
    }
    if (win && win.MutationObserver) {
      new win.MutationObserver(repaint).observe(doc.documentElement, {attributes: true, attributeFilter: ["data-theme", "data-mode"]});
      const dark = win.matchMedia && win.matchMedia("(prefers-color-scheme: dark)");
      if (dark && dark.addEventListener) dark.addEventListener("change", repaint);
      win.addEventListener("beforeprint", () => { printing = true; repaint(); });
      win.addEventListener("afterprint", () => { printing = false; repaint(); });
      if (doc.fonts && doc.fonts.addEventListener) doc.fonts.addEventListener("loadingdone", repaint);
      // the browser zoomed (or the window moved to another screen): the
      // device pixel ratio changed, the plots' size in CSS pixels may not
      // (a zoom that narrows the page also reaches them through their
      // ResizeObserver; Chromium's device emulation fires no such change,
      // so only that path and the ratio at load are tested)
      const ratio = () => {
        const q = win.matchMedia && win.matchMedia(`(resolution: ${win.devicePixelRatio}dppx)`);
        if (q && q.addEventListener) q.addEventListener("change", () => { repaint(); ratio(); }, {once: true});
      };
      ratio();
    }
    // Size containment makes the box a relayout boundary: a slider move then
    // lays out the explorer alone, not the whole page.  The box's height
    // follows its content through a ResizeObserver (run before paint); a
    // width change of over 15 % rebuilds the plots at the new size, so that
    // their text stays 12 px on screen.
    function watchSize() {
      if (typeof ResizeObserver !== "function") return;
      new ResizeObserver(entries => {
        box.style.height = entries[entries.length - 1].contentRect.height + "px";
        box.classList.add("ee-sized");
      }).observe(body);
      let lastWidth = element.clientWidth;
      new ResizeObserver(() => {
        const w = element.clientWidth;
        if (w && Math.abs(w - lastWidth) > 0.15 * lastWidth) { lastWidth = w; build(); update(); }
      }).observe(element);
    }
    defaults();
    if (win && typeof win.IntersectionObserver === "function") {
      const near = new win.IntersectionObserver(entries => {
        if (entries.some(e => e.isIntersecting)) draw();
      }, {rootMargin: "100% 0px"});
      near.observe(element);
      let timer = 0;
      const later = () => { timer = win.setTimeout(draw, 0); };
      if (doc.readyState === "complete") later(); else win.addEventListener("load", later);
      pending = () => {
        pending = null;
        near.disconnect();
        win.removeEventListener("load", later);
        win.clearTimeout(timer);
      };
    } else draw();
    return {update, reset, set, values: () => Object.assign({tied: state.tied, span: state.span}, state.values),
      result: () => { if (!views) draw(); return result; }};
  }

  const api = {mount, evaluate, keyNumbers, roots, expm, toValue, toPosition, engineering, plain,
    sentences, timeWindow, niceCeil, logPolarFrame, logPolar, bode, bodeFrequencies};
  if (typeof module === "object" && module.exports) module.exports = api;
  if (typeof window !== "undefined") window.ee3002Explorer = api;
})();
