// The dashboard's check counting (web/dashboard/check_counts.js) under node: the counts of
// a few hand-made cycle summaries, each figure counted by hand below.
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { test } from 'node:test';

const require = createRequire(import.meta.url);
const counter = require(path.join(process.env.SAMPLELINE_WEB_DIR, 'dashboard/check_counts.js'));

const cycle = (...verdicts) => ({ checks: verdicts.map(([rule, verdict_name]) => ({ rule, verdict_name })) });

test('per rule and over all rules: pass, warn and fail of checked', () => {
  const { byRule, total } = counter.countChecks([
    cycle(['head', 'pass'], ['at_speed', 'warn'], ['count', 'pass']),
    cycle(['head', 'fail'], ['count', 'fail']),  // no at_speed check when the head failed
    cycle(['head', 'pass'], ['at_speed', 'pass'], ['count', 'pass']),
  ]);
  // head: pass, fail, pass; at_speed: warn, pass; count: pass, fail, pass; in the order first seen.
  assert.deepEqual(byRule, [
    { rule: 'head', checked: 3, passed: 2, warned: 0, failed: 1 },
    { rule: 'at_speed', checked: 2, passed: 1, warned: 1, failed: 0 },
    { rule: 'count', checked: 3, passed: 2, warned: 0, failed: 1 },
  ]);
  // 8 checks: 5 pass, 1 warn, 2 fail.
  assert.deepEqual(total, { checked: 8, passed: 5, warned: 1, failed: 2 });
  assert.equal(counter.countsText(total), '5 pass, 1 warn, 2 fail of 8 checked');
  assert.equal(counter.worst(byRule[0]), 'fail');
  assert.equal(counter.worst(byRule[1]), 'warn');
});

test('an unknown verdict counts as a failure, never as a pass; no cycle: nothing checked', () => {
  assert.deepEqual(counter.countChecks([cycle(['x', 'bogus'])]).total, { checked: 1, passed: 0, warned: 0, failed: 1 });
  assert.deepEqual(counter.countChecks([]), { byRule: [], total: { checked: 0, passed: 0, warned: 0, failed: 0 } });
});
