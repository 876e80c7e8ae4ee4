// Opens a page written by `koppla report` in headless Chromium (through playwright-core from
// web/node_modules) and checks what a person would see: every plot drawn with data, values on
// hover, zooming by the controls, by dragging and back by double-click; no console errors or
// warnings; no request other than the page file itself. Expected numbers come from the fixture's
// formulas (tests/data/report/README.md) and from the CSV files, read here on their own.
//
//   node check_report.mjs --page P.html --scenario single|units|overlay|window|history|declared --data DIR
//        --web WEB_DIR --chromium /usr/bin/chromium [--screenshot P.png]
import { createRequire } from 'node:module';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const key of ['page', 'scenario', 'data', 'web', 'chromium']) {
  if (!args[key]) {
    console.error(`check_report: --${key} is missing`);
    process.exit(2);
  }
}
const { chromium } = createRequire(join(resolve(args.web), 'package.json'))('playwright-core');

let failures = 0;
let checks = 0;
function check(ok, what) {
  checks += 1;
  if (!ok) {
    failures += 1;
    console.log(`FAIL ${what}`);
  }
}
function near(a, b, tol) {
  return Math.abs(a - b) <= tol;
}
// A number as the page shows it: "0.0404", "26M", "123.4µ", "2.6e7", "60 L/min".
const PREFIX = { p: 1e-12, n: 1e-9, 'µ': 1e-6, m: 1e-3, k: 1e3, M: 1e6, G: 1e9, T: 1e12 };
function shown(text) {
  const m = /^(-?[0-9.]+(?:e-?[0-9]+)?)([pnµmkMGT]?)(?: .*)?$/.exec(text.trim());
  return m ? Number(m[1]) * (m[2] ? PREFIX[m[2]] : 1) : NaN;
}
// float32 keeps a value to half an ulp: 2^-24 relative.
const F32 = 2 ** -24;

