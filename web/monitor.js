// The page of `seaforce run --monitor` (docs/monitor.md). It draws what the run's telemetry
// stream says and sends only two kinds of request: stop, and a gain change. It knows the columns,
// the fault names and the limits from the stream's `meta` message, never by itself.
'use strict';

const secret = new URLSearchParams(location.search).get('secret') || '';
const kWindow = 5.0;         // seconds of run time in the charts
const kMaxPoints = 200000;   // points kept (about 1000 s at 200 Hz)

const state = {
  meta: null,
  index: {},                 // column name -> position in a frame's values
  columns: {},               // column name -> array of values (every frame received)
  frames: 0,
  lastFrame: null,
  fault: null,               // {time, names, arrivedAt, paintedAt} of the fault on the banner
  ended: false,
  charts: [],
  drawPending: false,
};
window.monitor = state;      // read by tests/monitor/browser_test.mjs

const $ = (id) => document.getElementById(id);
const fmt = (x, digits = 3) => (x === null || x === undefined ? '—' : Number(x).toFixed(digits));

function post(path, body) {
  return fetch(path, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', 'X-Seaforce-Secret': secret },
    body: JSON.stringify(body || {}),
  }).then(async (r) => ({ status: r.status, body: await r.json().catch(() => ({})) }));
}

function makeChart(element, title, series, extraScale) {
  const opts = {
    title, width: element.clientWidth || 800, height: 170,
    scales: { x: { time: false }, y: extraScale || {} },
    series: [{ label: 't [s]', value: (u, v) => fmt(v) }, ...series],
    axes: [{ label: 't [s]' }, {}],
    legend: { live: false },
  };
  const data = [[], ...series.map(() => [])];
  return new uPlot(opts, data, element);
}

function setupCharts(meta) {
  const unit = (name) => meta.columns.find((c) => c.name === name)?.unit || '';
  const limit = meta.torque_limit;
  state.charts = [
    { chart: makeChart($('chart-torque'), `τ_d and τ_s [${unit('tau_s')}]`,
      [{ label: 'τ_d', stroke: '#2563eb' }, { label: 'τ_s', stroke: '#dc2626' }]),
      ys: [(i) => state.columns.tau_d[i], (i) => state.columns.tau_s[i]] },
    { chart: makeChart($('chart-error'), `error τ_s − τ_d [${unit('tau_s')}]`,
      [{ label: 'τ_s − τ_d', stroke: '#7c3aed' }]),
      ys: [(i) => state.columns.tau_s[i] - state.columns.tau_d[i]] },
    { chart: makeChart($('chart-command'), `τ_m, command to the drive, and ±${limit} limit [${unit('tau_command')}]`,
      [{ label: 'τ_m', stroke: '#0f766e' },
       { label: '+limit', stroke: '#9ca3af', dash: [6, 4] },
       { label: '−limit', stroke: '#9ca3af', dash: [6, 4] }]),
      ys: [(i) => state.columns.tau_command[i], () => limit, () => -limit] },
    { chart: makeChart($('chart-w'), `w, the sliding variable [${unit('w')}]`,
      [{ label: 'w', stroke: '#b45309' }]),
      ys: [(i) => state.columns.w[i]] },
  ];
}

function firstIndexAfter(times, t) {
  let lo = 0, hi = times.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (times[mid] < t) lo = mid + 1; else hi = mid; }
  return lo;
}

function draw() {
  state.drawPending = false;
  const times = state.columns.time;
  if (!times || times.length === 0) return;
  const begin = firstIndexAfter(times, times[times.length - 1] - kWindow);
  const x = times.slice(begin);
  for (const { chart, ys } of state.charts) {
    const data = [x];
    for (const y of ys) {
      const values = new Array(x.length);
      for (let k = 0; k < x.length; ++k) values[k] = y(begin + k);
      data.push(values);
    }
    chart.setData(data);
  }
}

function scheduleDraw() {
  if (state.drawPending) return;
  state.drawPending = true;
  requestAnimationFrame(draw);
}

function onMeta(meta) {
  state.meta = meta;
  meta.columns.forEach((c, i) => { state.index[c.name] = i; state.columns[c.name] = []; });
  $('run').textContent = `${meta.scenario}: ${meta.controller} on ${meta.hardware} at ` +
    `${meta.control_rate} Hz, view ${meta.telemetry_rate} Hz` +
    (meta.duration > 0 ? `, ${meta.duration} s` : ', until stopped');
  showGains(meta.gains);
  if (state.charts.length === 0) setupCharts(meta);
}

