// The monitor page in a real browser: Debian's chromium, headless, driven by puppeteer-core
// (web/package-lock.json pins it; it never downloads a browser). Two short runs of
// `seaforce run --hardware sim --monitor 127.0.0.1:0`:
//   1. with a drive fault injected: the page loads, its point count grows, its points equal the
//      trace's rows at the same cycles, and the fault banner shows the fault at its time;
//   2. until stopped: requests without the secret get 403 and change nothing, an out-of-range
//      gain shows the field-named error and changes nothing, Stop ends the run with exit 3 and
//      "operator stop" in the report.
// Screenshots go to docs/figures/monitor_*.png when SEAFORCE_MONITOR_SCREENSHOTS is set (that is
// how docs/monitor.md's were made), else to the work folder.
// Usage: node browser_test.mjs SEAFORCE CHROMIUM WORK_DIR
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const [seaforce, chromium, work] = process.argv.slice(2);
const source = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const require = createRequire(path.join(source, 'web', 'package.json'));
let puppeteer;
try {
  puppeteer = require('puppeteer-core');
} catch (e) {
  console.error('puppeteer-core is not installed: run `npm ci` in web/ (scripts/install-deps.sh)');
  process.exit(1);
}
fs.mkdirSync(work, { recursive: true });
const shots = process.env.SEAFORCE_MONITOR_SCREENSHOTS ? path.join(source, 'docs', 'figures') : work;

let passed = 0, failed = 0;
function check(condition, what) {
  if (condition) { passed += 1; console.log(`ok: ${what}`); } else { failed += 1; console.log(`FAIL: ${what}`); }
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Starts `seaforce run` and resolves with the child, its URL and a promise of its exit code.
function startRun(args) {
  const child = spawn(seaforce, ['run', '--hardware', 'sim', '--monitor', '127.0.0.1:0', '-q',
    '--supervisor', 'watchdog_timeout=1', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  const url = new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      output += d;
      const m = /monitor at (http:\/\/\S+)/.exec(output);
      if (m) resolve(m[1]);
    });
    child.stderr.on('data', (d) => { output += d; });
    child.on('exit', () => reject(new Error(`seaforce run exited early:\n${output}`)));
  });
  return { child, url, exited, output: () => output };
}

function readTrace(file) {
  const [header, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = header.split(',');
  const byCycle = new Map();
  for (const row of rows) {
    const cells = row.split(',').map(Number);
    byCycle.set(cells[0], Object.fromEntries(names.map((n, i) => [n, cells[i]])));
  }
  return byCycle;
}

async function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`timed out: ${what}`)), ms); });
  try { return await Promise.race([promise, timeout]); } finally { clearTimeout(timer); }
}

async function faultRun(browser) {
  const trace = path.join(work, 'fault_trace.csv');
  const report = path.join(work, 'fault_report.json');
  // The drive reports a fault from sample 6000 (t = 2 s at 3 kHz).
  const run = startRun(['--duration', '3', '--inject', 'drive_fault@6000+30', '--out', trace, '--json', report]);
  const url = await withTimeout(run.url, 10000, 'the monitor URL');
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(url);
  check((await page.title()) === 'seaforce monitor', 'the page loads from the running `run --hardware sim`');
  await page.waitForFunction(() => window.monitor.frames > 20, { timeout: 5000 });
  const first = await page.evaluate(() => window.monitor.frames);
  await sleep(300);
  const second = await page.evaluate(() => window.monitor.frames);
  check(second > first, `the point count grows (${first} -> ${second} in 0.3 s)`);
  await page.screenshot({ path: path.join(shots, 'monitor_running.png') });

  await page.waitForSelector('#banner:not([hidden])', { timeout: 5000 });
  const fault = await page.evaluate(() => ({ ...window.monitor.fault, text: document.getElementById('banner').textContent }));
  await sleep(200);
  await page.screenshot({ path: path.join(shots, 'monitor_fault.png') });
  const code = await withTimeout(run.exited, 10000, 'the end of the fault run');
  check(code === 3, `the run that ended in fault exits 3 (got ${code})`);

  const rows = readTrace(trace);
  const points = await page.evaluate(() => window.monitor.columns);
  let compared = 0, equal = 0;
  for (let k = 0; k < points.cycle.length; ++k) {
    const row = rows.get(points.cycle[k]);
    if (!row) continue;
    compared += 1;
    if (row.time === points.time[k] && row.tau_d === points.tau_d[k] && row.tau_s === points.tau_s[k] &&
        row.tau_command === points.tau_command[k]) equal += 1;
  }
  check(compared > 0.9 * points.cycle.length && equal === compared,
    `the page's ${points.cycle.length} points equal the trace's rows at the same cycles (${equal} of ${compared})`);
  const spacing = (points.time[points.time.length - 1] - points.time[0]) / (points.time.length - 1);
  console.log(`  mean spacing of the page's points: ${(spacing * 1e3).toFixed(2)} ms (200 Hz: 5 ms)`);
  let faultTime = null;
  for (const row of rows.values()) {
    if (row.state === 3 && (faultTime === null || row.time < faultTime)) faultTime = row.time;
  }
  check(faultTime !== null && fault.time !== undefined && Math.abs(fault.time - faultTime) <= 0.1,
    `the fault banner shows the fault at t = ${fault.time} s; the trace's first fault row is at t = ${faultTime} s`);
  check(fault.text.includes('drive_fault'), `the banner names the fault: "${fault.text}"`);
  console.log(`  banner painted ${(fault.paintedAt - fault.arrivedAt).toFixed(1)} ms after the fault's frame arrived`);
  await page.close();
}

