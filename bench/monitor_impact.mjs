// What a monitor page costs the real-time loop: the same `seaforce run --hardware sim
// --duration S --out trace.csv` back to back, without --monitor, with --monitor and a viewer
// reading the event stream, and with --monitor and a viewer that opens the event stream and then
// stops reading (a paused socket). Prints, per run, the wake-up latency (p50, p99, max), the
// skipped periods and trace drops from the run's own report, and how far its trace's physical
// columns are from the first run's (they are equal sample for sample when no period was skipped).
//
//   node bench/monitor_impact.mjs [SECONDS]    (default 10; SEAFORCE_BUILD_DIR picks the build)
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const seconds = process.argv[2] || '10';
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const seaforce = path.join(process.env.SEAFORCE_BUILD_DIR || path.join(root, 'build'), 'apps/seaforce/seaforce');
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'seaforce-monitor-impact-'));

function run(name, monitor, attach) {
  const trace = path.join(work, `${name}.csv`);
  const report = path.join(work, `${name}.json`);
  const args = ['run', '--hardware', 'sim', '--duration', seconds, '-q', '--out', trace, '--json', report,
    '--supervisor', 'watchdog_timeout=1'];
  if (monitor) args.push('--monitor', '127.0.0.1:0');
  const child = spawn(seaforce, args, { stdio: ['ignore', 'pipe', 'inherit'] });
  let output = '';
  let attached = null;
  child.stdout.on('data', (d) => {
    output += d;
    const m = /monitor at (http:\/\/\S+)/.exec(output);
    if (m && attach && !attached) attached = attach(m[1]);
  });
  return new Promise((resolve) => child.on('exit', async (code) => {
    if (attached) await (await attached)();
    resolve({ name, code, trace, report: JSON.parse(fs.readFileSync(report, 'utf8')) });
  }));
}

/// A viewer that reads the event stream as the page does (here node's fetch: chromium does not
/// reach the seaforce process on this machine, see docs/monitor.md).
async function reader(url) {
  const u = new URL(url);
  const response = await fetch(`${u.origin}/events${u.search}`);
  const stream = response.body.getReader();
  let frames = 0;
  let open = true;
  const pump = (async () => {
    const decoder = new TextDecoder();
    while (open) {
      const { value, done } = await stream.read().catch(() => ({ done: true }));
      if (done) break;
      frames += (decoder.decode(value).match(/event: frame/g) || []).length;
    }
  })();
  return async () => {
    open = false;
    await pump;
    console.log(`  (the reading viewer received ${frames} frames)`);
  };
}

async function stalled(url) {
  const u = new URL(url);
  const socket = net.connect({ host: u.hostname, port: Number(u.port) });
  socket.on('error', () => {});
  socket.write(`GET /events${u.search} HTTP/1.1\r\nHost: ${u.host}\r\n\r\n`);
  let received = 0;
  socket.on('data', (d) => { received += d.length; socket.pause(); });  // then reads no more
  return async () => { console.log(`  (the stalled viewer read ${received} bytes)`); socket.destroy(); };
}

function columns(file) {
  const [header, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n');
  return { names: header.split(','), rows: rows.map((r) => r.split(',').map(Number)) };
}

function traceDifference(a, b) {
  const physical = ['tau_d', 'tau_s', 'theta_m', 'theta_h', 'omega_m', 'omega_h', 'tau_command', 'state'];
  const n = Math.min(a.rows.length, b.rows.length);
  let max = 0;
  for (const name of physical) {
    const i = a.names.indexOf(name);
    for (let k = 0; k < n; ++k) max = Math.max(max, Math.abs(a.rows[k][i] - b.rows[k][i]));
  }
  return { rows: [a.rows.length, b.rows.length], max };
}

const runs = [];
runs.push(await run('without', false));
runs.push(await run('reading', true, reader));
runs.push(await run('stalled', true, stalled));
const base = columns(runs[0].trace);
console.log(`seaforce run --hardware sim --duration ${seconds}, back to back [us]:`);
console.log('run        exit  p50      p99      max       skipped  dropped  trace rows  max |diff| vs first');
for (const r of runs) {
  const w = r.report.wakeup_latency;
  const d = traceDifference(base, columns(r.trace));
  console.log(`${r.name.padEnd(10)} ${String(r.code).padEnd(5)} ${w.p50_us.toFixed(1).padEnd(8)} ` +
    `${w.p99_us.toFixed(1).padEnd(8)} ${w.max_us.toFixed(1).padEnd(9)} ${String(r.report.skipped_periods).padEnd(8)} ` +
    `${String(r.report.trace.dropped).padEnd(8)} ${String(d.rows[1]).padEnd(11)} ${d.max}`);
}
fs.rmSync(work, { recursive: true });
