// Issue #7: the page recovers when the twin goes away and comes back (a new run), and when
// the dashboard server itself restarts (the browser's EventSource reconnects).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import {
  OUT_DIR, assertPageMatches, complete, launchBrowser, loadExpected, openDashboard,
  screenshot, startDashboard, startPublisher, waitForPage,
} from './harness.mjs';

test('twin killed, the page says no data; twin restarts, the page follows the new run', async () => {
  let dashboard = await startDashboard();
  const browser = await launchBrowser();
  try {
    const page = await openDashboard(browser, dashboard.pageUrl);
    await waitForPage(page, (v) => v.conn === 'waiting', { what: 'the waiting state' });

    // Run 1 is killed once its first cycle is on the page: no end status, just silence.
    const first = startPublisher({ seed: 11, expected: path.join(OUT_DIR, 'reconnect-1.json'), rate: 20 });
    const partial = await waitForPage(page, (v) => v.cycles.length >= 1, { what: 'the first run\'s first cycle' });
    first.kill('SIGKILL');
    await first.done;
    assert.equal(partial.run, '#1');
    const stale = await waitForPage(page, (v) => v.conn === 'stale',
      { what: '"no data" after the twin died', timeout: 10000 });
    assert.match(stale.banner, /No data for \d+ s/);
    // Killed, the twin never said it ended: its last status is running, or lagging when the
    // loaded machine kept it behind its pace.
    assert.ok(['running', 'lagging'].includes(stale.twinState),
      `the twin never said it ended (last state ${stale.twinState})`);
    await screenshot(page, 'dashboard-no-data.png');

    // Run 2: sequence numbers start again; the page drops run 1 and shows run 2 only.
    const secondFile = path.join(OUT_DIR, 'reconnect-2.json');
    // Runs 2 and 3 are only watched to their end, for their cycles and increments: paced at
    // 200 x and without the stations' state samples. With them, the twin's 1000 messages/s
    // cap on udpm (run --lcm-rate) held each run to about 70 s whatever its pace; without,
    // about 18 s. Run 1, which the page must catch mid-run, keeps the default publishing.
    const quick = { rate: 20, realtime: 200, twinArgs: ['--set', 'state_samples=off'] };
    const second = startPublisher({ seed: 12, expected: secondFile, ...quick });
    assert.equal(await second.done, 0);
    const expected2 = await loadExpected(second.expectedFile);
    const view2 = await waitForPage(page, (v) => v.run === '#2' && complete(expected2)(v),
      { what: 'the second run' });
    assertPageMatches(view2, expected2);

    // The dashboard server restarts on the same port: the page reconnects by itself.
    const port = dashboard.port;
    await dashboard.stop();
    await waitForPage(page, (v) => v.conn === 'reconnecting', { what: 'the reconnecting state', timeout: 10000 });
    dashboard = await startDashboard({ port });
    await waitForPage(page, (v) => v.conn === 'waiting', { what: 'the page back on the new server', timeout: 15000 });
    const thirdFile = path.join(OUT_DIR, 'reconnect-3.json');
    const third = startPublisher({ seed: 13, expected: thirdFile, ...quick });
    assert.equal(await third.done, 0);
    const expected3 = await loadExpected(third.expectedFile);
    const view3 = await waitForPage(page, (v) => v.run === '#1' && complete(expected3)(v),
      { what: 'the run after the server restart' });
    assertPageMatches(view3, expected3);
    assert.deepEqual(page.errors.filter((e) => !/ERR_CONNECTION_REFUSED|Failed to load resource/.test(e)), [],
      'no script errors (refused connections while the server was down are expected)');
    // Silent after its end status: "run ended", not "no data".
    await waitForPage(page, (v) => v.conn === 'ended', { what: 'the ended state', timeout: 10000 });
  } finally {
    await browser.close();
    await dashboard.stop();
  }
});
