// The browser build's benchmark (docs/BENCHMARKS.md, "In the browser"):
// headless Chromium with SwiftShader WebGL 2, the canvas at 1280x720 (the
// window is wider by the panel column). Measures the first frame after
// opening the page, frames per second while the camera orbits at each level
// (adaptive quality: motion frames at lower resolution without SSAO), the
// full-quality frame after the camera stops, and the WebAssembly heap (the
// page's memory; it only grows, so its size at the end is the peak).
//
//   bash scripts/web.sh --build
//   node --experimental-websocket bench/web_page.mjs [PRESET] [SECONDS_PER_LEVEL]
import { spawn } from 'node:child_process';
import { resolve, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch } from '../tests/web/cdp.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const preset = process.argv[2] || 'human';
const seconds = parseFloat(process.argv[3] || '4');
const port = 17000 + Math.floor(Math.random() * 900);
const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', join(root, 'build/web')], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 700));
const page = await launch({ width: 1580, height: 720 });
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s.length ? s[Math.floor(s.length / 2)] : NaN; };
try {
  const t0 = Date.now();
  await page.goto(`http://127.0.0.1:${port}/#preset=${preset}`);
  await page.waitFor('window.scaletrotter && window.scaletrotter.test.firstFrameMs != null', 180000);
  const first = Date.now() - t0;
  const t = await page.eval('scaletrotter.test');
  const canvas = await page.eval("[document.getElementById('view').width, document.getElementById('view').height]");
  console.log(`preset ${preset}, canvas ${canvas[0]}x${canvas[1]}`);
  console.log(`first frame: ${first} ms after navigation (module ${t.moduleMs.toFixed(0)} ms, generation ${t.generateMs.toFixed(0)} ms, ${t.helperChromosomes} chromosomes placed by the worker)`);
  console.log(`timeline from the script's start: module ${t.moduleMs.toFixed(0)}, WebGL context ${t.initMs.toFixed(0)}, generation began ${t.generateBeganMs.toFixed(0)}, genome ready ${t.genomeReadyMs.toFixed(0)}, first frame ${t.firstFrameMs.toFixed(0)} ms; page waited for the worker ${(t.waitMs||0).toFixed(0)} ms`);
  const rows = [];
  for (const level of (process.env.ST_LEVELS || '0,1,2,3,4,5,6,7').split(',').map(Number)) {
    const r = await page.eval(`(async () => {
      const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
      const idle = async () => { while (!ST.idle()) await sleep(20); };
      ST.go_to_scale(${level}); await sleep(100); await idle(); await sleep(300);
      const full = scaletrotter.state().frame.full_ms;
      // Orbit: a left drag across the canvas, one step per animation frame.
      const cx = 640, cy = 360;
      ST.mouse_move(cx, cy); ST.mouse_button(0, 1, cx, cy);
      const c0 = scaletrotter.state().frame.count, t0 = performance.now();
      const ms = [], build = [], spheres = [];
      let k = 0;
      while (performance.now() - t0 < ${seconds * 1000}) {
        await new Promise((r) => requestAnimationFrame(r));
        ++k; ST.mouse_move(cx + 200 * Math.sin(k / 20), cy + 60 * Math.cos(k / 25));
        const s = scaletrotter.state();
        if (!s.frame.full) ms.push(s.frame.ms), build.push(s.frame.build_ms), spheres.push(s.frame.spheres);
      }
      const c1 = scaletrotter.state().frame.count, t1 = performance.now();
      const st = scaletrotter.state();
      ST.mouse_button(0, 0, cx, cy);
      const tr = performance.now(); await sleep(50); await idle();
      const settle = performance.now() - tr;
      return { level: ${level}, name: st.level_name, fps: (c1 - c0) / ((t1 - t0) / 1000), motion_ms: ms, build_ms: build, spheres, size: [st.frame.width, st.frame.height], full, settle,
               heap_mb: HEAPU8_len() / 1048576 };
    })()`.replace('HEAPU8_len()', 'M.HEAPU8.length'), 120000);
    rows.push(r);
    console.log(`level ${r.level} ${r.name.padEnd(18)} moving: ${r.fps.toFixed(1)} fps (calls ${median(r.motion_ms).toFixed(0)} ms of which frame layer ${median(r.build_ms).toFixed(0)} ms, last at ${r.size[0]}x${r.size[1]}, ${median(r.spheres)} spheres); ` +
      `still: full-quality frame ${r.full.toFixed(0)} ms, drawn ${r.settle.toFixed(0)} ms after the drag ended; heap ${r.heap_mb.toFixed(0)} MiB`);
  }
  const errors = [...page.consoleErrors, ...(await page.eval('scaletrotter.test.errors'))];
  console.log(`console errors: ${errors.length ? errors.join(' | ') : 'none'}`);
  console.log(`WebAssembly heap at the end (the peak): ${(rows[rows.length - 1].heap_mb).toFixed(0)} MiB; the generation worker's heap at its largest ${((t.workerHeapBytes || 0) / 1048576).toFixed(0)} MiB (freed when the genome is made)`);
} finally {
  await page.close();
  server.kill();
}
