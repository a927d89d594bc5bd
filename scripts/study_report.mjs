// Writes docs/study.md from a finished study (scripts/study.sh): per sweep, the
// extraction of each class against the parameter with 95 % intervals and whether a bias is
// significant; for the plant's two configurations, the per-increment extraction through a
// cycle, the composite statistics and the spread between increments; wall times; plots
// taken from the reports with headless Chromium.
//   node scripts/study_report.mjs OUT SWEEP_FILE DOC TOTAL_WALL_S
import { readFileSync, writeFileSync, mkdirSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, relative, resolve } from 'node:path';

const [out, sweepFile, doc, totalWall] = process.argv.slice(2);
const top = resolve(dirname(new URL(import.meta.url).pathname), '..');
const require = createRequire(join(top, 'web/package.json'));
const { chromium } = require('playwright-core');
const imgDir = join(dirname(resolve(doc)), 'img', 'study');
mkdirSync(imgDir, { recursive: true });
const json = p => JSON.parse(readFileSync(p, 'utf8'));
const f2 = v => v === null || v === undefined ? '–' : v.toFixed(2);
const f1 = v => v === null || v === undefined ? '–' : v.toFixed(1);
// A class label as everywhere a person reads (docs/outputs.md): shortest decimal + ' mm'.
const classLabel = s => String(Number(s)) + ' mm';

// The sweeps the study file names (a study file includes sweep files; a sweep file is one).
function sweepNames(file) {
  const text = readFileSync(file, 'utf8');
  const inc = text.match(/^include:\s*\[(.*)\]/m);
  if (!inc) return [text.match(/^name:\s*(\S+)/m)[1]];
  return inc[1].split(',').map(s => s.trim()).flatMap(f => sweepNames(join(dirname(file), f)));
}

async function shoot(browser, page, selector, file) {
  const p = await browser.newPage({ viewport: { width: 900, height: 700 }, deviceScaleFactor: 1 });
  await p.route('**/*', r => r.request().url().startsWith('file://') ? r.continue() : r.abort());
  await p.goto('file://' + resolve(page));
  await p.waitForSelector('body[data-rendered="true"]');
  await p.locator(selector).screenshot({ path: file });
  await p.close();
}

const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'] });
const md = [];
md.push('# The study, run through the twin', '');
md.push('This page is written by `./scripts/study.sh` from the shipped scenarios (`' + sweepFile +
  '`, `scenarios/cds_original.yaml`, `scenarios/cds_improved.yaml`); rerunning the command reproduces every number ' +
  '(runs are deterministic for their seeds). Extraction E_j = (m_gs/m_s)/(m_gl/m_l) x 100 % per size class ' +
  '(docs/physics.md); 100 % is no bias. Intervals are 95 % Student t intervals over replicates (t(0.975, 2) = 4.303 for ' +
  'triplicates). A bias is called significant when 100 % lies outside the interval.', '');
// Where the vezin's aperture and speed are stated (issue 30): the sweeps' A and V are the
// opening and the speed at that radius, and the rules are checked at the stream's edges.
{
  const orig = json(join(out, 'configs', 'cds_original', 'results.json'));
  const param = k => orig.parameters.find(p => p.key === k).value;
  const vezin = orig.cutters.find(c => c.cutter === 'vezin');
  md.push('The vezin\'s aperture is stated at the stream\'s **' + param('vezin.aperture_at') + '** edge and its cutter speed at its **' +
    param('vezin.cutter_speed_at') + '** edge (`vezin.aperture_at`, `vezin.cutter_speed_at`, docs/scenarios.md; the study gives no radius for ' +
    'either): in the aperture sweep A is the opening there, in the speed sweep V the speed there. The stream spans r = ' +
    f1(vezin.inner_radius_mm) + ' to ' + f1(vezin.outer_radius_mm) + ' mm, so the plant\'s cutter opens ' + f1(vezin.opening_inner_mm) + ' to ' +
    f1(vezin.opening_outer_mm) + ' mm and moves at ' + f1(vezin.speed_inner_m_per_s * 100) + ' to ' + f1(vezin.speed_outer_m_per_s * 100) +
    ' cm/s across it. The aperture rules are checked at the narrowest opening and the speed rule at the fastest point, so a ' +
    'point whose speed exceeds 60 cm/s at the outer edge fails `vezin_speed_at_most_0.6` (README, "Quick start", says why the ' +
    'shipped speed is read at the inner edge).', '');
}
// The study's wall time is the sum of its runs' recorded wall times, so that a resumed
// study reports what the runs cost, not how long the resume took.
let runsWall = 0, runs = 0;
for (const name of sweepNames(sweepFile)) {
  for (const p of json(join(out, 'sweeps', name, 'timing.json')).points) { runsWall += p.replicate_wall_s.reduce((a, b) => a + b, 0); runs += p.replicate_wall_s.length; }
}
for (const name of ['configs/cds_original', 'configs/cds_improved', 'compare/base', 'compare/whatif']) {
  for (const r of json(join(out, name, 'results.json')).replicates) { runsWall += r.wall_s; runs += 1; }
}
md.push('Wall time of the study on this 2-core machine: **' + (runsWall / 60).toFixed(1) + ' min** for ' + runs +
  ' runs (the sum of the runs\' recorded wall times; this invocation of the command took ' + Number(totalWall).toFixed(0) + ' s).', '');

