// Opens generated report.html pages in headless Chromium (playwright-core driving Debian's
// /usr/bin/chromium) and checks what an engineer reads there against results.json: the
// verdict banner first, the sample mass and increments, the alarms with their times, the
// scenario as run, the size distribution, one chosen replicate and cycle, and no console
// errors. The screenshots of a clean and a failing run go to docs/img/ (the README and
// docs/outputs.md show them). Env: SAMPLELINE_BIN, SAMPLELINE_SOURCE_DIR, SAMPLELINE_WEB_DIR.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, mkdirSync, copyFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const require = createRequire(join(process.env.SAMPLELINE_WEB_DIR, 'package.json'));
const { chromium } = require('playwright-core');
const bin = process.env.SAMPLELINE_BIN, src = process.env.SAMPLELINE_SOURCE_DIR;
const imgDir = join(src, 'docs/img');

const launch = () => chromium.launch({
  executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync'] });

// Opens `file`, runs `inspect(page)` after the page says it rendered, saves a screenshot.
async function withReport(file, shot, inspect) {
  const browser = await launch();
  try {
    const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
    const errors = [];
    page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', e => errors.push(String(e)));
    // The page is standalone: block every request that is not the file itself.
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

const tableRows = (page, id) => page.evaluate(id => [...document.querySelectorAll('#' + id + ' tr')].map(r => [...r.cells].map(c => c.textContent)), id);
const charts = page => page.evaluate(() => [...document.querySelectorAll('canvas')].map(c => {
  const ch = Chart.getChart(c);
  return { id: c.id, drawn: !!ch, datasets: ch ? ch.data.datasets.length : 0,
           points: ch ? ch.data.datasets.reduce((n, d) => n + d.data.filter(x => x !== null && !(x && x.y === null)).length, 0) : 0,
           xType: ch && ch.options.scales.x ? ch.options.scales.x.type : null,
           xTitle: ch && ch.options.scales.x && ch.options.scales.x.title ? ch.options.scales.x.title.text : null };
}));
const sum = a => a.reduce((s, x) => s + x, 0);

// Checks shared by both runs: each figure on the page is what results.json holds.
async function checkRunPage(page, results) {
  // The verdict banner is the first thing in the page's content and says what results.json says.
  const banner = await page.evaluate(() => {
    const first = document.getElementById('content').firstElementChild;
    return { id: first.id, cls: first.className, text: first.textContent };
  });
  assert.equal(banner.id, 'verdict');
  assert.equal(banner.cls, results.verdict.overall);
  // Version, seed and pass model are in the header.
  const meta = await page.textContent('#meta');
  assert.ok(meta.includes(results.version) && meta.includes('seed ' + results.base_seed) && meta.includes(results.pass_model), meta);
  // One mass row per replicate and cycle, numbered from 1, with the increments and sample mass of results.json.
  const mass = await tableRows(page, 'mass-table');
  const cycles = results.replicates.flatMap(r => r.cycles.map(c => ({ r: r.replicate + 1, c })));
  assert.equal(mass.length, 1 + cycles.length);
  cycles.forEach(({ r, c }, k) => {
    assert.equal(mass[1 + k][0], String(r));
    assert.equal(mass[1 + k][1], String(c.cycle + 1));
    assert.equal(mass[1 + k][2], String(c.vezin_increments.length));
    assert.equal(mass[1 + k][3], c.mass_balance.sample_kg.toFixed(3));
  });
  // Every parameter of the scenario as run, with the default flag of results.json.
  const params = await tableRows(page, 'parameters-table');
  assert.equal(params.length, 1 + results.parameters.length);
  results.parameters.forEach((p, k) => {
    assert.equal(params[1 + k][0], p.key);
    assert.equal(params[1 + k][1], p.value);
    assert.equal(params[1 + k][4], p.is_default ? 'default' : 'changed');
  });
  // No lower limit below 0 (statistics.h: the interval is cut at 0).
  const summary = await tableRows(page, 'summary-table');
  const low = summary.find(r => r[0] === 'lower limit');
  low.slice(1).forEach(x => assert.ok(x === '\u2013' || parseFloat(x) >= 0, 'lower limit ' + x));
  // The size distribution: feed, primary increments and sample, each summing to 100 %.
  const dist = await tableRows(page, 'distribution-table');
  for (const row of dist.slice(1, 4)) {
    const v = row.slice(1).filter(x => x !== '\u2013').map(parseFloat);
    if (v.length) assert.ok(Math.abs(sum(v) - 100) < 0.05, row.join(' '));
  }
  const cs = await charts(page);
  assert.deepEqual(cs.map(c => c.id).sort(), ['chart-composite', 'chart-distribution', 'chart-increments', 'chart-timeline']);
  for (const c of cs) assert.ok(c.drawn, c.id);
  assert.equal(cs.find(c => c.id === 'chart-distribution').datasets, 3);
}

test('report of a clean run: banner pass, every cycle, the scenario as run', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-report-'));
  // The plant as built with its default pass model (the particle stage), in triplicate.
  // A relative path, as a user types it (the page shows the source; no machine path in docs/img).
  // The rule of thumb relaxed to 0.65 m/s: the plant's vezin meets the stream's outer edge at
  // 0.635 m/s and fails the 0.6 m/s rule there (issue 30); this page is the clean run's.
  execFileSync(bin, ['run', 'scenarios/cds_original.yaml', '--replicates', '3', '--out', dir,
    '--set', 'rules.max_cutter_speed_cm_per_s=65'], { stdio: 'ignore', cwd: src });
  const results = JSON.parse(readFileSync(join(dir, 'cds_original/results.json')));
  assert.equal(results.verdict.overall, 'pass');
  const shot = join(dir, 'report_clean.png');
  const { result, errors } = await withReport(join(dir, 'cds_original/report.html'), shot, async page => {
    await checkRunPage(page, results);
    const summary = await tableRows(page, 'summary-table');
    // Header + 3 replicates + target, mean, half-width, low, high, std, variance and the
    // expected count (issue 30).
    assert.equal(summary.length, 1 + 3 + 8);
    // Column headers are the class labels (docs/outputs.md) and the cells what results.json holds.
    assert.deepEqual(summary[0].slice(1), results.class_labels);
    results.replicates.forEach((rep, i) => rep.composite_extraction_pct.forEach((e, j) =>
      assert.equal(summary[1 + i][1 + j], e === null ? '\u2013' : e.toFixed(2))));
    assert.equal(await page.textContent('#alarms'), 'No alarm or event in any replicate.');
    // The per-increment chart holds one point per class and increment of the chosen cycle
    // where the class was fed (the landing kernel's thin tails feed some passes fines only).
    const incs = results.replicates[0].cycles[0].vezin_increments;
    const fed = incs.reduce((n, inc) => n + inc.extraction_pct.filter(e => e !== null).length, 0);
    assert.ok(fed > 0);
    assert.equal((await charts(page)).find(c => c.id === 'chart-increments').points, fed);
    return true;
  });
  assert.deepEqual(errors, []);
  assert.ok(result);
  mkdirSync(imgDir, { recursive: true });
  copyFileSync(shot, join(imgDir, 'report_clean.png'));
});

test('report of a failing run: why it failed first, alarms with times, any replicate and cycle', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-report-fail-'));
  // The vezin started 150 s after the cut (30 s late: the burden, and the grains the landing
  // kernel throws back behind it, have passed when it starts; tests/twin/cli_output_test.cc),
  // a belt stop and a missed park flag: the run must fail, say why and list the alarms.
  const scenario = join(dir, 'late_vezin.yaml');
  writeFileSync(scenario, 'name: late_vezin\nvezin: {delay_s: 150}\ncycles: 2\nreplicates: 2\n' +
    'faults:\n  - {kind: belt_stop, time_s: 30, duration_s: 20, target: sample_belt_1}\n' +
    '  - {kind: sensor_miss, time_s: 850, count: 1}\n');
  const run = spawnSync(bin, ['run', 'late_vezin.yaml', '--out', dir], { encoding: 'utf8', cwd: dir });
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const results = JSON.parse(readFileSync(join(dir, 'late_vezin/results.json')));
  assert.equal(results.verdict.overall, 'fail');
  const shot = join(dir, 'report_failing.png');
  const { errors } = await withReport(join(dir, 'late_vezin/report.html'), shot, async page => {
    await checkRunPage(page, results);
    const failures = await page.evaluate(() => [...document.querySelectorAll('#verdict-failures li')].map(x => x.textContent));
    assert.equal(failures.length, results.verdict.failures.length);
    assert.ok(failures.some(x => x.includes('took no increment')), failures.join('\n'));
    // Every alarm and event of every replicate, with its time.
    const alarms = await tableRows(page, 'alarms-table');
    const expected = results.replicates.flatMap(r => r.alarms.map(a => [String(r.replicate + 1), a.time_s.toFixed(3), a.severity, a.rule]));
    assert.equal(alarms.length, 1 + expected.length);
    assert.ok(expected.length >= 4, 'two alarms per replicate at least');
    expected.forEach((e, k) => assert.deepEqual(alarms[1 + k].slice(0, 4), e));
    // The changed parameters are marked.
    const params = await tableRows(page, 'parameters-table');
    assert.deepEqual(params.find(r => r[0] === 'vezin.delay_s').slice(1, 2).concat(params.find(r => r[0] === 'vezin.delay_s')[4]), ['150', 'changed']);
    // Choose replicate 2, cycle 2: the timing table and the charts follow.
    await page.selectOption('#replicate-select', '1');
    await page.selectOption('#cycle-select', '1');
    const timing = await tableRows(page, 'timing-table');
    const want = results.replicates[1].timing_checks.filter(c => c.cycle === 1);
    assert.equal(timing.length, 1 + want.length);
    timing.slice(1).forEach((row, k) => assert.deepEqual(row.slice(0, 4), [want[k].rule, want[k].verdict, '2', '2']));
    const tl = (await charts(page)).find(c => c.id === 'chart-timeline');
    assert.ok(tl.points > 0);
    // Back to cycle 1 for the screenshot.
    await page.selectOption('#replicate-select', '0');
    return true;
  });
  assert.deepEqual(errors, []);
  mkdirSync(imgDir, { recursive: true });
  copyFileSync(shot, join(imgDir, 'report_failing.png'));
});

// A long run (more than 200 replicate-cycles, docs/outputs.md "Long runs"): the cycle
// table becomes the distribution over the cycles, each figure from results.json.
test('report of a long run: the cycles as a distribution, the odd ones listed', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-report-long-'));
  spawnSync(bin, ['run', 'scenarios/cds_original.yaml', '--pass-model', 'geometric', '--replicates', '2',
                  '--cycles', '101', '--set', 'feed.rate_fluctuation_pct=10', '--out', dir], { stdio: 'ignore', cwd: src });
  const results = JSON.parse(readFileSync(join(dir, 'cds_original/results.json')));
  const cycles = results.replicates.flatMap(r => r.cycles);
  assert.equal(cycles.length, 202);
  const { result, errors } = await withReport(join(dir, 'cds_original/report.html'), null, async page => {
    const rows = await tableRows(page, 'mass-summary');
    assert.deepEqual(rows[0], ['per cycle', 'min', '5 %', 'median', 'mean', '95 %', 'max']);
    assert.equal(rows.length, 1 + 4);
    // Increments per cycle: min, median (the element at floor(n / 2) of the sorted list) and max.
    const n = cycles.map(c => c.vezin_increments.length).sort((a, b) => a - b);
    assert.deepEqual([rows[1][1], rows[1][3], rows[1][6]], [n[0], n[101], n[201]].map(String));
    const kg = cycles.map(c => c.composite.sample_kg);
    assert.equal(rows[2][4], (sum(kg) / kg.length).toFixed(3));
    // Only the cycles that failed a timing check or were cut short are listed.
    const odd = results.replicates.flatMap(r => r.cycles.filter(c => !c.complete ||
      r.timing_checks.some(t => t.cycle === c.cycle && t.verdict === 'fail')));
    assert.equal((await tableRows(page, 'mass-table')).length, odd.length ? 1 + odd.length : 0);
    return true;
  });
  assert.deepEqual(errors, []);
  assert.ok(result);
});

// The sweep's page: tests/twin/sweep_report.test.mjs (issue 27 item 4).

// `compare` (issue 27 item 1): a what-if that fails where its baseline passes says so at
// the top of the page; the table of paired differences and its plot hold compare.json's
// figures; both runs' timing checks and rules side by side.
test('a comparison page says first what the what-if newly fails, then the paired differences', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sampleline-compare-report-'));
  // Tiny geometric runs with a fluctuating feed (replicates differ); the what-if's vezin
  // starts 127 s after the cut, 1.8 s after the burden's head (rigid stream: head 125.2 s
  // after the cut, tests/twin/cli_output_test.cc): it fails the head check but still cuts.
  const tiny = 'replicates: 3\ncycles: 1\npass_model: geometric\nfeed: {rate_fluctuation_pct: 20, rate_fluctuation_period_s: 700}\n';
  writeFileSync(join(dir, 'base.yaml'), 'name: base\n' + tiny);
  writeFileSync(join(dir, 'late.yaml'), 'name: late\n' + tiny + 'vezin: {delay_s: 127}\n');
  const run = spawnSync(bin, ['compare', 'base.yaml', 'late.yaml', '--out', 'out'], { encoding: 'utf8', cwd: dir });
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const cmp = JSON.parse(readFileSync(join(dir, 'out/compare.json')));
  assert.ok(cmp.headline.startsWith('WHAT-IF FAILS WHERE THE BASELINE PASSES'), cmp.headline);
  const shot = join(dir, 'compare.png');
  const { errors } = await withReport(join(dir, 'out/compare.html'), shot, async page => {
    const first = await page.evaluate(() => {
      const f = document.getElementById('content').firstElementChild;
      return { id: f.id, cls: f.className, headline: f.querySelector('.headline').textContent };
    });
    assert.deepEqual(first, { id: 'verdict', cls: 'fail', headline: cmp.headline });
    const rows = await tableRows(page, 'compare-table');
    assert.deepEqual(rows[0].slice(1), cmp.classes.map(c => c.label));
    const row = name => rows.find(r => r[0] === name).slice(1);
    assert.deepEqual(row('mean difference'), cmp.classes.map(c => c.difference.mean === null ? '\u2013' : c.difference.mean.toFixed(2)));
    assert.deepEqual(row('replicates needed'), cmp.classes.map(c => c.replicates_needed.text));
    // The plot: per class the interval, the mean, each replicate's difference and the zero line.
    const diff = (await charts(page)).find(c => c.id === 'chart-differences');
    const known = x => x !== null;
    const points = cmp.classes.reduce((n, c) => n + known(c.difference.low) + known(c.difference.mean) +
                                                 c.differences.filter(known).length + 1, 0);
    assert.equal(cmp.classes[0].differences.filter(known).length, 3);
    assert.ok(diff && diff.drawn);
    assert.equal(diff.points, points);
    const timing = await tableRows(page, 'compare-timing-table');
    assert.equal(timing.length, 1 + cmp.base.timing.length);
    return true;
  });
  assert.deepEqual(errors, []);
  mkdirSync(imgDir, { recursive: true });
  copyFileSync(shot, join(imgDir, 'compare.png'));
});
