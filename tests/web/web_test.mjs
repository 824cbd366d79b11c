// The browser build's test: serves build/web (made by scripts/web.sh
// --build) with the fixtures of tests/web/site on 127.0.0.1, opens the page
// in headless Chromium (SwiftShader WebGL 2), replays tests/web/site/
// journey.txt (the viewer's script format) through the page's test hook and
// checks: no console errors, the script's expectations (levels, a bad file's
// error with the genome kept, the search), screenshots at the nucleus, fibers
// and atoms levels that are not blank and have the expected colours, one
// golden (tests/golden/web/nucleus.png) within its thresholds.
//
//   node --experimental-websocket tests/web/web_test.mjs [--approve]
//
// --approve writes the golden from this run (look at it first).
import { spawn } from 'node:child_process';
import { mkdtempSync, readdirSync, symlinkSync, writeFileSync, rmSync, mkdirSync, existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch } from './cdp.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const web = join(root, 'build/web');
const golden = join(root, 'tests/golden/web/nucleus.png');
const out = join(root, 'build/web-test');
const approve = process.argv.includes('--approve');
// The golden's thresholds: the same software rasteriser (SwiftShader) on the
// same page gives the same pixels; the allowance covers SSAO's sampling order
// and a Chromium update's rounding, not a changed picture.
const kMaxMeanDiff = 2.0;         // mean absolute difference per channel, 0..255
const kMaxBadFraction = 0.005;    // pixels with a channel off by more than 48

let failures = 0;
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) ++failures; };

if (!existsSync(join(web, 'scaletrotter.wasm'))) {
  console.error('build/web has no page: run bash scripts/web.sh --build first');
  process.exit(2);
}
// The site: the page and the fixtures side by side.
const site = mkdtempSync(join(tmpdir(), 'st-site-'));
for (const f of readdirSync(web)) symlinkSync(join(web, f), join(site, f));  // the whole page, its worker too
for (const f of readdirSync(join(root, 'tests/web/site'))) symlinkSync(join(root, 'tests/web/site', f), join(site, f));
symlinkSync(dirname(golden), join(site, 'golden'));
const port = 18000 + Math.floor(Math.random() * 2000);
const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', site], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 700));