function readCsv(name) {
  const lines = readFileSync(join(args.data, name), 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  const columns = names.map(() => []);
  for (const line of lines.slice(1)) line.split(',').forEach((v, j) => columns[j].push(Number(v)));
  return Object.fromEntries(names.map((n, j) => [n, columns[j]]));
}

const profile = mkdtempSync(join(tmpdir(), 'koppla-chromium-'));
const problems = [];
const context = await chromium.launchPersistentContext(profile, {
  executablePath: args.chromium,
  headless: true,
  viewport: { width: 1280, height: 1000 },
  // The machine's network refuses Chromium's own connections; keep it from trying.
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
  timeout: 60000,
});
const watchdog = setTimeout(() => {
  console.log('FAIL the check took longer than 90 s');
  process.exit(1);
}, 90000);

try {
  const page = context.pages()[0] ?? (await context.newPage());
  const pageUrl = pathToFileURL(resolve(args.page)).href;
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    if (r.url() !== pageUrl) problems.push(`request: ${r.url()}`);
  });
  await page.goto(pageUrl);

  let seq = 0;
  // Waits until the page has drawn every plot for a view newer than the last one seen.
  async function settled() {
    await page.waitForFunction(
      (last) => document.body.dataset.status === 'error'
        || (document.body.dataset.status === 'ready' && Number(document.body.dataset.seq) > last),
      seq, { timeout: 20000 });
    const state = await page.evaluate(() => ({
      ...document.body.dataset,
      cards: [...document.querySelectorAll('.k-card')].map((c) => {
        const d = c.dataset;
        const list = (s) => (s ?? '').split(',').map(Number);
        return {
          signal: d.signal, series: Number(d.series), axisLabel: d.axisLabel, labels: d.labels.split('|'),
          columns: Number(d.columns), visible: list(d.visible), drawn: list(d.drawn),
          max: list(d.max), min: list(d.min), tmax: list(d.tmax), xmin: Number(d.xmin), xmax: Number(d.xmax),
        };
      }),
    }));
    if (state.status === 'error') throw new Error(`the page reports: ${state.error}`);
    seq = Number(state.seq);
    state.view = state.view.split(',').map(Number);
    return state;
  }
  const card = (state, signal) => state.cards.find((c) => c.signal === signal);
  function sameWindowEverywhere(state, what) {
    for (const c of state.cards) {
      check(c.xmin === state.view[0] && c.xmax === state.view[1],
        `${what}: ${c.signal} shows ${c.xmin}..${c.xmax}, not the view ${state.view}`);
    }
  }
  async function plotBox(signal) {
    return page.locator(`.k-card[data-signal="${signal}"] .u-over`).boundingBox();
  }
  async function zoomOnMax(signal, width) {
    await page.fill('#k-window', String(width));
    await page.click(`.k-card[data-signal="${signal}"] .k-peak`);
    return settled();
  }

  let state = await settled();
  const allDrawn = (s) => s.cards.every((c) => c.drawn.every((n) => n > 0));

  if (args.scenario === 'single') {
    const signals = ['x_piston#out#Value', 'x_valve#out#Value', 'p_A#out#Value', 'p_C#out#Value'];
    check(JSON.stringify(state.cards.map((c) => c.signal)) === JSON.stringify(signals), `default signals: ${state.cards.map((c) => c.signal)}`);
    check(allDrawn(state), 'every plot has data');
    check(near(state.view[0], 0, 1e-9) && near(state.view[1], 40, 1e-9), `full view 0..40 ms: ${state.view}`);
    for (const c of state.cards) {
      check(c.series === 1 && c.labels[0] === 'reference.csv', `${c.signal}: one series, reference.csv`);
      check(c.axisLabel === c.signal, `${c.signal}: no unit in the name, so the axis shows the name (${c.axisLabel})`);
      check(c.visible[0] === 2001, `${c.signal}: 2001 samples in view, got ${c.visible[0]}`);
      check(c.columns >= 1001, `${c.signal}: the plot is wide enough to draw all samples (${c.columns} columns)`);
      check(c.drawn[0] === 2001, `${c.signal}: all 2001 samples drawn (at most 2 per column), got ${c.drawn[0]}`);
    }
    sameWindowEverywhere(state, 'full view');

    // Hover: the legend shows the time and x_piston = 0.04 (1 - cos wt) there.
    const box = await plotBox('x_piston#out#Value');
    await page.mouse.move(box.x + box.width * 0.37, box.y + box.height / 2);
    const [tText, xText] = await page.evaluate(() => [...document.querySelectorAll(
      '.k-card[data-signal="x_piston#out#Value"] .u-legend .u-value')].map((e) => e.textContent));
    const t = Number.parseFloat(tText) / 1000;
    const x = shown(xText);
    check(/ ms$/.test(tText) && t > 0.013 && t < 0.017, `hover time near 37 % of 40 ms: ${tText}`);
    check(near(x, 0.04 * (1 - Math.cos(2 * Math.PI * 25 * t)), 1e-6), `hover value ${xText} at ${tText}`);

    // Zoom on the p_A peak: 26 MPa at 30 ms; 49 samples in 29.505..30.495 ms.
    state = await zoomOnMax('p_A#out#Value', 0.99);
    const pA = card(state, 'p_A#out#Value');
    check(near(state.view[0], 29.505, 1e-9) && near(state.view[1], 30.495, 1e-9), `window around the peak: ${state.view}`);
    check(pA.visible[0] === 49 && pA.drawn[0] === 51, `49 samples in the window (+1 each side drawn): ${pA.visible[0]}, ${pA.drawn[0]}`);
    check(pA.max[0] === 26e6 && near(pA.tmax[0], 30, 1e-9), `peak 26e6 at 30 ms: ${pA.max[0]} at ${pA.tmax[0]}`);
    sameWindowEverywhere(state, 'zoom on max');

    // The 1 ms default window around a typed centre, then one window on.
    await page.fill('#k-window', '1');
    await page.fill('#k-centre', '20');
    await page.click('#k-zoom');
    state = await settled();
    check(near(state.view[0], 19.5, 1e-9) && near(state.view[1], 20.5, 1e-9), `1 ms around 20 ms: ${state.view}`);
    await page.click('#k-next');
    state = await settled();
    check(near(state.view[0], 20.5, 1e-9) && near(state.view[1], 21.5, 1e-9), `next window: ${state.view}`);

    // Drag from 25 % to 75 % of the full view: about 10..30 ms (a pixel is 40 ms / width).
    await page.click('#k-reset');
    state = await settled();
    const vbox = await plotBox('x_valve#out#Value');
    const y = vbox.y + vbox.height / 2;
    await page.mouse.move(vbox.x + vbox.width * 0.25, y);
    await page.mouse.down();
    await page.mouse.move(vbox.x + vbox.width * 0.5, y, { steps: 5 });
    await page.mouse.move(vbox.x + vbox.width * 0.75, y, { steps: 5 });
    await page.mouse.up();
    state = await settled();
    const pixel = 40 / vbox.width;
    check(near(state.view[0], 10, 2 * pixel) && near(state.view[1], 30, 2 * pixel), `drag zoom to 10..30 ms: ${state.view}`);
    sameWindowEverywhere(state, 'drag zoom');
    const xv = card(state, 'x_valve#out#Value');
    // Samples every 0.02 ms in [a, b]: floor(b/0.02) - ceil(a/0.02) + 1.
    const expected = Math.floor(state.view[1] / 0.02 + 1e-9) - Math.ceil(state.view[0] / 0.02 - 1e-9) + 1;
    check(Math.abs(xv.visible[0] - expected) <= 1, `samples in the dragged window: ${xv.visible[0]}, about ${expected}`);
    await page.mouse.dblclick(vbox.x + vbox.width / 2, y);
    state = await settled();
    check(near(state.view[0], 0, 1e-9) && near(state.view[1], 40, 1e-9), `double-click resets to 0..40 ms: ${state.view}`);
  } else if (args.scenario === 'units') {
    check(await page.title() === 'Units <check> & co', `title: ${await page.title()}`);
    check(await page.textContent('h1') === 'Units <check> & co', 'heading');
    check(JSON.stringify(state.cards.map((c) => c.axisLabel)) === JSON.stringify(['Velocity [m/s]', 'Flow [L/min]']),
      `axis labels: ${state.cards.map((c) => c.axisLabel)}`);
    check(allDrawn(state), 'every plot has data');
    // Both peak at t = 10 ms (sin wt = 1 at sample 500): 0.04 w = 2 pi m/s and 1e-3 m^3/s = 60 L/min.
    const [v, q] = state.cards;
    check(near(v.max[0], 2 * Math.PI, 2 * Math.PI * F32 + 1e-10) && near(v.tmax[0], 10, 1e-9), `velocity peak ${v.max[0]} at ${v.tmax[0]}`);
    check(near(q.max[0], 60, 60 * F32) && near(q.tmax[0], 10, 1e-9), `flow peak ${q.max[0]} L/min at ${q.tmax[0]}`);
    const box = await plotBox('Orifice#P1#Flow');
    await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2); // 10 ms
    const [tText, qText] = await page.evaluate(() => [...document.querySelectorAll(
      '.k-card[data-signal="Orifice#P1#Flow"] .u-legend .u-value')].map((e) => e.textContent));
    const t = Number.parseFloat(tText) / 1000;
    check(/ L\/min$/.test(qText) && near(shown(qText), 60 * Math.sin(2 * Math.PI * 25 * t), 1e-3),
      `hover shows L/min: ${qText} at ${tText}`);
  } else if (args.scenario === 'overlay') {
    const cos = readCsv('cosim.csv');
    check(JSON.stringify(state.cards.map((c) => c.series)) === '[2,2,2,1]', `series per plot: ${state.cards.map((c) => c.series)} (cosim.csv has no p_C)`);
    check(allDrawn(state), 'every plot has data');
    for (const c of state.cards.slice(0, 3)) {
      check(c.labels.join('|') === 'reference.csv|cosim.csv', `${c.signal}: legend ${c.labels}`);
      check(c.visible[0] === 2001 && c.visible[1] === 4001, `${c.signal}: all samples in view ${c.visible}`);
      check(c.drawn[0] === 2001, `${c.signal}: reference drawn whole: ${c.drawn[0]}`);
      check(2 * c.columns < 4001 && c.drawn[1] <= 2 * c.columns + 2 && c.drawn[1] > c.columns,
        `${c.signal}: cosim reduced to about 2 per column: ${c.drawn[1]} for ${c.columns} columns`);
      // Reduction keeps the extremes: the drawn max and min are the CSV's.
      const column = cos[c.signal];
      const hi = Math.max(...column); // Value signals: shown as they are
      const lo = Math.min(...column);
      check(near(c.max[1], hi, Math.abs(hi) * F32 + 1e-12), `${c.signal}: cosim max ${c.max[1]} is the CSV's ${hi}`);
      check(near(c.min[1], lo, Math.abs(lo) * F32 + 1e-12), `${c.signal}: cosim min ${c.min[1]} is the CSV's ${lo}`);
    }
    state = await zoomOnMax('p_A#out#Value', 0.99);
    const pA = card(state, 'p_A#out#Value');
    check(near(state.view[0], 29.505, 1e-9) && near(state.view[1], 30.495, 1e-9), `window around the reference peak: ${state.view}`);
    check(pA.visible.join() === '49,99' && pA.drawn.join() === '51,101', `full resolution when zoomed: visible ${pA.visible}, drawn ${pA.drawn}`);
    const cosPeak = Math.max(...cos['p_A#out#Value']);
    check(pA.max[0] === 26e6 && near(pA.max[1], cosPeak, cosPeak * F32), `peaks in the window: ${pA.max}`);
    // The co-simulation's peak lags by delta = 57 us: its largest sample is at 30.06 ms.
    check(near(pA.tmax[1], 30.06, 1e-9), `cosim peak at 30.06 ms: ${pA.tmax[1]}`);
    sameWindowEverywhere(state, 'zoom on max');
    const box = await plotBox('p_A#out#Value');
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
    const values = await page.evaluate(() => [...document.querySelectorAll(
      '.k-card[data-signal="p_A#out#Value"] .u-legend .u-value')].map((e) => e.textContent));
    check(values.length === 3 && values.every((v) => v !== '—' && v !== '--'), `hover shows both files: ${values}`);
  } else if (args.scenario === 'window') {
    // Opened on --window-at 0.030 --window 0.002: 29..31 ms on every plot, at full resolution.
    check(near(state.view[0], 29, 1e-9) && near(state.view[1], 31, 1e-9), `opens on 29..31 ms: ${state.view}`);
    sameWindowEverywhere(state, 'opening window');
    const pA = card(state, 'p_A#out#Value');
    check(pA.visible[0] > 0 && pA.drawn[0] === pA.visible[0] + 2, `full resolution: visible ${pA.visible}, drawn ${pA.drawn}`);
    const inputs = await page.evaluate(() => [document.querySelector('#k-window').value, document.querySelector('#k-centre').value]);
    check(Number(inputs[0]) === 2 && Number(inputs[1]) === 30, `window and centre inputs: ${inputs}`);
    await page.click('#k-reset');
    state = await settled();
    check(near(state.view[0], 0, 1e-9) && near(state.view[1], 40, 1e-9), `Full range still shows 0..40 ms: ${state.view}`);
  } else if (args.scenario === 'history') {
    // elout.csv --select element=9 --signal von_mises: one element's rows, its declared Pa as MPa.
    check(JSON.stringify(state.cards.map((c) => c.axisLabel)) === JSON.stringify(['von_mises [MPa]']),
      `axis labels: ${state.cards.map((c) => c.axisLabel)}`);
    const vm = state.cards[0];
    check(vm.visible[0] === 101, `element 9 only: ${vm.visible[0]} samples`);
    check(near(vm.max[0], 100, 100 * F32) && near(vm.tmax[0], 0.5, 1e-9), `peak ${vm.max[0]} MPa at ${vm.tmax[0]} ms`);
  } else if (args.scenario === 'declared') {
    // sensor.csv: a Value column whose unit (Pa) only sensor.json declares.
    check(JSON.stringify(state.cards.map((c) => c.axisLabel)) === JSON.stringify(['p_A#out#Value [MPa]']),
      `axis labels: ${state.cards.map((c) => c.axisLabel)}`);
    const pA = state.cards[0];
    check(near(pA.max[0], 26, 26 * F32) && near(pA.tmax[0], 30, 1e-9), `peak ${pA.max[0]} MPa at ${pA.tmax[0]} ms`);
  } else {
    throw new Error(`unknown scenario ${args.scenario}`);
  }
  if (args.screenshot) await page.screenshot({ path: args.screenshot, fullPage: true });
  for (const p of problems) check(false, p);
} catch (e) {
  check(false, String(e && e.stack ? e.stack : e));
} finally {
  clearTimeout(watchdog);
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(`check_report ${args.scenario}: ${checks - failures} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