function request(url, options = {}) {
  return fetch(url, options).then((r) => r.status);
}

async function stopRun(browser) {
  const trace = path.join(work, 'stop_trace.csv');
  const report = path.join(work, 'stop_report.json');
  const run = startRun(['--duration', '30', '--out', trace, '--json', report]);
  const url = await withTimeout(run.url, 10000, 'the monitor URL');
  const origin = new URL(url).origin;
  check((await request(`${origin}/`)) === 403, 'GET / without the secret: 403');
  check((await request(`${origin}/stop`, { method: 'POST' })) === 403, 'POST /stop without the secret: 403');
  check((await request(`${origin}/gain`, { method: 'POST', body: '{"field":"controller.switching_gain","value":"0.1"}' })) === 403,
    'POST /gain without the secret: 403');

  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(url);
  await page.waitForFunction(() => window.monitor.frames > 20, { timeout: 5000 });
  const running = await page.evaluate(() => window.monitor.lastFrame.state);
  check(running === 'active', `the run goes on after the refused requests (state ${running})`);

  await page.type('#gain-field', 'controller.switching_gain');
  await page.type('#gain-value', '1e6');
  await page.click('#gain-form button');
  await page.waitForFunction(() => window.monitor.gainReply !== undefined, { timeout: 5000 });
  const error = await page.$eval('#gain-error', (e) => e.textContent);
  check(error.includes('controller.switching_gain'), `an out-of-range gain shows the field-named error: "${error}"`);
  await sleep(300);
  await page.screenshot({ path: path.join(shots, 'monitor_gain_error.png') });
  const version = await page.evaluate(() => window.monitor.lastFrame.values[window.monitor.index.parameter_version]);
  check(version === 0, `the refused gain changed nothing (parameter version ${version})`);

  await page.click('#stop');
  const code = await withTimeout(run.exited, 10000, 'the end of the stopped run');
  check(code === 3, `Stop ends the run with exit 3 (got ${code})`);
  const r = JSON.parse(fs.readFileSync(report, 'utf8'));
  check(r.stop && r.stop.reason === 'operator stop', `the report's stop reason: ${r.stop && r.stop.reason}`);
  check(r.stop.periods_after_request <= 2,
    `control periods begun after the loop saw the stop: ${r.stop.periods_after_request} (at most 2)`);
  const period = 1 / r.control_rate;
  console.log(`  stop: seen ${r.stop.seen_after_request_us.toFixed(1)} us after the request, zero torque ` +
    `${r.stop.zero_torque_after_seen_us.toFixed(1)} us after that (a period is ${(period * 1e6).toFixed(1)} us)`);
  check(r.final_parameter_version === 0 && r.parameter_updates === 0, 'the report has no parameter update');
  check(r.operator.some((e) => e.kind === 'gain refused') && r.operator.some((e) => e.kind === 'stop'),
    `the report lists the operator's actions with their times: ${JSON.stringify(r.operator.map((e) => [e.kind, e.run_time_s]))}`);
  const rows = readTrace(trace);
  const versions = new Set([...rows.values()].map((row) => row.parameter_version));
  check(versions.size === 1 && versions.has(0), 'the trace ran one controller throughout');
  await page.close();
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run'],
});
try {
  await faultRun(browser);
  await stopRun(browser);
} catch (e) {
  failed += 1;
  console.log(`FAIL: ${e.stack || e}`);
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
