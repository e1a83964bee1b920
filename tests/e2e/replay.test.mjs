// End-to-end test of the replay viewer: simulate with the CLI, render replay.html, open it in
// headless Chromium, step the slider and check the counts it shows against the run's own
// files. Fails (exit 1) when anything is missing, Chromium included: it never skips.
//
//   node tests/e2e/replay.test.mjs --agvroute build/agvroute --work build/e2e-replay
//     [--agvs 20] [--iterations 50] [--solver greedy] [--plant FILE] [--sim DIR] [--screenshot FILE] [--bench]
// --sim replays an existing simulation directory instead of simulating; --plant simulates on
// that plant (e.g. one with string node ids) instead of the default one.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

function parseArgs(argv) {
  const options = { agvs: '20', iterations: '50', solver: 'greedy', bench: false };
  for (let k = 0; k < argv.length; k++) {
    const name = argv[k].replace(/^--/, '');
    if (name === 'bench') options.bench = true;
    else options[name] = argv[++k];
  }
  return options;
}

function fail(message) {
  console.error('FAIL: ' + message);
  process.exit(1);
}

function run(binary, args) {
  const result = spawnSync(binary, args, { encoding: 'utf8' });
  if (result.error) fail(`cannot run ${binary}: ${result.error.message}`);
  if (result.status !== 0) fail(`${binary} ${args.join(' ')} exited with ${result.status}:\n${result.stderr}`);
  return result;
}

// The counts the page should show, worked out here from trace.json alone.
function expectedAt(trace, t) {
  let completed = 0, moved = 0;
  for (const e of trace.events) if (e.type === 'completed' && e.t <= t) completed++;
  for (let s = 1; s <= t; s++)
    for (let i = 0; i < trace.positions[s].length; i++) moved += trace.positions[s][i] !== trace.positions[s - 1][i];
  const agvs = trace.positions[0].length;
  return { completed, rate: t === 0 ? '-' : (100 * moved / (t * agvs)).toFixed(1) + ' %' };
}

const options = parseArgs(process.argv.slice(2));
const chromiumPath = process.env.AGVROUTE_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromiumPath)) fail(`Chromium not found at ${chromiumPath}; run scripts/setup.sh (Debian package chromium)`);
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (error) {
  fail(`playwright-core is not installed (run scripts/setup.sh, or npm ci in tests/e2e): ${error.message}`);
}
if (!options.agvroute || !options.work) fail('usage: replay.test.mjs --agvroute BINARY --work DIR');

const work = path.resolve(options.work);
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const simDir = options.sim ? path.resolve(options.sim) : path.join(work, 'sim');
if (!options.sim) {
  const simulated = run(options.agvroute, ['simulate', '--agvs', options.agvs, '--iterations', options.iterations,
    '--solver', options.solver, '--seed', '7', '--out', simDir, ...(options.plant ? ['--plant', options.plant] : [])]);
  // stderr is a pipe here, not a terminal: the progress bar must stay out of it.
  assert.equal(simulated.stderr, '', 'simulate wrote to stderr although it is not a terminal');
}
const htmlPath = path.join(work, 'replay.html');
run(options.agvroute, ['render', 'replay', simDir, '--out', htmlPath]);
const summary = JSON.parse(readFileSync(path.join(simDir, 'summary.json'), 'utf8'));
const trace = JSON.parse(readFileSync(path.join(simDir, 'trace.json'), 'utf8'));
const steps = trace.positions.length - 1;