for (const name of sweepNames(sweepFile)) {
  const dir = join(out, 'sweeps', name);
  const sw = json(join(dir, 'sweep.json'));
  const timing = json(join(dir, 'timing.json'));
  const points = sw.points;
  const sizes = points[0].statistics.map(s => s ? s.size_mm : null);
  md.push('## Sweep: ' + name + ' (' + points[0].parameter + ')', '');
  const head = ['value', ...sizes.map(classLabel), 'rules not passed'];
  md.push('| ' + head.join(' | ') + ' |', '|' + head.map(() => '---').join('|') + '|');
  const biased = [];
  for (const p of points) {
    const cells = p.statistics.map((s, j) => {
      if (!s) return '–';
      const lo = s.mean_pct - (s.ci95_half_pct ?? 0), hi = s.mean_pct + (s.ci95_half_pct ?? 0);
      // Significance needs a spread: replicates that agree exactly (a deterministic pass
      // model) give a zero-width interval, which tests nothing.
      const sig = s.ci95_half_pct !== null && s.ci95_half_pct > 0 && (hi < 100 || lo > 100);
      if (sig) biased.push(f1(sizes[j]) + ' mm at ' + p.value);
      return f1(s.mean_pct) + ' ± ' + f1(s.ci95_half_pct) + (sig ? ' *' : '');
    });
    const flags = p.rules.filter(r => r.verdict !== 'pass').map(r => r.rule + ' ' + r.verdict);
    md.push('| ' + [p.value, ...cells, flags.length ? flags.join(', ') : 'all pass'].join(' | ') + ' |');
  }
  md.push('', 'Mean ± 95 % half-width (%); `*`: significant bias (100 % outside the interval). ' +
    (biased.length ? biased.length + ' of ' + points.length * sizes.length + ' class-levels are significantly biased: ' +
      biased.join(', ') + '.' : 'No class is significantly biased at any level.'), '');
  const walls = timing.points.flatMap(p => p.replicate_wall_s);
  // The runs' own wall times: timing.wall_s is the last invocation's, 0 s after a resumed
  // sweep whose points were all done.
  md.push('Wall time: ' + walls.reduce((a, b) => a + b, 0).toFixed(0) + ' s of runs for the sweep (' + walls.length + ' runs, ' +
    (walls.reduce((a, b) => a + b, 0) / walls.length).toFixed(1) + ' s per run on average, ' +
    Math.min(...walls).toFixed(1) + '-' + Math.max(...walls).toFixed(1) + ' s).', '');
  const img = join(imgDir, 'sweep_' + name + '.png');
  await shoot(browser, join(dir, 'report.html'), '#sweep', img);
  md.push('![' + name + '](' + relative(dirname(resolve(doc)), img) + ')', '');
}