const page = await launch({ width: 1280, height: 720 });
mkdirSync(out, { recursive: true });
try {
  const t0 = Date.now();
  await page.goto(`http://127.0.0.1:${port}/#preset=human`);
  await page.waitFor('window.scaletrotter && window.scaletrotter.test.firstFrameMs != null', 120000);
  const opened = Date.now() - t0;
  const t = await page.eval('scaletrotter.test');
  console.log(`first frame ${opened} ms after navigation (generation ${t.generateMs.toFixed(0)} ms in the page)`);
  // The second core: the Web Worker placed part of the genome (and the
  // genome is whole: the journey below runs on it).
  check(t.helperChromosomes > 0, `the generation worker placed ${t.helperChromosomes} of the chromosomes`);
  const script = readFileSync(join(root, 'tests/web/site/journey.txt'), 'utf8');
  const r = await page.eval(`scaletrotter.runScript(${JSON.stringify(script)}, 'journey.txt')`, 240000);
  check(r.ok, `journey.txt replayed${r.ok ? '' : ': ' + r.message}`);
  // The address says where the view is (a link to share), once it is still.
  await new Promise((res) => setTimeout(res, 900));
  const hash = await page.eval('location.hash');
  check(/focus=chr17%3A76\d{5}/.test(hash) && /scale=\d/.test(hash) && /offset=/.test(hash), `the URL gives the view: ${hash}`);

  // Pixel facts of the three screenshots, measured in the page.
  const facts = await page.eval(`(async () => {
    const out = {};
    const hueOf = (r, g, b) => { const mx = Math.max(r, g, b), mn = Math.min(r, g, b); if (mx - mn < 25) return -1;
      const h = mx === r ? (g - b) / (mx - mn) : mx === g ? 2 + (b - r) / (mx - mn) : 4 + (r - g) / (mx - mn); return (h * 60 + 360) % 360; };
    const focus = statics.chromosomes.find((c) => c.label === scaletrotter.state().focus.label) || statics.chromosomes[0];
    const fc = focus.colour.match(/[0-9a-f]{2}/g).map((x) => parseInt(x, 16));
    const focusHue = hueOf(fc[0], fc[1], fc[2]);
    for (const [name, url] of Object.entries(scaletrotter.test.shots)) {
      if (!url) { out[name] = null; continue; }
      const img = new Image(); img.src = url; await img.decode();
      const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
      const g = c.getContext('2d'); g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let drawn = 0, red = 0, blue = 0, lavender = 0, inFocusHue = 0; const hues = new Set();
      for (let i = 0; i < d.length; i += 4) {
        const r = d[i], gg = d[i + 1], b = d[i + 2];
        if (r > 245 && gg > 245 && b > 245) continue;  // the white background
        ++drawn;
        if (r > 150 && r > gg * 1.6 && r > b * 1.6) ++red;              // oxygen (element colours)
        if (b > 130 && b > r * 1.4 && b > gg * 1.2) ++blue;             // nitrogen
        if (b > r && r > gg && b - gg > 20 && gg > 120) ++lavender;    // the nucleus colour
        const h = hueOf(r, gg, b);
        if (h >= 0) hues.add(Math.floor(h / 30));
        if (h >= 0 && Math.min(Math.abs(h - focusHue), 360 - Math.abs(h - focusHue)) < 20) ++inFocusHue;
      }
      const n = d.length / 4;
      out[name] = { width: c.width, height: c.height, drawn: drawn / n, red: red / n, blue: blue / n, lavender: lavender / Math.max(1, drawn), focusHue: inFocusHue / Math.max(1, drawn), hues: hues.size };
    }
    return out;
  })()`);
  console.log(JSON.stringify(facts));
  const f = facts;
  check(f.nucleus && f.nucleus.drawn > 0.1 && f.nucleus.lavender > 0.5, 'nucleus: the nucleus drawn, most of it in the nucleus colour');
  // Table 1: from chromosome-with-detail on, the focus chromosome alone, in its colour.
  check(f.fibers && f.fibers.drawn > 0.1 && f.fibers.focusHue > 0.8, "fibers: drawn, in the focus chromosome's colour");
  check(f.atoms && f.atoms.drawn > 0.1 && f.atoms.red > 0.002 && f.atoms.blue > 0.002, 'atoms: drawn, with oxygen red and nitrogen blue');

  // Screenshots beside the test's output, for a person to look at.
  const shots = await page.eval('scaletrotter.test.shots');
  for (const [name, url] of Object.entries(shots))
    if (url) writeFileSync(join(out, `${name}.png`), Buffer.from(url.split(',')[1], 'base64'));

  if (approve) {
    mkdirSync(dirname(golden), { recursive: true });
    writeFileSync(golden, Buffer.from(shots.nucleus.split(',')[1], 'base64'));
    console.log(`approved ${golden}`);
  } else if (!existsSync(golden)) {
    check(false, `golden ${golden} exists`);
  } else {
    const g = await page.eval(`(async () => {
      const load = async (src) => { const i = new Image(); i.src = src; await i.decode();
        const c = document.createElement('canvas'); c.width = i.width; c.height = i.height;
        const x = c.getContext('2d'); x.drawImage(i, 0, 0); return x.getImageData(0, 0, i.width, i.height); };
      const a = await load(scaletrotter.test.shots.nucleus), b = await load('golden/nucleus.png');
      if (a.width !== b.width || a.height !== b.height) return { size: [a.width, a.height, b.width, b.height] };
      let sum = 0, bad = 0;
      for (let i = 0; i < a.data.length; i += 4) {
        let worst = 0;
        for (let k = 0; k < 3; ++k) { const d = Math.abs(a.data[i + k] - b.data[i + k]); sum += d; worst = Math.max(worst, d); }
        if (worst > 48) ++bad;
      }
      const n = a.data.length / 4;
      return { mean: sum / (3 * n), bad: bad / n };
    })()`);
    check(!g.size && g.mean <= kMaxMeanDiff && g.bad <= kMaxBadFraction,
      `nucleus golden: mean difference ${g.mean?.toFixed(3)} (<= ${kMaxMeanDiff}), ${(100 * (g.bad ?? 1)).toFixed(3)}% pixels off (<= ${100 * kMaxBadFraction}%)${g.size ? ' size ' + g.size : ''}`);
  }
  const errors = [...page.consoleErrors, ...(await page.eval('scaletrotter.test.errors'))];
  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
} catch (e) {
  check(false, `the page ran: ${e.message}`);
  console.log(page.consoleAll.slice(-20).join('\n'));
} finally {
  await page.close();
  server.kill();
  rmSync(site, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'web test passed');
process.exit(failures ? 1 : 0);
