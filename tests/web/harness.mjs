// Shared pieces of the dashboard's browser tests: start the dashboard and a publisher,
// drive headless Chromium (/usr/bin/chromium through playwright-core), read what the page
// shows and compare it with what was published.
//
// The tests run inside a private network namespace (in_netns.sh), so udpm:// multicast and
// the page's HTTP stay on its loopback.
//
// Parameters (environment; CMake sets the first ones):
//   SAMPLELINE_DASHBOARD            the dashboard program (sampleline-dashboard, or a
//                                   wrapper that runs `sampleline dashboard "$@"`)
//   SAMPLELINE_SCRIPTED_PUBLISHER   the default publisher (sampleline-scripted-publisher)
//   SAMPLELINE_WEB_DIR, CHROMIUM, LCM_LOGPLAYER, SAMPLELINE_TEST_OUT (screenshots, logs)
//   SAMPLELINE_DASHBOARD_PUBLISHER  optional: the publisher command as a JSON array, with
//                                   placeholders {url} {seed} {expected} {log} {rate}
//                                   {realtime} {stop_after_cycle} {out_dir} (a fresh folder
//                                   per run), e.g. the twin itself:
//     '["build/sampleline","run","scenarios/cds_original.yaml","--cycles","3",
//       "--seed","{seed}","--realtime","{realtime}","--lcm-url","{url}","--out","{out_dir}"]'
//                                   {rate} is the scripted publisher's pace, {realtime} the
//                                   twin's (simulated s per wall s); rate 0 means unpaced,
//                                   and so realtime 0 unless a test asks for another.
//   SAMPLELINE_DASHBOARD_EXPECTED_FILE  optional: where that publisher leaves the expected
//                                   values, same placeholders, e.g.
//                                   '{out_dir}/cds_original/results.json'
//   SAMPLELINE_DASHBOARD_LOG_FILE   optional: where that publisher writes its LCM log
//                                   (replay test), same placeholders
//   SAMPLELINE_DASHBOARD_REPLAY_SPEED  optional: lcm-logplayer --speed in the replay test (20)
//   SAMPLELINE_DASHBOARD_EXPECTED_ADAPTER  optional: a JS module whose `toExpected(json)`
//                                   turns that file into the form below; results_adapter.mjs
//                                   does it for the twin's results.json.
//
// Expected values (what the scripted publisher writes to --expected):
//   { "increments": [{ "cycle", "index", "sample_total_kg", "extraction_pct": [..|null] }],
//     "cycles": [{ "cycle", "increments", "sample_total_kg", "extraction_pct": [..|null],
//                  "verdicts": [{ "rule", "verdict": "pass"|"warn"|"fail" }] }],
//     "alarms": [{ "rule", "severity" }], "end_s": <simulated end time, s>,
//     "tolerance": <optional relative tolerance; absent: the page must show the exact doubles> }

import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

// A 4 MB receive buffer (docs/platform-notes.md): with the kernel's default a starved
// subscriber thread on a loaded 2-core machine loses bursts.
export const LCM_URL = 'udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4000000';
const env = process.env;
export const OUT_DIR = env.SAMPLELINE_TEST_OUT || path.resolve('build/tests/web/out');
fs.mkdirSync(OUT_DIR, { recursive: true });

function required(name) {
  const value = env[name];
  if (!value) throw new Error(`${name} is not set (run the test through ctest)`);
  return value;
}

const { chromium } = await import(
  pathToFileURL(path.join(required('SAMPLELINE_WEB_DIR'), 'node_modules/playwright-core/index.mjs')).href);

// ---------- processes ----------
const children = new Set();
process.on('exit', () => { for (const c of children) { try { c.kill('SIGKILL'); } catch { /* gone */ } } });

// Process output goes to OUT_DIR/<test file>-<process>.log, fresh for each run of a test file.
const LOG_PREFIX = path.basename(process.argv[1] || 'test').replace(/\.test\.mjs$/, '');
const logsStarted = new Set();

