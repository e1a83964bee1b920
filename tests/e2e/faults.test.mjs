// End-to-end test of the replay viewer's fault marks: simulate with a breakdown and blocked
// roads, render replay.html, open it in headless Chromium and check that, step by step, the
// page marks exactly the broken-down AGVs and the blocked nodes and roads that trace.json lists.
//
//   node tests/e2e/faults.test.mjs --agvroute build/agvroute --work build/e2e-faults
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const args = Object.fromEntries(process.argv.slice(2).reduce((pairs, a, k, all) =>
  (a.startsWith('--') ? [...pairs, [a.slice(2), all[k + 1]]] : pairs), []));
function run(binary, list) {
  const result = spawnSync(binary, list, { encoding: 'utf8' });
  if (result.status !== 0) { console.error(`FAIL: ${binary} ${list.join(' ')}: ${result.stderr}`); process.exit(1); }
}
const work = path.resolve(args.work);
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const blocked = path.join(work, 'blocked.json');
writeFileSync(blocked, JSON.stringify({ blocked: [{ node: 5, from: 10, to: 40 }, { edge: [24, 25], from: 0, to: 20 }] }));
const sim = path.join(work, 'sim');
run(args.agvroute, ['simulate', '--agvs', '10', '--iterations', '20', '--break-down', '6,2,30', '--blocked', blocked, '--out', sim]);
run(args.agvroute, ['render', 'replay', sim, '--out', path.join(sim, 'replay.html')]);
const trace = JSON.parse(readFileSync(path.join(sim, 'trace.json'), 'utf8'));
assert.ok(trace.faults && trace.faults.breakdowns.length === 1, 'the trace records the breakdown');

const { chromium } = await import('playwright-core');
const browser = await chromium.launch({ executablePath: process.env.AGVROUTE_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run'] });
try {
  const page = await browser.newPage();
  await page.goto(pathToFileURL(path.join(sim, 'replay.html')).href);
  for (const step of [0, 5, 6, 15, 30, 35, 36, 45]) {
    await page.evaluate(s => { const el = document.getElementById('slider'); el.value = s; el.dispatchEvent(new Event('input')); }, step);
    await page.waitForFunction(s => document.getElementById('time').textContent.startsWith(String(s) + ' '), step);
    const shown = await page.evaluate(() => ({
      broken: [...document.querySelectorAll('#agvs circle.broken')].map(c => Number(c.dataset.agv)),
      nodes: [...document.querySelectorAll('#faults .blocked-node')].filter(e => e.getAttribute('display') === 'inline').length,
      roads: [...document.querySelectorAll('#faults .blocked-segment')].filter(e => e.getAttribute('display') === 'inline').length,
    }));
    const broken = trace.faults.breakdowns.filter(b => b.from <= step && step < b.to).map(b => b.agv);
    const nodes = trace.faults.blocked.filter(w => 'node' in w && w.from <= step && step < w.to).length;
    const roads = trace.faults.blocked.filter(w => 'segment' in w && w.from <= step && step < w.to).length;
    assert.deepEqual(shown, { broken, nodes, roads }, `step ${step}`);
  }
  assert.equal(await page.evaluate(() => document.getElementById('fault-legend').hidden), false, 'the legend explains the marks');
  console.log('faults e2e: 1 passed, 0 failed');
} finally {
  await browser.close();
}
