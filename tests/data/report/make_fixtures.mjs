// Writes the report fixtures from the formulas in README.md: node make_fixtures.mjs
import { writeFileSync } from 'node:fs';

const f = 25; // Hz
const w = 2 * Math.PI * f;
const xPiston = (t) => 0.04 * (1 - Math.cos(w * t));
const xValve = (t) => 0.005 * (1 + Math.sin(w * t));
const pA = (t) => 8e6 + 4e6 * Math.sin(w * t) + 22e6 * Math.exp(-(((t - 0.03) / 3e-4) ** 2));
const pC = (t) => 5e6 * (1 + Math.cos(w * t));
const vPiston = (t) => 0.04 * w * Math.sin(w * t);
const qOrifice = (t) => 1e-3 * Math.sin(w * t);

const num = (v) => String(Number(v.toPrecision(12)));

function write(path, step, count, columns) {
  const lines = ['time,' + columns.map(([name]) => name).join(',')];
  for (let i = 0; i < count; i++) {
    const t = i * step;
    lines.push([num(t), ...columns.map(([, fn]) => num(fn(t)))].join(','));
  }
  writeFileSync(new URL(path, import.meta.url), lines.join('\n') + '\n');
}

write('reference.csv', 2e-5, 2001, [
  ['x_piston#out#Value', xPiston],
  ['x_valve#out#Value', xValve],
  ['p_A#out#Value', pA],
  ['p_C#out#Value', pC],
  ['Piston#P1#Velocity', vPiston],
  ['Orifice#P1#Flow', qOrifice],
]);

const delta = 57e-6; // s, the time shift of the source paper's Figure 8
write('cosim.csv', 1e-5, 4001, [
  ['x_piston#out#Value', (t) => xPiston(t - delta)],
  ['x_valve#out#Value', (t) => xValve(t - delta)],
  ['p_A#out#Value', (t) => pA(t - delta)],
]);

// An FE stress history as `koppla fe run` writes it (elout.csv, a plain CSV: one row per element
// and time; its units in summary.json beside it): elements 7 and 9 every 10 us over 1 ms;
// element 9 sxx = von Mises = 100 MPa sin(pi t / 1 ms), element 7 half of that.
{
  const lines = ['time,element,sxx,syy,szz,sxy,syz,szx,von_mises'];
  for (let i = 0; i <= 100; i++) {
    const t = i * 1e-5;
    const s = 100e6 * Math.sin((Math.PI * t) / 1e-3);
    for (const [id, k] of [[7, 0.5], [9, 1]]) lines.push([num(t), id, num(k * s), 0, 0, 0, 0, 0, num(k * Math.abs(s))].join(','));
  }
  writeFileSync(new URL('elout.csv', import.meta.url), lines.join('\n') + '\n');
  const units = { time: 's', element: '1' };
  for (const c of ['sxx', 'syy', 'szz', 'sxy', 'syz', 'szx', 'von_mises']) units[c] = 'Pa';
  writeFileSync(new URL('summary.json', import.meta.url),
    JSON.stringify({ status: 'completed', units: { 'elout.csv': units } }, null, 2) + '\n');
}

// A sensor's output, whose unit only the run's summary declares (sensor.json, as `system run`
// writes it beside sensor.csv): p_A as in reference.csv.
write('sensor.csv', 2e-5, 2001, [['p_A#out#Value', pA]]);
writeFileSync(new URL('sensor.json', import.meta.url),
  JSON.stringify({ units: { 'sensor.csv': { time: 's', 'p_A#out#Value': 'Pa' } } }, null, 2) + '\n');
