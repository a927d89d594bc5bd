// The checks of every cycle, counted as the twin counts them (twin/check_rates.h): per rule
// pass / warn / fail of the cycles it was checked in, in the order the rules first came, and
// over every rule; "593 pass, 0 warn, 7 fail of 600 checked", the terminal's and the
// report's words. The page counts the cycle summaries it received (each carries its cycle's
// checks, messaging/types/cycle_summary_t.lcm); tests/web/check_counts.test.mjs runs it
// under node and counts.test.mjs compares the page with the terminal and the report.
'use strict';

(function (root) {
  function emptyCounts() { return { checked: 0, passed: 0, warned: 0, failed: 0 }; }
  function add(counts, verdict) {
    counts.checked += 1;
    if (verdict === 'pass') counts.passed += 1;
    else if (verdict === 'warn') counts.warned += 1;
    else counts.failed += 1;  // 'fail', and anything the page does not know, never a pass
  }
  // cycles: an iterable of cycle summaries ({checks: [{rule, verdict_name}]}), each once.
  function countChecks(cycles) {
    const byRule = new Map();
    const total = emptyCounts();
    for (const cy of cycles) {
      for (const c of cy.checks || []) {
        if (!byRule.has(c.rule)) byRule.set(c.rule, { rule: c.rule, ...emptyCounts() });
        add(byRule.get(c.rule), c.verdict_name);
        add(total, c.verdict_name);
      }
    }
    return { byRule: [...byRule.values()], total };
  }
  function countsText(c) {
    return c.passed + ' pass, ' + c.warned + ' warn, ' + c.failed + ' fail of ' + c.checked + ' checked';
  }
  // The worst verdict counted: fail, warn or pass.
  function worst(c) { return c.failed ? 'fail' : c.warned ? 'warn' : 'pass'; }
  const api = { countChecks, countsText, worst };
  if (typeof module === 'object' && module.exports) module.exports = api;
  else root.samplelineCheckCounts = api;
})(typeof window === 'object' ? window : globalThis);
