// Issue #7: a recorded LCM log shows the same on the page as the live run did: replayed
// with lcm-logplayer onto udpm:// (inside a private network namespace), and read by the
// dashboard directly (--lcm-url file://LOG).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import {
  OUT_DIR, assertPageMatches, complete, launchBrowser, loadExpected, openDashboard, replayLog,
  screenshot, startDashboard, startPublisher, waitForPage,
} from './harness.mjs';

let log = path.join(OUT_DIR, 'replay.lcmlog');
let expectedFile = path.join(OUT_DIR, 'replay-expected.json');

test('record a run into an LCM log', async () => {
  // The twin's own log (simulated-time stamps), unpaced and on memq:// (in its own process:
  // nobody listens). On udpm its 1000 messages/s cap (run --lcm-rate) held the recording to
  // about 70 s; the log holds every message either way. The geometric pass model: the page
  // knows a replay by the recorded wall clock running at another pace than its own, and an
  // unpaced particle-stage recording runs at about 100 x real time, the very speed the twin's
  // replay plays at (SAMPLELINE_DASHBOARD_REPLAY_SPEED), so the page took it for a live run
  // whenever the machine was idle; unpaced, the geometric model runs thousands of times
  // faster than real time.
  const publisher = startPublisher({ url: 'memq://', seed: 21, expected: expectedFile, log, rate: 0,
    twinArgs: ['--pass-model', 'geometric'] });
  assert.equal(await publisher.done, 0);
  expectedFile = publisher.expectedFile;
  log = publisher.logFile;
});

test('lcm-logplayer replays the log onto udpm and the page shows the run', async () => {
  const expected = await loadExpected(expectedFile);
  const dashboard = await startDashboard();
  const browser = await launchBrowser();
  try {
    const page = await openDashboard(browser, dashboard.pageUrl);
    await waitForPage(page, (v) => v.conn === 'waiting', { what: 'the waiting state' });
    // The log's stamps are simulated time: --speed 20 plays 20 simulated s per wall s
    // (SAMPLELINE_DASHBOARD_REPLAY_SPEED for longer runs, e.g. the twin's).
    const speed = Number(process.env.SAMPLELINE_DASHBOARD_REPLAY_SPEED || 20);
    const player = replayLog(log, { speed });
    assert.equal(await player.done, 0, 'lcm-logplayer exit code');
    const view = await waitForPage(page, (v) => complete(expected)(v) && v.twinState === 'ended',
      { what: 'the replayed run' });
    // Issue 15: the header shows the replay's own speed (measured by the page over its last
    // 5 s), not the real-time factor recorded in the log (the recording ran unpaced, at
    // thousands of simulated s per s). Within a factor 2 of --speed: lcm-logplayer on a
    // loaded 2-core machine may fall behind, never ahead by much.
    assert.equal(view.replay, 'yes', `header: ${view.speedShown}`);
    assert.ok(Number(view.speed) > speed / 2 && Number(view.speed) < speed * 1.5,
      `replay speed on the page ${view.speed}, lcm-logplayer --speed ${speed}`);
    assertPageMatches(view, expected);
    if (expected.end_s) assert.equal(Number(view.simTimeS), expected.end_s);
    await screenshot(page, 'dashboard-replay.png');
    assert.deepEqual(page.errors, []);
  } finally {
    await browser.close();
    await dashboard.stop();
  }
});

test('the dashboard reads the log itself (file:// URL) and shows the same', async () => {
  const expected = await loadExpected(expectedFile);
  const dashboard = await startDashboard({ url: `file://${log}?speed=0` });
  const browser = await launchBrowser();
  try {
    const page = await openDashboard(browser, dashboard.pageUrl);
    const view = await waitForPage(page, (v) => complete(expected)(v) && v.conn === 'ended',
      { what: 'the recorded run' });
    assertPageMatches(view, expected);
    assert.match(view.banner, /Recorded log finished/);
    assert.deepEqual(page.errors, []);
  } finally {
    await browser.close();
    await dashboard.stop();
  }
});
