// Opens sweep reports (twin/sweep_page.html, issue 27 item 4) in headless Chromium and checks
// what an engineer reads: the sweep's verdict first, a red FAIL badge on every failing point
// (and a green PASS on the others), numeric axes titled with the parameter's meaning and
// unit, and a grid's heat map with its failing cells outlined. The failing sweep's page goes
// to docs/img/sweep_failing.png (docs/sweeps.md). Env: SAMPLELINE_BIN, SAMPLELINE_SOURCE_DIR,
// SAMPLELINE_WEB_DIR.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, copyFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const require = createRequire(join(process.env.SAMPLELINE_WEB_DIR, 'package.json'));
const { chromium } = require('playwright-core');
const bin = process.env.SAMPLELINE_BIN, src = process.env.SAMPLELINE_SOURCE_DIR;

async function withPage(file, shot, inspect) {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'] });
  try {
    const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
    const errors = [];
    page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', e => errors.push(String(e)));
    await page.route('**/*', r => r.request().url().startsWith('file://') ? r.continue() : r.abort());
    await page.goto('file://' + file);
    await page.waitForSelector('body[data-rendered="true"]', { timeout: 20000 });
    const result = await inspect(page);
    if (shot) await page.screenshot({ path: shot, fullPage: true });
    return { result, errors };
  } finally {
    await browser.close();
  }
}

const rows = (page, id) => page.evaluate(id => [...document.querySelectorAll('#' + id + ' tr')].map(r => [...r.cells].map(c => ({ text: c.textContent, cls: c.className, badge: c.querySelector('.badge') ? c.querySelector('.badge').className : '' }))), id);
const charts = page => page.evaluate(() => [...document.querySelectorAll('canvas')].map(c => {
  const ch = Chart.getChart(c);
  return { id: c.id, drawn: !!ch, xType: ch.options.scales.x.type, xTitle: ch.options.scales.x.title.text,
           points: ch.data.datasets.reduce((n, d) => n + d.data.filter(x => x && x.y !== null).length, 0) };
}));

// The delay sweep of tests/twin/sweep_verdict_test.cc: the head reaches the vezin 125.36 s
// after the cut, so of 100, 118, 125 and 130 s only 130 s fails (head and increments).
function delaySweep(dir, relaxed) {
  copyFileSync(join(src, 'scenarios/cds_original.yaml'), join(dir, 'base.yaml'));
  writeFileSync(join(dir, 'sweep.yaml'), 'name: delay\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [100, 118, 125, 130]\n' +
    'replicates: 2\nseed: 1\ncycles: 2\npass_model: geometric\n');
  const args = ['sweep', 'sweep.yaml', '--out', 'out'].concat(relaxed ? ['--set', 'rules.max_cutter_speed_cm_per_s=65'] : []);
  return spawnSync(bin, args, { encoding: 'utf8', cwd: dir });
}

test('a sweep report puts a red FAIL badge on each failing point and its verdict first', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-sweep-page-'));
  const run = delaySweep(dir, false);
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const { result, errors } = await withPage(join(dir, 'out/delay/report.html'), join(src, 'docs/img/sweep_failing.png'), async page => ({
    banner: await page.evaluate(() => { const f = document.getElementById('content').firstElementChild; return { id: f.id, cls: f.className, text: f.textContent }; }),
    table: await rows(page, 'summary-table'), charts: await charts(page) }));
  assert.deepEqual(errors, []);
  assert.equal(result.banner.id, 'verdict');
  assert.equal(result.banner.cls, 'fail');
  // The shipped plant's speed rule fails everywhere (issue 30): said once, up front.
  assert.match(result.banner.text, /^4 of 4 points fail/);
  assert.match(result.banner.text, /at every point: sampling rule vezin_speed_at_most_0\.6/);
  // 130 s: the head and the increments of every cycle, and the taken-increments rule.
  assert.match(result.banner.text, /besides it, 1 of 4 points fail: vezin\.delay_s 130 s \(3 checks\)/);
  const body = result.table.slice(1);
  assert.equal(body.length, 4);
  for (const r of body) assert.equal(r[1].badge, 'badge fail', r[0].text);  // the speed rule
  assert.match(body[3][2].text, /timing increment_head_after_vezin_start failed 4 of 4 cycles/);
  assert.doesNotMatch(body[2][2].text, /timing/);
  // One failure-rate chart and one per class, each on the parameter's numeric axis.
  assert.equal(result.charts.length, 1 + 5);
  for (const c of result.charts) {
    assert.ok(c.drawn && c.points > 0, c.id);
    assert.equal(c.xType, 'linear', c.id);
    assert.equal(c.xTitle, 'Vezin start after each primary cut (s)');
  }
});

test('with the speed rule relaxed only the late point carries FAIL, the others PASS', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-sweep-page-'));
  const run = delaySweep(dir, true);
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const { result, errors } = await withPage(join(dir, 'out/delay/report.html'), null, page => rows(page, 'summary-table'));
  assert.deepEqual(errors, []);
  assert.deepEqual(result.slice(1).map(r => r[1].badge), ['badge pass', 'badge pass', 'badge pass', 'badge fail']);
});

test('a grid shows a heat map over both parameters with the failing cells outlined', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-grid-page-'));
  copyFileSync(join(src, 'scenarios/cds_original.yaml'), join(dir, 'base.yaml'));
  // As tests/twin/sweep_verdict_test.cc's grid: only 130 s with belt 2 at 10 cm/s fails.
  writeFileSync(join(dir, 'grid.yaml'), 'name: grid\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [110, 130]\n' +
    'by: {parameter: belts.belt_2.speed_cm_per_s, values: [8, 10]}\nreplicates: 1\ncycles: 1\npass_model: geometric\n');
  const run = spawnSync(bin, ['sweep', 'grid.yaml', '--out', 'out', '--set', 'rules.max_cutter_speed_cm_per_s=65'], { encoding: 'utf8', cwd: dir });
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const { result, errors } = await withPage(join(dir, 'out/grid/report.html'), null, page => rows(page, 'heat-map'));
  assert.deepEqual(errors, []);
  assert.deepEqual(result[0].map(c => c.text).slice(1), ['8', '10']);
  assert.deepEqual(result.slice(1).map(r => r[0].text), ['110', '130']);
  const cells = result.slice(1).map(r => r.slice(1).map(c => c.cls));
  assert.deepEqual(cells, [['cell pass', 'cell pass'], ['cell pass', 'cell fail']]);
  assert.match(result[2][2].text, /FAIL/);
});