function start(argv, name) {
  const child = spawn(argv[0], argv.slice(1), { stdio: ['ignore', 'pipe', 'pipe'] });
  children.add(child);
  const logPath = path.join(OUT_DIR, `${LOG_PREFIX}-${name}.log`);
  const logFile = fs.createWriteStream(logPath, { flags: logsStarted.has(logPath) ? 'a' : 'w' });
  logsStarted.add(logPath);
  logFile.write(`$ ${argv.join(' ')}\n`);
  child.stdout.pipe(logFile, { end: false });
  child.stderr.pipe(logFile, { end: false });
  child.done = new Promise((resolve) => child.on('exit', (code, signal) => {
    children.delete(child);
    resolve(code === null ? signal : code);
  }));
  return child;
}

/// Starts the dashboard on `url`; resolves when it prints the page's address.
export async function startDashboard({ url = LCM_URL, port = 0, args = [] } = {}) {
  const child = start([required('SAMPLELINE_DASHBOARD'), '--lcm-url', url, '--port', String(port), ...args],
    'dashboard');
  const pageUrl = await new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('dashboard did not start: ' + out)), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /serving (http:\/\/\S+)/.exec(out);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.done.then((code) => reject(new Error(`dashboard exited (${code}): ${out}`)));
  });
  return {
    child,
    pageUrl,
    port: Number(new URL(pageUrl).port),
    async stop() {
      child.kill('SIGTERM');
      assert.equal(await child.done, 0, 'dashboard exits cleanly on SIGTERM');
    },
  };
}

/// Starts a publisher for one run; `done` resolves to its exit code, `expectedFile` is
/// where the expected values will be once it is done. `rate` paces the scripted publisher
/// and `realtime` the twin (50: a 1200 s cycle in 24 s); 0 runs either unpaced.
/// `twinArgs` are added to the twin's command (SAMPLELINE_DASHBOARD_PUBLISHER), `args` to the
/// scripted publisher's.
export function startPublisher({ url = LCM_URL, seed = 1, expected, log = '', rate = 20,
  realtime = rate === 0 ? 0 : 50, stopAfterCycle = -1, args = [], twinArgs = [] }) {
  const outDir = path.join(OUT_DIR, `run-${path.basename(expected, '.json')}`);
  fs.rmSync(outDir, { recursive: true, force: true });
  fs.mkdirSync(outDir, { recursive: true });
  const values = { url, seed: String(seed), expected, log, rate: String(rate), realtime: String(realtime),
    stop_after_cycle: String(stopAfterCycle), out_dir: outDir };
  const fill = (a) => a.replace(/\{(\w+)\}/g, (_, k) => (k in values ? values[k] : `{${k}}`));
  let argv;
  if (env.SAMPLELINE_DASHBOARD_PUBLISHER) {
    argv = JSON.parse(env.SAMPLELINE_DASHBOARD_PUBLISHER).map(fill);
    argv.push(...twinArgs);
  } else {
    argv = [required('SAMPLELINE_SCRIPTED_PUBLISHER'), '--lcm-url', url, '--seed', String(seed),
      '--expected', expected, '--rate', String(rate), '--stop-after-cycle', String(stopAfterCycle)];
    if (log) argv.push('--log', log);
    argv.push(...args);  // scripted publisher only
  }
  const child = start(argv, 'publisher');
  child.expectedFile = env.SAMPLELINE_DASHBOARD_EXPECTED_FILE ? fill(env.SAMPLELINE_DASHBOARD_EXPECTED_FILE) : expected;
  child.logFile = env.SAMPLELINE_DASHBOARD_LOG_FILE ? fill(env.SAMPLELINE_DASHBOARD_LOG_FILE) : log;
  return child;
}

/// Any program, its output logged like the others'; `done` resolves to its exit code.
export function startProcess(argv, name) {
  return start(argv, name);
}

export function replayLog(log, { url = LCM_URL, speed = 20 } = {}) {
  return start([required('LCM_LOGPLAYER'), `--speed=${speed}`, `--lcm-url=${url}`, log], 'logplayer');
}