md.push('## The plant before and after (`cds_original` against `cds_improved`)', '');
const configs = {};
for (const name of ['cds_original', 'cds_improved']) configs[name] = json(join(out, 'configs', name, 'results.json'));
const sizes = configs.cds_original.class_sizes_mm;
md.push('| configuration | ' + sizes.map(classLabel).join(' | ') + ' | increments per cycle | sample kg per cycle |',
  '|---|' + sizes.map(() => '---').join('|') + '|---|---|');
const spread = {};
for (const [name, r] of Object.entries(configs)) {
  const incs = r.replicates.flatMap(rep => rep.cycles.map(c => c.vezin_increments.length));
  const kg = r.replicates.flatMap(rep => rep.cycles.map(c => c.composite.sample_kg));
  md.push('| ' + name + ' (' + r.pass_model + ', n = ' + r.replicates.length + ') | ' +
    r.statistics.map(s => s ? f1(s.mean_pct) + ' ± ' + f1(s.ci95_half_pct) : '–').join(' | ') + ' | ' +
    (incs.reduce((a, b) => a + b, 0) / incs.length).toFixed(1) + ' | ' + (kg.reduce((a, b) => a + b, 0) / kg.length).toFixed(3) + ' |');
  // Spread between increments: per class, the standard deviation of the per-increment
  // extraction within a cycle, averaged over cycles and replicates.
  spread[name] = sizes.map((_, j) => {
    const sds = r.replicates.flatMap(rep => rep.cycles.map(c => {
      const v = c.vezin_increments.map(i => i.extraction_pct[j]).filter(x => x !== null);
      if (v.length < 2) return null;
      const m = v.reduce((a, b) => a + b, 0) / v.length;
      return Math.sqrt(v.reduce((a, b) => a + (b - m) ** 2, 0) / (v.length - 1));
    })).filter(x => x !== null);
    return sds.length ? sds.reduce((a, b) => a + b, 0) / sds.length : null;
  });
}
md.push('', 'Composite extraction, mean ± 95 % half-width (%).', '');
// The same before/after as one paired comparison (sampleline compare, issue 27 item 1).
const cmp = json(join(out, 'compare', 'compare.json'));
const diff = k => k.difference;
md.push('### Paired, replicate by replicate (`sampleline compare`)', '');
if (cmp.headline) md.push('**' + cmp.headline + '**', '');
md.push('`sampleline compare scenarios/cds_original.yaml scenarios/cds_improved.yaml --replicates ' + cmp.base.replicates +
  '` runs both with common random numbers (replicate i of both has the same seed and named streams), so the ' +
  'difference improved minus original is paired by replicate. Per class: its mean, the 95 % Student t interval ' +
  '(n - 1 degrees of freedom), the two-sided p, and the replicates needed to resolve ' + cmp.resolve_points +
  ' points with ' + 100 * cmp.power + ' % power at ' + 100 * cmp.alpha + ' % (' + cmp.replicates_needed_method + ').', '');
md.push('| improved - original | ' + cmp.classes.map(k => k.label).join(' | ') + ' |', '|---|' + cmp.classes.map(() => '---').join('|') + '|');
md.push('| mean difference (points) | ' + cmp.classes.map(k => f2(diff(k).mean)).join(' | ') + ' |');
md.push('| 95 % interval | ' + cmp.classes.map(k => diff(k).low === null ? '–' : f2(diff(k).low) + ' to ' + f2(diff(k).high)).join(' | ') + ' |');
md.push('| p (two-sided) | ' + cmp.classes.map(k => diff(k).p_value === null ? '–' : diff(k).p_value.toFixed(3)).join(' | ') + ' |');
md.push('| significant at 5 % | ' + cmp.classes.map(k => diff(k).significant === null ? 'not estimable' : diff(k).significant ? 'yes' : 'no').join(' | ') + ' |');
md.push('| replicates needed | ' + cmp.classes.map(k => k.replicates_needed.text).join(' | ') + ' |');
const significant = cmp.classes.filter(k => diff(k).significant).map(k => k.label);
md.push('', (significant.length ? 'Significant at 5 %: ' + significant.join(', ') + '.' : 'No class differs significantly at 5 % with ' +
  cmp.base.replicates + ' pairs.') + ' Verdicts: original ' + cmp.base.verdict.overall + ', improved ' + cmp.whatif.verdict.overall +
  '; increments per cycle ' + f1(cmp.base.increments_per_cycle.mean) + ' and ' + f1(cmp.whatif.increments_per_cycle.mean) + '.', '');