function showGains(gains) {
  const table = $('gains');
  table.replaceChildren();
  const list = $('gain-fields');
  list.replaceChildren();
  for (const g of gains) {
    const row = table.insertRow();
    row.insertCell().textContent = g.path;
    row.insertCell().textContent = g.value + (g.unit ? ` ${g.unit}` : '');
    const option = document.createElement('option');
    option.value = g.path;
    list.appendChild(option);
  }
}

function showBanner(frame, time) {
  const banner = $('banner');
  const latched = frame.latched.length ? frame.latched.join(', ') : 'none';
  const failing = frame.conditions.length ? frame.conditions.join(', ') : 'none';
  if (!state.fault) {
    state.fault = { time, names: frame.latched.slice(), arrivedAt: performance.now(), paintedAt: null };
    requestAnimationFrame(() => { state.fault.paintedAt = performance.now(); });
  }
  banner.textContent = `FAULT: ${latched} at t = ${fmt(state.fault.time)} s ` +
    `(supervisor ${frame.state}; failing now: ${failing}). Torque is off; ` +
    'the page cannot re-arm the drive.';
  banner.dataset.time = String(state.fault.time);
  banner.hidden = false;
}

function onFrame(frame) {
  const v = frame.values;
  for (const name in state.index) {
    const column = state.columns[name];
    column.push(v[state.index[name]]);
    if (column.length > kMaxPoints) column.shift();
  }
  state.frames += 1;
  state.lastFrame = frame;
  const time = v[state.index.time];
  $('clock').textContent = `t = ${fmt(time, 2)} s`;
  const badge = $('state');
  badge.textContent = frame.state;
  badge.className = `state ${frame.state}`;
  if (frame.state === 'fault' || frame.latched.length > 0) {
    showBanner(frame, time);
  } else if (state.fault) {
    state.fault = null;
    $('banner').hidden = true;
  }
  $('p50').textContent = `${fmt(frame.wakeup.p50_us, 1)} µs`;
  $('p99').textContent = `${fmt(frame.wakeup.p99_us, 1)} µs`;
  $('pmax').textContent = `${fmt(frame.wakeup.max_us, 1)} µs`;
  $('records').textContent = frame.records;
  if (frame.frames_dropped > 0) {
    $('lost-frames').textContent = Number($('lost-frames').textContent) + frame.frames_dropped;
  }
  showLink(frame.link);
  scheduleDraw();
}

function showLink(link) {
  const table = $('link');
  table.replaceChildren();
  for (const [name, value] of Object.entries(link)) {
    const row = table.insertRow();
    row.insertCell().textContent = name.replace('_', ' ');
    row.insertCell().textContent = value;
  }
  const bad = link.dropped + link.lost + link.send_errors + link.foreign;
  const health = $('link-health');
  if (link.sent + link.received === 0) {
    health.textContent = 'in process (sim)';
    health.className = 'health';
  } else {
    health.textContent = bad === 0 ? 'ok' : `${bad} bad`;
    health.className = `health ${bad === 0 ? 'ok' : 'bad'}`;
  }
}

function onOperator(event) {
  const item = document.createElement('li');
  item.textContent = `t = ${fmt(event.run_time)} s (${event.wall_time}): ${event.kind}: ${event.text}`;
  $('log').appendChild(item);
}

function onEnd(end, source) {
  state.ended = true;
  source.close();
  $('ended').textContent = `The run has ended: ${end.summary}`;
  $('ended').hidden = false;
  $('stop').disabled = true;
}

function connect() {
  const source = new EventSource(`/events?secret=${encodeURIComponent(secret)}`);
  source.addEventListener('meta', (e) => onMeta(JSON.parse(e.data)));
  source.addEventListener('frame', (e) => onFrame(JSON.parse(e.data)));
  source.addEventListener('operator', (e) => onOperator(JSON.parse(e.data)));
  source.addEventListener('end', (e) => onEnd(JSON.parse(e.data), source));
  source.onerror = () => {
    if (state.ended) return;
    $('ended').textContent = 'The connection to the run is lost (the run may have ended).';
    $('ended').hidden = false;
  };
}

$('stop').addEventListener('click', async () => {
  state.stopClickedAt = performance.now();
  $('stop').disabled = true;
  const reply = await post('/stop');
  state.stopReply = reply;
  $('stop').textContent = reply.status === 200 ? 'STOPPING' : `STOP refused (${reply.status})`;
});

$('gain-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  const field = $('gain-field').value.trim();
  const value = $('gain-value').value.trim();
  const reply = await post('/gain', { field, value });
  const box = $('gain-error');
  if (reply.body.applied) {
    box.className = 'ok';
    box.textContent = `applied: ${field} = ${value} (parameter version ${reply.body.version})`;
  } else {
    box.className = '';
    box.textContent = reply.body.error || `refused (${reply.status})`;
  }
  if (reply.body.gains) showGains(reply.body.gains);
  state.gainReply = reply;
});

connect();
