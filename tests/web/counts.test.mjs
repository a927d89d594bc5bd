// Issue 27 item 5: the terminal, the report, results.json and the dashboard count the checks
// of every cycle the same way ("pass/warn/fail of N checked"). One failing multi-cycle run of
// the twin (8 cycles of the plant as built, the measured landing kernel and the vezin started
// 121.3 s after the cut: the burden's head comes 1.1-1.6 s after the start with the kernel,
// so some cycles miss the start and the others warn that the rotor is not yet at speed);
// then its terminal lines, its results.json, its report.html in Chromium and the dashboard
// replaying its LCM log must give the same counts, rule by rule and in all.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { OUT_DIR, launchBrowser, openDashboard, readPage, startDashboard, waitForPage } from './harness.mjs';

const twin = process.env.SAMPLELINE_TWIN;
const KERNEL = ['landing_laplace=true', 'landing_asymmetry=1.34', 'landing_spread_mm=125.2',
  'landing_spread_exponent=-0.248', 'landing_shift_mm=-39.4', 'landing_shift_per_ln_d_mm=5.36']
  .flatMap((kv) => ['--set', 'belts.segregation.' + kv]);  // docs/segregation.md, "The measured kernel as an option"
const CYCLES = 8;

// "  fail  increment_head_after_vezin_start      5/0/3 of 8, fails ..." (twin/run_summary.cc).
function terminalCounts(stdout) {
  const head = /^Checks of every cycle \((\d+) pass, (\d+) warn, (\d+) fail of (\d+) checked/m.exec(stdout);
  assert.ok(head, stdout);
  const [, passed, warned, failed, checked] = head.slice(0).map(Number);
  const block = stdout.slice(head.index).split('\n\n')[0];
  const byRule = [...block.matchAll(/^ {2}(?:pass|warn|fail) +(\S+) +(\d+)\/(\d+)\/(\d+) of (\d+),/gm)]
    .map((m) => ({ rule: m[1], checked: +m[5], passed: +m[2], warned: +m[3], failed: +m[4] }));
  return { byRule, total: { checked, passed, warned, failed } };
}

const counts = (c) => ({ checked: c.checked, passed: c.passed, warned: c.warned, failed: c.failed });

test('terminal, results.json, report and dashboard agree on every count of a failing run', async () => {
  assert.ok(twin, 'SAMPLELINE_TWIN is not set (run through ctest)');
  const out = path.join(OUT_DIR, 'counts-run');
  fs.rmSync(out, { recursive: true, force: true });
  const run = spawnSync(twin, ['run', 'scenarios/cds_original.yaml', '--replicates', '1', '--cycles', String(CYCLES),
    '--pass-model', 'geometric', ...KERNEL, '--set', 'vezin.delay_s=121.3', '--out', out], { encoding: 'utf8' });
  // Exit 1: a failed check (and the plant's 0.6 m/s rule at the stream's outer edge, issue 30).
  assert.equal(run.status, 1, run.stdout + run.stderr);
  const folder = path.join(out, 'cds_original');
  const results = JSON.parse(fs.readFileSync(path.join(folder, 'results.json'), 'utf8'));

  // The terminal and results.json.
  const terminal = terminalCounts(run.stdout);
  const json = {
    byRule: results.cycle_check_rates.by_check.map((c) => ({ rule: c.rule, ...counts(c) })),
    total: counts(results.cycle_check_rates),
  };
  assert.deepEqual(terminal, json);
  // The run is the one this test is for: some cycles failed a check, some warned.
  assert.ok(json.total.failed > 0 && json.total.warned > 0, JSON.stringify(json.total));
  // results.json's cycles hold every check counted, and no other (each cycle's `checks`).
  const perCycle = results.replicates[0].cycles.flatMap((c) => c.checks);
  assert.equal(perCycle.length, json.total.checked);
  assert.equal(perCycle.filter((c) => c.verdict === 'fail').length, json.total.failed);
  assert.equal(perCycle.filter((c) => c.verdict === 'warn').length, json.total.warned);
  // The sampling rules: the terminal's header line and results.json's rule_counts.
  const rules = results.rule_counts;
  assert.ok(run.stdout.includes(`Sampling rules of the configuration (${rules.passed} pass, ${rules.warned} warn, ` +
    `${rules.failed} fail of ${rules.checked} checked):`), run.stdout);

  const browser = await launchBrowser();
  const dashboard = await startDashboard({ url: `file://${path.join(folder, 'replicate_1.lcmlog')}?speed=0` });
  try {
    // The report: its table of the checks of every cycle and its banner.
    const report = await browser.newPage();
    await report.goto('file://' + path.join(folder, 'report.html'));
    await report.waitForSelector('body[data-rendered="true"]');
    const rows = await report.evaluate(() => [...document.querySelectorAll('#check-rates-table tr')].slice(1)
      .map((r) => [...r.cells].map((c) => c.textContent)));
    assert.deepEqual(rows.map((r) => ({ rule: r[0], checked: +r[5], passed: +r[2], warned: +r[3], failed: +r[4] })), json.byRule);
    const facts = await report.textContent('#verdict-facts');
    const t = json.total;
    assert.ok(facts.includes(`Checks of every cycle: ${t.passed} pass, ${t.warned} warn, ${t.failed} fail of ${t.checked} checked`), facts);
    assert.ok(facts.includes(`Sampling rules: ${rules.passed} pass, ${rules.warned} warn, ${rules.failed} fail of ${rules.checked} checked`), facts);

    // The dashboard, reading the run's log: its check counts once every cycle is in.
    const page = await openDashboard(browser, dashboard.pageUrl);
    await waitForPage(page, (v) => v.conn === 'ended' && v.cycles.length === CYCLES, { what: 'the recorded run' });
    const shown = await page.evaluate(() => ({
      byRule: [...document.querySelectorAll('#check-counts tbody tr')].map((tr) => JSON.parse(tr.dataset.counts)),
      total: JSON.parse(document.getElementById('check-total').dataset.counts),
      text: document.getElementById('check-total').textContent,
    }));
    assert.deepEqual({ byRule: shown.byRule, total: shown.total }, json);
    assert.ok(shown.text.startsWith(`${t.passed} pass, ${t.warned} warn, ${t.failed} fail of ${t.checked} checked`), shown.text);
    assert.deepEqual(page.errors, []);
    assert.ok((await readPage(page)).cycles.length === CYCLES);
  } finally {
    await browser.close();
    await dashboard.stop();
  }
});