const cmpImg = join(imgDir, 'compare_differences.png');
await shoot(browser, join(out, 'compare', 'compare.html'), '#differences', cmpImg);
md.push('![paired differences](' + relative(dirname(resolve(doc)), cmpImg) + ')', '');
md.push('Spread between the increments of a cycle (standard deviation of the per-increment extraction, %, mean over cycles and replicates):', '');
md.push('| configuration | ' + sizes.map(classLabel).join(' | ') + ' |', '|---|' + sizes.map(() => '---').join('|') + '|');
for (const name of Object.keys(spread)) md.push('| ' + name + ' | ' + spread[name].map(f1).join(' | ') + ' |');
const reduced = sizes.map((_, j) => spread.cds_improved[j] !== null && spread.cds_original[j] !== null && spread.cds_improved[j] < spread.cds_original[j]);
md.push('', 'The improved settings ' + (reduced.every(Boolean) ? 'reduced the spread between increments for every class.' :
  'reduced the spread for ' + reduced.filter(Boolean).length + ' of ' + sizes.length + ' classes.'), '');
// Spread between replicates (issue 14 item 4: each replicate draws its own pile): per class,
// the standard deviation over replicates of one increment's fed share of its class (the
// increment's class mass over the cycle's) and of its extraction, for every (cycle,
// increment) position that at least two replicates have, averaged over those positions.
const betweenReplicates = (r, value) => sizes.map((_, j) => {
  const groups = new Map();
  r.replicates.forEach(rep => rep.cycles.forEach((c, ci) => {
    const fedTotal = c.vezin_increments.reduce((a, i) => a + i.class_fed_kg[j], 0);
    c.vezin_increments.forEach((inc, k) => {
      const v = value(inc, j, fedTotal);
      if (v === null || !Number.isFinite(v)) return;
      const key = ci + ':' + k;
      if (!groups.has(key)) groups.set(key, []);
      groups.get(key).push(v);
    });
  }));
  const sds = [...groups.values()].filter(v => v.length >= 2).map(v => {
    const m = v.reduce((a, b) => a + b, 0) / v.length;
    return Math.sqrt(v.reduce((a, b) => a + (b - m) ** 2, 0) / (v.length - 1));
  });
  return sds.length ? sds.reduce((a, b) => a + b, 0) / sds.length : null;
});
md.push('Spread between replicates at the same increment (standard deviation over replicates, mean over the cycle\'s increment positions): the fed share of each class (% of the cycle\'s class mass in that increment), then the per-increment extraction (%):', '');
md.push('| configuration | quantity | ' + sizes.map(classLabel).join(' | ') + ' |', '|---|---|' + sizes.map(() => '---').join('|') + '|');
for (const [name, r] of Object.entries(configs)) {
  const fed = betweenReplicates(r, (inc, j, total) => total > 0 ? 100 * inc.class_fed_kg[j] / total : null);
  const ext = betweenReplicates(r, (inc, j) => inc.extraction_pct[j]);
  md.push('| ' + name + ' | fed share | ' + fed.map(f1).join(' | ') + ' |');
  md.push('| ' + name + ' | extraction | ' + ext.map(f1).join(' | ') + ' |');
}
md.push('');
for (const name of Object.keys(configs)) {
  const img = join(imgDir, name + '_increments.png');
  await shoot(browser, join(out, 'configs', name, 'report.html'), '#per-increment', img);
  md.push('Per-increment extraction, ' + name + ' (replicate 1, cycle 1):', '', '![' + name + '](' + relative(dirname(resolve(doc)), img) + ')', '');
  const walls = configs[name].replicates.map(r => r.wall_s);
  md.push('Wall time per replicate: ' + walls.map(w => w.toFixed(1) + ' s').join(', ') + '.', '');
}
await browser.close();
const notes = join(top, 'docs', 'study_notes.md');
if (existsSync(notes)) md.push(readFileSync(notes, 'utf8'));
writeFileSync(doc, md.join('\n') + '\n');