const profile = mkdtempSync(path.join(tmpdir(), 'agvroute-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: chromiumPath,
  headless: true,
  viewport: { width: 1400, height: 860 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const problems = [];
try {
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', error => problems.push('script error: ' + error.message));
  page.on('console', message => { if (message.type() === 'error') problems.push('console error: ' + message.text()); });
  page.on('request', request => {
    if (!/^(file|data|blob|about):/.test(request.url())) problems.push('network request: ' + request.url());
  });
  await page.goto(pathToFileURL(htmlPath).href);
  await page.waitForFunction(() => window.agvReplay !== undefined);

  const shown = async () => ({
    step: Number(await page.inputValue('#slider')),
    completed: Number(await page.textContent('#completed')),
    rate: await page.textContent('#rate'),
  });
  const check = async (t, what) => {
    // The page redraws on the next animation frame; wait until it shows step t.
    await page.waitForFunction(step => document.getElementById('time').textContent.startsWith(step + ' /'), t,
      { timeout: 5000 }).catch(() => {});
    const now = await shown();
    const expected = expectedAt(trace, t);
    assert.equal(now.step, t, `${what}: slider at ${now.step}, expected ${t}`);
    assert.equal(now.completed, expected.completed, `${what}: completed tasks shown at t=${t}`);
    assert.equal(now.rate, expected.rate, `${what}: working rate shown at t=${t}`);
  };

  // What a drag of the slider does: set its value and fire "input".
  const dragSliderTo = t => page.evaluate(step => {
    const slider = document.getElementById('slider');
    slider.value = step;
    slider.dispatchEvent(new Event('input'));
  }, t);

  await check(0, 'start');
  // Step the slider with the keyboard, as a user would.
  await page.focus('#slider');
  for (let k = 0; k < 7; k++) await page.keyboard.press('ArrowRight');
  await check(7, 'after 7 steps');
  // Jump to the middle and to the end.
  const middle = Math.floor(steps / 2);
  await dragSliderTo(middle);
  await page.waitForFunction(t => Number(document.getElementById('slider').value) === t, middle);
  await check(middle, 'middle');
  await page.focus('#slider');
  await page.keyboard.press('End');
  await check(steps, 'end');
  const end = await shown();
  assert.equal(end.completed, summary.completed_tasks, 'completed tasks at the end vs summary.json');
  assert.equal(end.rate, (100 * summary.working_rate).toFixed(1) + ' %', 'working rate at the end vs summary.json');

  // Play for a moment from the middle: time must advance.
  await dragSliderTo(middle);
  await page.click('#play');
  await page.waitForTimeout(700);
  await page.click('#play');
  const played = await page.evaluate(() => window.agvReplay.now);
  assert.ok(played > middle, `playing did not advance time (${played} <= ${middle})`);

  // Settle on a whole step (markers then sit on nodes, apart), and select an AGV: its
  // task and goal are described.
  await page.click('#forward');
  await page.waitForFunction(() => Number.isInteger(window.agvReplay.now));
  await page.locator('#agvs circle').first().click();
  // The panel is redrawn in the next animation frame, not in the click handler: wait for it.
  const infoShows = async (pattern) => {
    try {
      await page.waitForFunction(p => new RegExp(p).test(document.querySelector('#agv-info').textContent),
                                 pattern.source, { timeout: 5000 });
    } catch { /* the assertion below reports what is shown */ }
    return page.textContent('#agv-info');
  };
  const info = await infoShows(/^AGV 0 at node \S+/);
  assert.match(info, /^AGV 0 at node \S+/, `selecting AGV 0 shows its state (shown: "${info}")`);
  // The node is named by its id in plant.json (an integer or a string), as trace.json names it.
  const ids = new Set(JSON.parse(readFileSync(path.join(simDir, 'plant.json'), 'utf8')).nodes.map(n => String(n.id)));
  const shownNode = info.match(/^AGV 0 at node (\S+)/)[1];
  assert.ok(ids.has(shownNode), `the node shown for AGV 0 ("${shownNode}") is not an id of plant.json`);
  const atNow = trace.positions[await page.evaluate(() => window.agvReplay.now)][0];
  assert.equal(shownNode, String(atNow), 'the node shown for AGV 0 is where trace.json has it');
  await page.mouse.move(1, 1);
  // Two frames later the hover is gone; the selection must still be shown.
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.match(await infoShows(/^AGV 0 /), /^AGV 0 /, 'the selection outlasts the hover');
  if (options.bench) {
    const readyMs = await page.evaluate(() => window.agvReplay.readyMs);
    const drawMs = await page.evaluate(() => window.agvReplay.measureDraw(2000));
    await page.selectOption('#speed', '64');
    await page.click('#play');
    const frames = await page.evaluate(() => new Promise(resolve => {
      const gaps = [];
      let last = performance.now();
      const started = last;
      const tick = now => {
        gaps.push(now - last);
        last = now;
        if (now - started < 3000) requestAnimationFrame(tick); else resolve(gaps);
      };
      requestAnimationFrame(tick);
    }));
    frames.sort((a, b) => a - b);
    console.log(`bench: ${trace.positions[0].length} AGVs, ${steps} steps; page ready after ${readyMs.toFixed(0)} ms; draw() ${drawMs.toFixed(3)} ms/frame; ` +
      `${frames.length} frames in 3 s while playing, median gap ${frames[frames.length >> 1].toFixed(1)} ms, ` +
      `p99 gap ${frames[Math.floor(frames.length * 0.99)].toFixed(1)} ms`);
  }
  // Heat map on, for the screenshot.
  await page.check('#heat-toggle');
  assert.ok(await page.locator('#heat line').count() > 0, 'heat map draws the used segments');
  const screenshot = options.screenshot ? path.resolve(options.screenshot) : path.join(work, 'replay.png');
  await page.screenshot({ path: screenshot });
  console.log(`screenshot: ${screenshot}`);

  assert.deepEqual(problems, [], 'the page logged errors or reached for the network');
  console.log(`ok: replay of ${trace.positions[0].length} AGVs over ${steps} steps shows ${end.completed} completed tasks ` +
    `and ${end.rate} working rate, as summary.json says`);
} catch (error) {
  console.error('FAIL: ' + error.message);
  if (problems.length) console.error(problems.join('\n'));
  process.exitCode = 1;
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
