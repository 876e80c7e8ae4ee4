// koppla report: draws the results embedded in this page, one uPlot chart per signal, all on one
// time window. Every zoom recomputes what is drawn from the full-resolution series: every sample
// while a window holds at most two per pixel column, else the smallest and the largest sample of
// each pixel column in time order (so no peak is lost). The page reports its state in data-*
// attributes (body: status, seq, view; each chart card: visible, drawn, max, ...) for the tests.
(() => {
  'use strict';

  const COLORS = ['#1f5fbf', '#d9480f', '#2b8a3e', '#7048e8', '#c2255c', '#0b7285'];
  const HEIGHT = 230;
  const AXIS_SIZE = 78;
  const body = document.body;
  const byId = (id) => document.getElementById(id);

  function showError(message) {
    body.dataset.status = 'error';
    body.dataset.error = message;
    const box = byId('k-notes');
    box.hidden = false;
    const p = document.createElement('p');
    p.className = 'k-error';
    p.textContent = 'The report could not be drawn: ' + message;
    box.appendChild(p);
  }

  window.addEventListener('error', (e) => showError(String(e.message)));

  // ---- The embedded data: base64 of little-endian float32/float64 arrays, or a uniform time base.

  function bytesOf(b64) {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(b64); // native, fast
    const s = atob(b64);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    return bytes;
  }

  // Multiplies by `scale`, or divides by its integral inverse (1e-6 is not exact in binary, 1e6
  // is: 26e6 Pa shows as 26 MPa, not 26.000000000000004).
  function scaler(scale) {
    const inverse = 1 / scale;
    if (scale < 1 && Math.abs(inverse - Math.round(inverse)) < 1e-9 * inverse) {
      const d = Math.round(inverse);
      return (x) => x / d;
    }
    return (x) => x * scale;
  }

  function decode(encoded, scale) {
    const f = scaler(scale);
    if (encoded.uniform) {
      const { start, step, count } = encoded.uniform;
      const a = new Float64Array(count);
      for (let i = 0; i < count; i++) a[i] = f(start + i * step);
      return a;
    }
    const src = encoded.f64 !== undefined
      ? new Float64Array(bytesOf(encoded.f64).buffer)
      : new Float32Array(bytesOf(encoded.f32).buffer);
    const a = new Float64Array(src.length);
    for (let i = 0; i < src.length; i++) a[i] = f(src[i]);
    return a;
  }

  // ---- Windows and reduction

  function lowerBound(a, x) { // first index with a[i] >= x
    let lo = 0;
    let hi = a.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (a[mid] < x) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  function upperBound(a, x) { // first index with a[i] > x
    let lo = 0;
    let hi = a.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (a[mid] <= x) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  // What one series draws in [a, b] with `columns` pixel columns, and the statistics of its
  // samples inside the window. One sample either side makes the line reach the frame.
  function windowed(t, v, a, b, columns) {
    const first = lowerBound(t, a);
    const last = upperBound(t, b) - 1;
    const out = { xs: [], ys: [], visible: Math.max(0, last - first + 1), min: NaN, max: NaN, tMax: NaN };
    const push = (i) => {
      out.xs.push(t[i]);
      out.ys.push(v[i]);
    };
    const note = (i) => {
      if (!(v[i] >= out.min)) out.min = v[i];
      if (!(v[i] <= out.max)) {
        out.max = v[i];
        out.tMax = t[i];
      }
    };
    const i0 = Math.max(0, first - 1);
    const i1 = Math.min(t.length - 1, last + 1);
    if (i1 - i0 + 1 <= 2 * columns) {
      for (let i = i0; i <= i1; i++) push(i);
      for (let i = first; i <= last; i++) note(i);
      return out;
    }
    if (i0 < first) push(i0);
    const width = (b - a) / columns;
    let i = first;
    while (i <= last) {
      const end = a + (Math.floor((t[i] - a) / width) + 1) * width;
      let lo = i;
      let hi = i;
      let j = i + 1;
      for (; j <= last && t[j] < end; j++) {
        if (v[j] < v[lo]) lo = j;
        if (v[j] > v[hi]) hi = j;
      }
      if (lo === hi) push(lo);
      else if (lo < hi) { push(lo); push(hi); } else { push(hi); push(lo); }
      note(lo);
      note(hi);
      i = j;
    }
    if (i1 > last) push(i1);
    return out;
  }

  // Puts series with different time bases on one x array; `undefined` marks "no sample here",
  // which uPlot draws across (unlike null, a gap).
  function join(parts) {
    if (parts.length === 1) return [parts[0].xs, parts[0].ys];
    const xs = [];
    const ys = parts.map(() => []);
    const pos = parts.map(() => 0);
    for (;;) {
      let x = Infinity;
      parts.forEach((p, k) => {
        if (pos[k] < p.xs.length && p.xs[pos[k]] < x) x = p.xs[pos[k]];
      });
      if (x === Infinity) break;
      xs.push(x);
      parts.forEach((p, k) => {
        if (pos[k] < p.xs.length && p.xs[pos[k]] === x) ys[k].push(p.ys[pos[k]++]);
        else ys[k].push(undefined);
      });
    }
    return [xs, ...ys];
  }

  // ---- Formatting

  // SI prefixes (20M rather than 20,000,000) for signals without a unit, where they cannot
  // clash with one; exponents for the rare outsized value in a unit.
  const PREFIXES = { '-12': 'p', '-9': 'n', '-6': 'µ', '-3': 'm', 0: '', 3: 'k', 6: 'M', 9: 'G', 12: 'T' };
  function exponentFor(big, prefixed) {
    if (!(big >= 1e4 || (big > 0 && big < 1e-3))) return 0;
    if (!prefixed || big >= 1e15 || big < 1e-12) return null;
    return 3 * Math.floor(Math.log10(big) / 3);
  }

  const exponential = (v, digits) => v.toExponential(digits).replace(/\.?0+e/, 'e').replace('e+', 'e');

  function numberFormatter(prefixed) {
    return (v) => {
      if (v === 0) return '0';
      const e = exponentFor(Math.abs(v), prefixed);
      if (e === null) return exponential(v, 5);
      return String(Number((v / 10 ** e).toPrecision(6))) + PREFIXES[e];
    };
  }
  const formatNumber = numberFormatter(false);

  // Tick labels with as many decimals as the tick step has (29.50, 29.55, ... 30.00).
  function tickFormatter(prefixed) {
    return (u, splits, axisIdx, space, incr) => {
      let big = 0;
      for (const v of splits) if (v != null) big = Math.max(big, Math.abs(v));
      const e = exponentFor(big, prefixed);
      if (e === null) return splits.map((v) => (v == null ? '' : v === 0 ? '0' : exponential(v, 3)));
      const step = incr / 10 ** e;
      let d = 0;
      while (d < 12 && Math.abs(Math.round(step * 10 ** d) - step * 10 ** d) > 1e-6 * step * 10 ** d) d++;
      return splits.map((v) => (v == null ? '' : v === 0 ? '0' : (v / 10 ** e).toFixed(d) + PREFIXES[e]));
    };
  }

  function timeDecimals(span) {
    return Math.min(6, Math.max(0, 3 - Math.floor(Math.log10(span))));
  }

  // ---- The page

  const payload = JSON.parse(byId('koppla-data').textContent);
  const timeUnit = payload.time.unit;
  const times = payload.times.map((t) => decode(t, payload.time.scale));
  const plots = payload.plots.map((spec) => ({
    spec,
    series: spec.series.map((s) => ({ ...s, t: times[s.time], v: decode(s.values, spec.scale) })),
  }));

  const full = { min: Infinity, max: -Infinity };
  for (const p of plots) {
    for (const s of p.series) {
      full.min = Math.min(full.min, s.t[0]);
      full.max = Math.max(full.max, s.t[s.t.length - 1]);
    }
  }
  if (!(full.max > full.min)) { // one sample: show a unit-wide window around it
    full.min -= 0.5;
    full.max += 0.5;
  }
  const view = { min: full.min, max: full.max };
  let seq = 0;

  const windowInput = byId('k-window');
  const centreInput = byId('k-centre');
  windowInput.value = timeUnit === 'ms' ? '1' : '0.001';
  for (const el of document.querySelectorAll('.k-tunit')) el.textContent = timeUnit;

  function describeFiles() {
    const box = byId('k-files');
    payload.files.forEach((f, k) => {
      const span = document.createElement('span');
      span.className = 'k-file';
      const swatch = document.createElement('span');
      swatch.className = 'k-swatch';
      swatch.style.background = COLORS[k % COLORS.length];
      const name = document.createElement('b');
      name.textContent = f.label;
      const step = !f.step ? '' : f.step < 1e-3
        ? `, step ${Number((f.step * 1e6).toPrecision(6))} µs`
        : `, step ${Number((f.step * 1e3).toPrecision(6))} ms`;
      const d = timeDecimals(full.max - full.min);
      const range = `${(f.start * payload.time.scale).toFixed(d)}–${(f.stop * payload.time.scale).toFixed(d)}`;
      span.append(swatch, name, ` ${f.rows.toLocaleString('en')} samples, ${range} ${timeUnit}${step}`);
      box.appendChild(span);
    });
    if (payload.notes.length) {
      const notes = byId('k-notes');
      notes.hidden = false;
      for (const n of payload.notes) {
        const p = document.createElement('p');
        p.textContent = n;
        notes.appendChild(p);
      }
    }
  }

  function maxOf(s) {
    let k = 0;
    for (let i = 1; i < s.v.length; i++) if (s.v[i] > s.v[k]) k = i;
    return s.t[k];
  }

  function zoomAround(centre) {
    const w = Number(windowInput.value);
    if (!(w > 0)) {
      windowInput.setCustomValidity('a positive width');
      windowInput.reportValidity();
      return;
    }
    windowInput.setCustomValidity('');
    setView(centre - w / 2, centre + w / 2);
  }

  const charts = [];

  function makeChart(plot) {
    const spec = plot.spec;
    const card = document.createElement('section');
    card.className = 'k-card';
    card.dataset.signal = spec.signal;
    card.dataset.series = String(plot.series.length);
    card.dataset.axisLabel = spec.axisLabel;
    card.dataset.labels = plot.series.map((s) => s.label).join('|');
    const head = document.createElement('div');
    head.className = 'k-card-head';
    const title = document.createElement('h2');
    title.textContent = spec.signal;
    head.appendChild(title);
    if (spec.axisLabel !== spec.signal) {
      const q = document.createElement('span');
      q.className = 'k-quantity';
      q.textContent = spec.axisLabel;
      head.appendChild(q);
    }
    const peak = document.createElement('button');
    peak.type = 'button';
    peak.className = 'k-peak';
    peak.textContent = 'Zoom on max';
    peak.title = `Centre the window on the largest value of ${plot.series[0].label}`;
    const tPeak = maxOf(plot.series[0]);
    peak.addEventListener('click', () => {
      centreInput.value = String(tPeak);
      zoomAround(tPeak);
    });
    head.appendChild(peak);
    const el = document.createElement('div');
    el.className = 'k-chart';
    card.append(head, el);
    byId('k-plots').appendChild(card);

    let swing = 0;
    for (const s of plot.series) {
      let lo = Infinity;
      let hi = -Infinity;
      for (let i = 0; i < s.v.length; i++) {
        if (s.v[i] < lo) lo = s.v[i];
        if (s.v[i] > hi) hi = s.v[i];
      }
      swing = Math.max(swing, hi - lo);
    }
    const unit = spec.displayUnit ? ' ' + spec.displayUnit : '';
    const formatValue = numberFormatter(!spec.displayUnit);
    const chart = { plot, card, el, u: null, drawnSeq: -1 };
    const opts = {
      pxAlign: 0, // smooth lines; pixel snapping makes slopes look stepped
      width: Math.max(320, el.clientWidth),
      height: HEIGHT,
      scales: {
        x: { time: false },
        // A signal that is flat in the window (a valve at its stop) sits mid-plot on a scale a
        // tenth of its whole swing tall, not on uPlot's 0..100.
        y: {
          range: (u, min, max) => {
            if (min == null || max == null) return [0, 1];
            if (min === max) {
              const d = swing > 0 ? swing / 20 : Math.abs(min) / 10 || 1;
              return [min - d, max + d];
            }
            return uPlot.rangeNum(min, max, 0.1, true);
          },
        },
      },
      series: [
        {
          label: 'Time',
          value: (u, v) => (v == null ? '—' : `${v.toFixed(timeDecimals(view.max - view.min))} ${timeUnit}`),
        },
        ...plot.series.map((s) => ({
          label: s.label,
          stroke: COLORS[s.file % COLORS.length],
          width: 1.5,
          spanGaps: true,
          points: { show: false },
          value: (u, v) => (v == null ? '—' : formatValue(v) + unit),
        })),
      ],
      axes: [
        { label: `Time [${timeUnit}]`, labelSize: 22, values: tickFormatter(false), grid: { stroke: '#eceff4' }, ticks: { stroke: '#d8dde6' } },
        { label: spec.axisLabel, labelSize: 22, size: AXIS_SIZE, values: tickFormatter(!spec.displayUnit), grid: { stroke: '#eceff4' }, ticks: { stroke: '#d8dde6' } },
      ],
      cursor: {
        // Only the hover follows across charts; zooming goes through setView() for all of them.
        sync: { key: 'koppla', filters: { pub: (type) => type === 'mousemove' || type === 'mouseleave' || type === 'mouseenter' } },
        drag: { x: true, y: false, setScale: false },
        bind: {
          dblclick: () => (e) => {
            if (e.button === 0) setView(full.min, full.max);
          },
        },
      },
      legend: { live: true },
      hooks: {
        setSelect: [
          (u) => {
            const { left, width } = u.select;
            if (width < 2) return;
            const a = u.posToVal(left, 'x');
            const b = u.posToVal(left + width, 'x');
            u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
            setView(a, b);
          },
        ],
        draw: [
          (u) => {
            chart.drawnSeq = seq;
            card.dataset.xmin = String(u.scales.x.min);
            card.dataset.xmax = String(u.scales.x.max);
            if (charts.every((c) => c.drawnSeq === seq)) {
              body.dataset.seq = String(seq);
              body.dataset.status = 'ready';
            }
          },
        ],
      },
    };
    chart.u = new uPlot(opts, [[], ...plot.series.map(() => [])], el);
    // A click without a drag picks the centre time for the Zoom button.
    let down = null;
    chart.u.over.addEventListener('mousedown', (e) => { down = e.clientX; });
    chart.u.over.addEventListener('click', (e) => {
      if (down === null || Math.abs(e.clientX - down) > 2) return;
      const t = chart.u.posToVal(e.offsetX, 'x');
      centreInput.value = t.toFixed(timeDecimals(view.max - view.min));
    });
    charts.push(chart);
  }

  function refresh(chart) {
    const u = chart.u;
    const columns = Math.max(50, Math.round(u.bbox.width / (window.devicePixelRatio || 1)));
    const parts = chart.plot.series.map((s) => windowed(s.t, s.v, view.min, view.max, columns));
    const c = chart.card.dataset;
    c.columns = String(columns);
    c.visible = parts.map((p) => p.visible).join(',');
    c.drawn = parts.map((p) => p.xs.length).join(',');
    c.max = parts.map((p) => p.max).join(',');
    c.tmax = parts.map((p) => p.tMax).join(',');
    c.min = parts.map((p) => p.min).join(',');
    u.batch(() => {
      u.setData(join(parts), false);
      u.setScale('x', { min: view.min, max: view.max });
    });
  }

  function setView(a, b) {
    if (!(b > a)) return;
    const span = full.max - full.min;
    let w = Math.max(b - a, span * 1e-9);
    if (w >= span) {
      a = full.min;
      w = span;
    } else {
      a = Math.min(Math.max(a, full.min), full.max - w);
    }
    view.min = a;
    view.max = a + w;
    seq += 1;
    body.dataset.status = 'drawing';
    body.dataset.view = `${view.min},${view.max}`;
    const d = timeDecimals(w);
    centreInput.value = ((view.min + view.max) / 2).toFixed(d);
    byId('k-view').textContent =
      `${view.min.toFixed(d)} – ${view.max.toFixed(d)} ${timeUnit} (${formatNumber(w)} ${timeUnit} shown)`;
    for (const chart of charts) refresh(chart);
  }

  function resize() {
    for (const chart of charts) chart.u.setSize({ width: Math.max(320, chart.el.clientWidth), height: HEIGHT });
    setView(view.min, view.max);
  }

  try {
    describeFiles();
    for (const plot of plots) makeChart(plot);
    byId('k-zoom').addEventListener('click', () => zoomAround(Number(centreInput.value)));
    for (const input of [windowInput, centreInput]) {
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') zoomAround(Number(centreInput.value));
      });
    }
    byId('k-prev').addEventListener('click', () => setView(2 * view.min - view.max, view.min));
    byId('k-next').addEventListener('click', () => setView(view.max, 2 * view.max - view.min));
    byId('k-reset').addEventListener('click', () => setView(full.min, full.max));
    let pending = 0;
    window.addEventListener('resize', () => {
      cancelAnimationFrame(pending);
      pending = requestAnimationFrame(resize);
    });
    body.dataset.plots = String(charts.length);
    if (payload.window) { // `koppla report --window-at T --window W`: open on that window
      const toUnit = scaler(payload.time.scale);
      windowInput.value = String(toUnit(payload.window.width));
      centreInput.value = String(toUnit(payload.window.centre));
      zoomAround(toUnit(payload.window.centre));
    } else {
      setView(full.min, full.max);
    }
  } catch (e) {
    showError(String(e && e.message ? e.message : e));
  }
})();