export async function loadExpected(file) {
  const raw = JSON.parse(fs.readFileSync(file, 'utf8'));
  if (env.SAMPLELINE_DASHBOARD_EXPECTED_ADAPTER) {
    const adapter = await import(pathToFileURL(path.resolve(env.SAMPLELINE_DASHBOARD_EXPECTED_ADAPTER)).href);
    return adapter.toExpected(raw);
  }
  return raw;
}

// ---------- browser ----------
export async function launchBrowser() {
  // playwright-core adds --headless and a fresh --user-data-dir of its own.
  return chromium.launch({
    executablePath: env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    timeout: 30000,
  });
}

export async function openDashboard(browser, pageUrl) {
  const page = await browser.newPage({ viewport: { width: 1360, height: 1500 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  // Nothing may leave for another host: the page is offline by construction.
  const foreign = [];
  page.on('request', (r) => { if (!r.url().startsWith(pageUrl)) foreign.push(r.url()); });
  await page.goto(pageUrl);
  page.errors = errors;
  page.foreignRequests = foreign;
  return page;
}

/// What the page shows: tables read from the DOM, header fields and banner.
export async function readPage(page) {
  return page.evaluate(() => {
    const rows = (sel) => [...document.querySelectorAll(sel)];
    return {
      run: document.getElementById('run-id').textContent,
      simTime: document.getElementById('sim-time').textContent,
      simTimeS: document.getElementById('sim-time').dataset.simTimeS,
      twinState: document.getElementById('twin-state').textContent,
      conn: document.getElementById('conn').dataset.state,
      banner: document.getElementById('banner').hidden ? '' : document.getElementById('banner').textContent,
      increments: rows('#increments tbody tr').map((tr) => ({
        cycle: Number(tr.dataset.cycle),
        index: Number(tr.dataset.index),
        sample_total_kg: Number(tr.dataset.sampleTotalKg),
        extraction_pct: JSON.parse(tr.dataset.extractionPct),
        shown_total: tr.querySelector('.sample-total-kg').textContent,
        shown_extraction: [...tr.querySelectorAll('.extraction')].map((td) => td.textContent),
      })),
      cycles: rows('#cycles tbody tr[data-cycle]').map((tr) => ({
        cycle: Number(tr.dataset.cycle),
        increments: Number(tr.querySelector('.increments').textContent),
        sample_total_kg: Number(tr.dataset.sampleTotalKg),
        extraction_pct: JSON.parse(tr.dataset.extractionPct),
        shown_total: tr.querySelector('.sample-total-kg').textContent,
        shown_extraction: [...tr.querySelectorAll('.extraction')].map((td) => td.textContent),
        // The verdicts are on the row under the cycle's.
        verdicts: [...document.querySelectorAll(`#cycles tr[data-verdicts-for="${tr.dataset.cycle}"] .verdict`)].map((b) => ({
          rule: b.dataset.rule, verdict: b.classList[1], shown: b.textContent })),
      })),
      alarms: rows('#alarms li[data-rule]').map((li) => ({ rule: li.dataset.rule, severity: li.dataset.severity })),
      stations: rows('#stations tbody tr').map((tr) => tr.dataset.station),
      stationModes: Object.fromEntries(rows('#stations tbody tr').map((tr) => [tr.dataset.station, tr.cells[3].textContent])),
      replicate: document.getElementById('replicate').textContent,
      alarmTotal: Number(document.getElementById('alarm-total').dataset.count || 0),
      cycleShown: document.getElementById('current-cycle').textContent,
      speed: document.getElementById('rtf').dataset.speed,
      speedShown: document.getElementById('rtf').textContent,
      replay: document.getElementById('rtf').dataset.replay,
      cycleHead: [...document.querySelectorAll('#cycles thead th')].map((th) => th.textContent),
      cycleNumbers: rows('#cycles tbody tr[data-cycle]').map((tr) => tr.cells[0].textContent),
      piles: rows('#piles .pile').map((d) => ({ belt: d.dataset.belt, empty: d.dataset.empty === 'yes',
        total_kg: Number(d.dataset.totalKg), length_m: Number(d.dataset.lengthM),
        label: d.querySelector('.pile-label').textContent,
        first_cell_m: window.sampleline.state.piles.get(d.dataset.belt)?.first_cell_m ?? null })),
    };
  });
}

export async function waitForPage(page, predicate, { timeout = 30000, what = 'condition' } = {}) {
  const until = Date.now() + timeout;
  let last;
  while (Date.now() < until) {
    last = await readPage(page);
    if (predicate(last)) return last;
    await new Promise((r) => setTimeout(r, 200));
  }
  const counts = last ? ` (${last.cycles.length} cycles, ${last.increments.length} increments)` : '';
  throw new Error(`timed out waiting for ${what}${counts}; page shows ${JSON.stringify(last).slice(0, 2000)}`);
}

// The page's own rounding (dashboard.js fmt): what a person reads.
const shown = (x, digits) => (x === null || x === undefined ? '—'
  : Number.isInteger(Number(x)) ? String(Number(x)) : Number(x).toFixed(digits));

function assertClose(actual, wanted, tolerance, what) {
  if (!tolerance) {
    assert.deepEqual(actual, wanted, what);
    return;
  }
  const close = (a, b) => (a === null || b === null ? a === b
    : Math.abs(a - b) <= tolerance * Math.max(Math.abs(a), Math.abs(b), 1e-300));
  const ok = Array.isArray(wanted)
    ? Array.isArray(actual) && actual.length === wanted.length && wanted.every((w, i) => close(actual[i], w))
    : close(actual, wanted);
  assert.ok(ok, `${what}: ${JSON.stringify(actual)} vs ${JSON.stringify(wanted)} (relative tolerance ${tolerance})`);
}

/// Every expected increment and cycle is on the page, with the published values exactly
/// (data attributes carry the full doubles) and as displayed (rounded text).
export function assertPageMatches(view, expected) {
  const tol = expected.tolerance || 0;
  const byKey = new Map(view.increments.map((r) => [`${r.cycle}:${r.index}`, r]));
  assert.equal(view.increments.length, expected.increments.length, 'number of increment rows');
  for (const e of expected.increments) {
    const r = byKey.get(`${e.cycle}:${e.index}`);
    assert.ok(r, `increment ${e.cycle}:${e.index} is on the page`);
    assertClose(r.sample_total_kg, e.sample_total_kg, tol, `increment ${e.cycle}:${e.index} sample kg`);
    assertClose(r.extraction_pct, e.extraction_pct, tol, `increment ${e.cycle}:${e.index} extraction`);
    assert.equal(r.shown_total, shown(e.sample_total_kg, 6));
    assert.deepEqual(r.shown_extraction, e.extraction_pct.map((x) => shown(x, 3)));
  }
  const cycles = new Map(view.cycles.map((r) => [r.cycle, r]));
  assert.equal(view.cycles.length, expected.cycles.length, 'number of cycle rows');
  for (const e of expected.cycles) {
    const r = cycles.get(e.cycle);
    assert.ok(r, `cycle ${e.cycle} is on the page`);
    assert.equal(r.increments, e.increments, `cycle ${e.cycle} increments`);
    assertClose(r.sample_total_kg, e.sample_total_kg, tol, `cycle ${e.cycle} sample kg`);
    assertClose(r.extraction_pct, e.extraction_pct, tol, `cycle ${e.cycle} extraction`);
    assert.equal(r.shown_total, shown(e.sample_total_kg, 6));
    assert.deepEqual(r.shown_extraction, e.extraction_pct.map((x) => shown(x, 3)));
    assert.deepEqual(r.verdicts.map(({ rule, verdict }) => ({ rule, verdict })), e.verdicts,
      `cycle ${e.cycle} verdicts`);
    for (const v of r.verdicts) assert.equal(v.shown, `${v.rule}: ${v.verdict}`);
  }
  if (expected.alarms) {
    assert.deepEqual([...view.alarms].reverse(), expected.alarms, 'alarms (the page lists the newest first)');
  }
}

export const complete = (expected) => (view) =>
  view.cycles.length === expected.cycles.length && view.increments.length === expected.increments.length;

export async function screenshot(page, name) {
  const file = path.join(OUT_DIR, name);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}
