// Issue 15 item 5 on the twin itself: a run with faults (a belt stop while the burden is
// on belt 2, a missed park flag) on udpm inside the private network namespace. The pile
// panel draws each belt on its own length, the burden moves along belt 2 and the belts
// show as empty once it has gone; the header has the replicate and the alarm count;
// cycles are counted from 1 and classes labelled by size. The screenshot taken mid-fault
// is the one in docs/img/.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import {
  LCM_URL, OUT_DIR, launchBrowser, openDashboard, screenshot, startDashboard, startProcess, waitForPage,
} from './harness.mjs';

const twin = process.env.SAMPLELINE_TWIN;

test('a fault run: piles move, belts empty, header counts alarms', { skip: !twin && 'SAMPLELINE_TWIN not set' }, async () => {
  // The shipped plant (cds_original) with two faults appended. Times: the first burden is
  // on belt 2 from about t = 29 s to 140 s (10.6 m at 10 cm/s), so a stop of belt 2 at
  // 60 s for 60 s (2.4 s of wall time at 25x, for the screenshot) holds it there; the park flag is missed at 250 s (docs/scenarios.md).
  const base = fs.readFileSync('scenarios/cds_original.yaml', 'utf8');
  assert.ok(!/^faults:/m.test(base), 'cds_original.yaml has no faults of its own');
  const scenario = path.join(OUT_DIR, 'dashboard_fault_run.yaml');
  fs.writeFileSync(scenario, base.replace(/^name: .*$/m, 'name: dashboard_fault_run') +
    '\nfaults:\n' +
    '  - {kind: belt_stop, time_s: 60, duration_s: 60, target: sample_belt_2}\n' +
    '  - {kind: sensor_miss, time_s: 250, count: 1}\n');
  const outDir = path.join(OUT_DIR, 'run-fault');
  fs.rmSync(outDir, { recursive: true, force: true });

  const dashboard = await startDashboard();
  const browser = await launchBrowser();
  try {
    const page = await openDashboard(browser, dashboard.pageUrl);
    await waitForPage(page, (v) => v.conn === 'waiting', { what: 'the waiting state' });
    // 2 cycles of 600 s at 25x real time: about 50 s.
    const run = startProcess([twin, 'run', scenario, '--replicates', '1', '--cycles', '2',
      '--realtime', '25', '--lcm-url', LCM_URL, '--out', outDir], 'twin');

    // Both belts on their own axes, from the twin status: 0.6 m and 10.6 m.
    const first = await waitForPage(page, (v) => v.piles.length === 2 && v.piles.every((p) => p.length_m > 0),
      { what: 'both belts with their lengths' });
    assert.deepEqual(first.piles.map((p) => [p.belt, p.length_m]),
      [['sample_belt_1', 0.6], ['sample_belt_2', 10.6]]);
    assert.equal(first.replicate, '1 of 1');

    // The burden moves along belt 2 (its tail advances between two looks).
    const onBelt2 = await waitForPage(page, (v) => v.piles[1] && !v.piles[1].empty && v.piles[1].first_cell_m !== null,
      { what: 'the burden on belt 2', timeout: 60000 });
    const moved = await waitForPage(page, (v) => v.piles[1] && !v.piles[1].empty &&
      v.piles[1].first_cell_m > onBelt2.piles[1].first_cell_m + 0.05, { what: 'the burden moving on belt 2', timeout: 60000 });
    assert.ok(moved.piles[1].total_kg > 0);
    // Belt 1 has been left behind empty.
    assert.ok(moved.piles[0].empty, `belt 1: ${moved.piles[0].label}`);
    assert.match(moved.piles[0].label, /empty/);

    // Belt 2 stopped with the burden on it: the alarm is counted in the header. The
    // screenshot for the docs, during the fault.
    const faulted = await waitForPage(page, (v) => v.alarmTotal >= 1 && v.alarms.length >= 1 &&
      v.stationModes.sample_belt_2 === 'fault' && !v.piles[1].empty, { what: 'belt 2 stopped', timeout: 60000 });
    assert.ok(faulted.alarms.some((a) => a.rule === 'belt_stop'), JSON.stringify(faulted.alarms));
    assert.equal(faulted.alarmTotal, faulted.alarms.length);
    fs.mkdirSync('docs/img', { recursive: true });
    await screenshot(page, 'dashboard-fault.png');
    await page.screenshot({ path: path.resolve('docs/img/dashboard-fault.png'), fullPage: false });

    // Not a crash; 1 once `run` exits 1 on error alarms (issue 15 item 1, another branch).
    assert.ok([0, 1].includes(await run.done), 'twin exit code');
    const end = await waitForPage(page, (v) => v.twinState === 'ended' && v.cycles.length === 2,
      { what: 'the end of the run', timeout: 60000 });
    // Every burden has gone on: both belts empty, 0 kg.
    for (const p of end.piles) {
      assert.ok(p.empty, `${p.belt} at the end: ${p.label}`);
      assert.equal(p.total_kg, 0);
    }
    // People count from 1; classes by their size (decisions.md).
    assert.deepEqual(end.cycleNumbers, ['2', '1']);
    assert.equal(end.cycleShown, '2');
    for (const label of ['2.5 mm', '6.3 mm', '10 mm', '13.3 mm', '15 mm']) {
      assert.ok(end.cycleHead.includes('extraction % ' + label), `class label ${label}: ${end.cycleHead}`);
    }
    assert.ok(end.alarmTotal >= 2, `alarms: ${JSON.stringify(end.alarms)}`);
    await screenshot(page, 'dashboard-fault-end.png');
    assert.deepEqual(page.errors, []);
    assert.deepEqual(page.foreignRequests, []);
  } finally {
    await browser.close();
    await dashboard.stop();
  }
});
