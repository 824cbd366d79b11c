// ScaleTrotter's page: wires the browser (canvas, pointer, keys, files, the
// URL) to the WebAssembly module (web_main.cpp) and fills the HTML panels
// from its state. What a frame shows and how the camera moves is decided in
// the module (st_app, the frame layer), as in the desktop viewer.
'use strict';

const $ = (id) => document.getElementById(id);
const ST = {};            // the module's functions
let M = null;             // the module
let statics = null;       // chromosomes, level names (st_static)
let lastState = null;
let hashTimer = 0;
const test = { errors: [], shots: {}, log: [] };  // read by tests/web (the test hook)

// Console errors and uncaught exceptions are collected for the test hook.
const origError = console.error.bind(console);
console.error = (...a) => { test.errors.push(a.join(' ')); origError(...a); };
window.addEventListener('error', (e) => test.errors.push(String(e.message || e)));
window.addEventListener('unhandledrejection', (e) => test.errors.push(String(e.reason)));

function bind() {
  const s = 'string', n = 'number';
  const f = (name, ret, args) => { ST[name] = M.cwrap('st_' + name, ret, args); };
  f('init', s, [s]); f('generate_start', s, [s]); f('generate_step', n, [n]); f('open', s, [n, n, s]);
  f('generate_claim', n, []); f('generate_slot', n, [n]); f('generate_slot_bytes', n, [n]);
  f('generate_placed', null, [n]); f('generate_place_here', null, [n]); f('generate_waiting', n, []);
  f('resize', null, [n, n, n]); f('tick', n, []);
  f('mouse_move', null, [n, n]); f('mouse_button', null, [n, n, n, n]); f('mouse_leave', null, []);
  f('wheel', null, [n, n]); f('key', null, [s, n]);
  f('search', s, [s]); f('complete', s, [s]);
  f('go_to_scale', null, [n]); f('set_scale', null, [n]); f('set_offset', null, [n]); f('home', null, []);
  f('set_param', s, [s, n]); f('reset_params', null, []); f('load_params', s, [s]); f('params', s, []);
  f('params_file', s, []); f('use_preset', s, [s]);
  f('set_histones', null, [n]); f('set_ssao', null, [n]); f('set_view', s, [s, n, n]);
  f('state', s, []); f('static', s, []); f('cytobands', s, [s]);
  f('screenshot', n, [n, n]); f('read_canvas', n, []); f('image_width', n, []); f('image_height', n, []);
  f('script_load', s, [s, s]); f('script_size', n, []); f('script_run', s, [n]); f('idle', n, []);
}

// ---------------------------------------------------------------- start

function parseHash() {
  const out = {};
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const i = part.indexOf('=');
    out[decodeURIComponent(i < 0 ? part : part.slice(0, i))] = i < 0 ? '' : decodeURIComponent(part.slice(i + 1));
  }
  return out;
}

function setLoading(text) {
  $('loading').style.display = text ? 'flex' : 'none';
  if (text) $('loadtext').textContent = text;
}

// Back to the browser for a moment (a task: no timer clamp, not paused in a
// hidden tab as animation frames are); it paints between tasks when a frame is due.
const yieldTask = () => new Promise((r) => { const c = new MessageChannel(); c.port1.onmessage = () => r(); c.port2.postMessage(0); });
const nextPaint = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));

// The compiled WebAssembly module (streamed where the server sends
// application/wasm, from the bytes otherwise); rejects with the reason.
let compiled = null;
function compileModule() {
  const url = 'scaletrotter.wasm';
  const fromBytes = () => fetch(url).then((r) => {
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    return r.arrayBuffer();
  }).then((b) => WebAssembly.compile(b));
  if (!WebAssembly.compileStreaming) return fromBytes();
  return WebAssembly.compileStreaming(fetch(url)).catch(fromBytes);
}

async function stStart() {
  const t0 = performance.now();
  test.startMs = t0;  // the timeline's origin (test.*Ms)
  const h = parseHash();
  // One compile of the module for this page and the generation worker.
  compiled = compileModule();
  earlyHelper = startHelper(h.preset || 'human');
  let failStart = null;
  const failed = new Promise((_, reject) => { failStart = reject; });
  const loading = createScaleTrotter({
    print: (t) => test.log.push(t), printErr: (t) => test.log.push(t),
    instantiateWasm: (imports, receive) => {
      compiled.then((m) => WebAssembly.instantiate(m, imports).then((i) => receive(i, m))).catch(failStart);
      return {};
    },
  });
  try {
    M = await Promise.race([loading, failed]);
  } catch (e) {
    setLoading('This browser could not start ScaleTrotter: ' + e);
    test.errors.push('module: ' + e);
    return;
  }
  test.moduleMs = performance.now() - t0;
  bind();
  const err = ST.init('#view');
  test.initMs = performance.now() - t0;
  if (err) { if (earlyHelper) earlyHelper.stop(); setLoading(err); test.errors.push(err); return; }
  fitCanvas();
  new ResizeObserver(fitCanvas).observe($('stage'));
  wireInput();
  wirePanels();
  // The genome after the WebGL context: begun before it, the context's
  // start (a second of the GPU process in a software renderer) competes with
  // the worker for the cores, and the first frame came later (8.0-9.6 s
  // against 6.8-7.3 s, docs/BENCHMARKS.md).
  const making = await beginGenome(h.preset || 'human');
  await finishGenome(making);
  if (h.focus || h.scale || h.offset) {
    const e = ST.set_view(h.focus || '', parseFloat(h.scale || '0'), parseFloat(h.offset || '0'));
    if (e) showError('link: ' + e);
  }
  requestAnimationFrame(loop);
  test.firstFrameMs = null;
  window.scaletrotter.resolveReady();
  if (h.script) runScriptUrl(h.script);
}

// The built-in genome, one chromosome at a time between animation frames:
// the page stays responsive and the bar shows how far it is. A Web Worker
// (gen_worker.js) places chromosomes on a second core meanwhile.
async function makeGenome(preset) { await finishGenome(await beginGenome(preset)); }

async function beginGenome(preset) {
  setLoading(`Making the built-in genome (${preset}) in the page…`);
  const bar = $('loadbar');
  bar.value = 0; bar.max = 1;
  await nextPaint();
  const making = { preset, t: performance.now(), helper: null, e: ST.generate_start(preset) };
  if (!making.e) {
    making.helper = earlyHelper && earlyHelper.preset === preset ? earlyHelper : startHelper(preset);
    // The worker starts with this thread's help: wait for it (not long)
    // before this thread blocks.
    if (making.helper) { await Promise.race([making.helper.ready, sleep(kHelperWaitMs)]); making.helper.begin(); }
  } else if (earlyHelper) {
    earlyHelper.stop();
  }
  earlyHelper = null;
  return making;
}

async function finishGenome(making) {
  const { preset, helper } = making;
  const bar = $('loadbar');
  let e = making.e;
  if (!e) {
    for (;;) {
      const f = ST.generate_step(100);
      if (f >= 1) break;
      if (f < 0) { e = JSON.parse(ST.state()).error || 'the genome could not be made'; break; }
      bar.value = f;
      $('loadtext').textContent = `Making the built-in genome (${preset}) in the page: ${(100 * f).toFixed(0)}%`;
      if (helper && ST.generate_waiting()) {
        const w0 = performance.now();
        await helper.next();
        test.waitMs = (test.waitMs || 0) + performance.now() - w0;
      } else await yieldTask();
      if (helper) await helper.drain();
    }
  }
  if (helper) helper.stop();
  test.generateMs = performance.now() - making.t;
  test.generateBeganMs = making.t - (test.startMs || making.t);
  test.helperChromosomes = helper ? helper.placed : 0;
  bar.removeAttribute('value');
  setLoading('');
  if (e) showError(e);
  afterGenome();
  test.genomeReadyMs = performance.now() - (test.startMs || 0);
}

// The worker's share: it is sent chromosomes this thread claims (enough at
// once to keep it busy while this thread allocates the genome, then one
// more for each it returns) and their positions are copied into the
// genome. If it fails, this thread places what it had and goes on alone;
// where there are no workers, startHelper returns null.
const kHelperAhead = 12;     // chromosomes sent before the first comes back (the largest: ~3 s of work)
const kHelperKeep = 3;       // then kept in flight
const kHelperWaitMs = 2000;  // longest wait for the worker's module before starting without it
let earlyHelper = null;
function startHelper(preset) {
  let w;
  try { w = new Worker('gen_worker.js'); } catch (err) { test.log.push('no generation worker: ' + err); return null; }
  const h = { preset, placed: 0, seen: 0, out: new Set(), waiters: [], failed: false, begun: false };
  const wake = () => { const ws = h.waiters; h.waiters = []; ws.forEach((r) => r()); };
  let ready = null;
  h.ready = new Promise((r) => { ready = r; });
  const feed = (n) => {
    while (h.begun && !h.failed && h.out.size < n) {
      const c = ST.generate_claim();
      if (c < 0) break;
      h.out.add(c);
      w.postMessage({ t: c });
    }
  };
  const fail = (why) => {
    if (h.failed) return;
    h.failed = true;
    test.log.push('generation worker: ' + why);
    w.terminate();
    for (const c of h.out) ST.generate_place_here(c);
    h.out.clear();
    ready();
    wake();
  };
  w.onmessage = (ev) => {
    const m = ev.data;
    h.seen++;
    if (m.error) { fail(m.error); return; }
    if (m.ready) { ready(); return; }
    if (h.failed) return;
    h.out.delete(m.t);
    test.workerHeapBytes = Math.max(test.workerHeapBytes || 0, m.heap || 0);
    const ptr = ST.generate_slot(m.t);
    if (ST.generate_slot_bytes(m.t) !== m.bytes.byteLength) { fail(`chromosome ${m.t}: wrong size`); return; }
    M.HEAPU8.set(new Uint8Array(m.bytes), ptr);  // after generate_slot: the heap may have grown
    ST.generate_placed(m.t);
    h.placed++;
    feed(kHelperKeep);
    wake();
  };
  w.onerror = (ev) => { ev.preventDefault(); fail(ev.message || 'worker error'); };
  // The worker instantiates this page's compiled module (or, where a module
  // cannot be sent, compiles its own).
  compiled.then((module) => {
    try { w.postMessage({ preset, module }); } catch (e) { w.postMessage({ preset }); }
  }, (e) => fail('no module: ' + e));
  h.begin = () => { h.begun = true; feed(kHelperAhead); };
  // The browser hands this thread one worker message per task it yields:
  // take every result that came while it was stepping, so that the worker
  // is fed at once.
  h.drain = async () => { for (let s0 = -1; s0 !== h.seen;) { s0 = h.seen; await yieldTask(); } };
  h.next = () => (h.failed ? Promise.resolve() : new Promise((r) => h.waiters.push(r)));
  h.stop = () => { h.failed = true; w.terminate(); };
  return h;
}

function afterGenome() {
  statics = JSON.parse(ST.static());
  fillChromosomes();
  fillParams();
  fillLevels();
  ideogramKey = '';
}

// ---------------------------------------------------------------- frame loop

let frameTimes = [];
function loop(now) {
  const drew = ST.tick();
  if (drew) {
    frameTimes.push(now);
    if (test.firstFrameMs == null) test.firstFrameMs = performance.now() - test.startMs;
  }
  while (frameTimes.length && now - frameTimes[0] > 2000) frameTimes.shift();
  updatePanels();
  requestAnimationFrame(loop);
}

function fitCanvas() {
  const c = $('view');
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(16, Math.round(c.clientWidth * dpr)), h = Math.max(16, Math.round(c.clientHeight * dpr));
  if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
  ST.resize(w, h, 1 / dpr);
}

// ---------------------------------------------------------------- input

function wireInput() {
  const c = $('view');
  // CSS pixels: the module converts them with the ratio st_resize was given.
  const pos = (e) => { const r = c.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  c.addEventListener('pointerdown', (e) => {
    c.setPointerCapture(e.pointerId); c.focus();
    const [x, y] = pos(e); ST.mouse_button(e.button, 1, x, y);
    c.classList.add('dragging'); e.preventDefault();
  });
  c.addEventListener('pointerup', (e) => {
    const [x, y] = pos(e); ST.mouse_button(e.button, 0, x, y);
    c.classList.remove('dragging');
  });
  c.addEventListener('pointermove', (e) => {
    const [x, y] = pos(e); ST.mouse_move(x, y);
    moveTooltip(x, y);
  });
  c.addEventListener('pointerleave', () => { ST.mouse_leave(); $('tooltip').style.display = 'none'; });
  c.addEventListener('contextmenu', (e) => e.preventDefault());
  c.addEventListener('wheel', (e) => {
    e.preventDefault();
    // A notch is about 100 px of deltaY (lines: 3); trackpads send smaller steps.
    const px = e.deltaMode === 1 ? e.deltaY * 33 : e.deltaMode === 2 ? e.deltaY * 800 : e.deltaY;
    ST.wheel(-px / 100, e.shiftKey ? 1 : 0);
  }, { passive: false });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    const map = { '+': '+', '=': '+', '-': '-', PageUp: 'pageup', PageDown: 'pagedown', Home: 'home' };
    let name = map[e.key];
    if (!name && /^[0-7]$/.test(e.key)) name = e.key;
    if (e.key === 'p' || e.key === 'P') { screenshot(); e.preventDefault(); return; }
    if (!name) return;
    ST.key(name, e.shiftKey ? 1 : 0);
    e.preventDefault();
  });
  // Files: the picker and drag and drop.
  const stage = $('stage');
  stage.addEventListener('dragover', (e) => { e.preventDefault(); $('drop').style.display = 'flex'; });
  stage.addEventListener('dragleave', () => { $('drop').style.display = 'none'; });
  stage.addEventListener('drop', (e) => {
    e.preventDefault(); $('drop').style.display = 'none';
    if (e.dataTransfer.files.length) openFile(e.dataTransfer.files[0]);
  });
}

function moveTooltip(x, y) {
  const t = $('tooltip');
  t.style.left = Math.min(x + 14, $('stage').clientWidth - 200) + 'px';
  t.style.top = (y + 14) + 'px';
}

// Opens bytes as a genome; on an error the current genome stays.
async function openBytes(name, bytes) {
  setLoading(`Opening ${name}…`);
  await nextPaint();
  const p = M._malloc(Math.max(1, bytes.length));
  M.HEAPU8.set(bytes, p);
  const e = ST.open(p, bytes.length, name);  // frees p
  setLoading('');
  if (e) { showError(e); return e; }
  afterGenome();
  return '';
}

async function openFile(file) {
  const buf = new Uint8Array(await file.arrayBuffer());
  return openBytes(file.name, buf);
}

// ---------------------------------------------------------------- panels

function wirePanels() {
  const scale = $('scale');
  scale.addEventListener('input', () => ST.set_scale(parseFloat(scale.value)));
  scale.addEventListener('change', () => ST.go_to_scale(parseFloat(scale.value)));
  $('offset').addEventListener('input', () => ST.set_offset(parseFloat($('offset').value)));
  $('home').onclick = () => ST.home();
  const search = $('search');
  const go = () => { const e = ST.search(search.value); $('searchhint').textContent = e; $('searchhint').className = e ? 'hint error' : 'hint'; };
  $('go').onclick = go;
  search.addEventListener('keydown', (e) => { if (e.key === 'Enter') go(); });
  search.addEventListener('input', () => {
    const m = search.value.match(/^[A-Za-z][A-Za-z0-9-]*$/);
    const list = m ? JSON.parse(ST.complete(search.value)) : [];
    $('genes').innerHTML = '';
    for (const g of list) {
      const o = document.createElement('option');
      o.value = g.symbol; o.label = `${g.description} (${g.chrom})`;
      $('genes').appendChild(o);
    }
  });
  $('ideogram').addEventListener('click', (e) => {
    if (!lastState || !lastState.focus) return;
    const r = e.target.getBoundingClientRect();
    const bp = Math.round((e.clientX - r.left) / r.width * lastState.focus.length);
    const f = lastState.focus;
    const err = ST.search(`${f.chromosome}#${f.copy}:${bp}`);
    if (err) showError(err);
  });
  $('histones').onchange = (e) => ST.set_histones(e.target.checked ? 1 : 0);
  $('ssao').onchange = (e) => ST.set_ssao(parseInt(e.target.value, 10));
  $('showoverlay').onchange = (e) => { $('overlay').style.display = e.target.checked ? '' : 'none'; };
  $('openbtn').onclick = () => $('file').click();
  $('file').onchange = (e) => { if (e.target.files.length) openFile(e.target.files[0]); e.target.value = ''; };
  $('shotbtn').onclick = () => screenshot();
  $('errclose').onclick = () => { $('errorbox').style.display = 'none'; };
  $('resetall').onclick = () => { ST.reset_params(); fillParams(); };
  $('savepreset').onclick = () => download(new Blob([ST.params_file()], { type: 'application/json' }), 'scaletrotter-params.json');
  $('loadpreset').onclick = () => $('presetfile').click();
  $('presetfile').onchange = async (e) => {
    const f = e.target.files[0]; if (!f) return;
    const err = ST.load_params(await f.text()); if (err) showError(err);
    fillParams(); e.target.value = '';
  };
  $('gen').onclick = () => makeGenome($('preset').value);
}

function fillLevels() {
  const names = statics.levels;
  $('ticks').innerHTML = names.map((n, i) => `<span title="${n}">${i}</span>`).join('');
  $('levels').innerHTML = '';
  names.forEach((n, i) => {
    const b = document.createElement('button');
    b.textContent = `${i} ${n}`; b.onclick = () => ST.go_to_scale(i); b.dataset.level = i;
    $('levels').appendChild(b);
  });
  const sel = $('preset');
  if (!sel.options.length) {
    for (const p of statics.presets) { const o = document.createElement('option'); o.value = o.textContent = p; sel.appendChild(o); }
    sel.value = parseHash().preset || 'human';
  }
}

function fillChromosomes() {
  const box = $('chroms');
  box.innerHTML = '';
  for (const c of statics.chromosomes) {
    const s = document.createElement('span');
    s.innerHTML = `<i style="background:${c.colour}"></i>${c.label.replace(/^chr/, '')}`;
    s.title = `${c.label}, ${(c.length / 1e6).toFixed(1)} Mb: click to focus`;
    s.onclick = () => { const e = ST.search(`${c.name}#${c.copy}`); if (e) showError(e); };
    box.appendChild(s);
  }
}

function fillParams() {
  const box = $('params');
  box.innerHTML = '';
  for (const p of JSON.parse(ST.params())) {
    const d = document.createElement('div');
    d.className = 'param';
    const step = (p.max - p.min) / 200;
    d.innerHTML = `<label title="${p.help}">${p.name}</label>
      <div class="row"><input type="range" min="${p.min}" max="${p.max}" step="${step}" value="${p.value}">
      <span>${fmtNum(p.value)}</span><button title="reset to ${p.default}">↺</button></div>`;
    const r = d.querySelector('input'), v = d.querySelector('span');
    r.oninput = () => { const e = ST.set_param(p.name, parseFloat(r.value)); v.textContent = fmtNum(parseFloat(r.value)); v.className = e ? 'error' : ''; v.title = e; };
    d.querySelector('button').onclick = () => { r.value = p.default; r.oninput(); };
    box.appendChild(d);
  }
  const pre = document.createElement('div');
  pre.className = 'row';
  pre.innerHTML = '<button>teaching</button><button>expert</button>';
  pre.querySelectorAll('button').forEach((b) => { b.onclick = () => { const e = ST.use_preset(b.textContent); if (e) showError(e); fillParams(); }; });
  box.prepend(pre);
}

const fmtNum = (x) => Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 10 ? x.toFixed(1) : x.toFixed(2);

let ideogramKey = '';
function drawIdeogram(force) {
  const s = lastState;
  if (!s || !s.focus) return;
  const key = `${s.focus.chromosome}:${s.focus.bp}`;
  if (!force && key === ideogramKey) return;
  ideogramKey = key;
  const c = $('ideogram'), g = c.getContext('2d');
  const W = c.width, H = c.height, len = s.focus.length || 1;
  g.clearRect(0, 0, W, H);
  const bands = JSON.parse(ST.cytobands(s.focus.chromosome));
  const y0 = 14, bh = 30;
  for (const b of bands) {
    const x0 = b.start / len * W, x1 = b.end / len * W;
    if (b.stain === 'acen') { g.fillStyle = '#b04040'; g.fillRect(x0, y0 + bh * 0.25, x1 - x0, bh * 0.5); continue; }
    const v = Math.round(255 * (1 - b.shade));
    g.fillStyle = `rgb(${v},${v},${v})`; g.fillRect(x0, y0, x1 - x0, bh);
  }
  g.strokeStyle = '#555'; g.strokeRect(0.5, y0 + 0.5, W - 1, bh - 1);
  if (s.focus.bp >= 0) {
    const x = s.focus.bp / len * W;
    g.fillStyle = '#d02020'; g.fillRect(x - 2, 0, 4, H);
  }
  g.fillStyle = '#222'; g.font = '20px sans-serif';
  g.fillText(s.focus.chromosome, 4, H - 2);
  $('bandlabel').textContent = s.focus.band ? `${s.focus.chromosome}${s.focus.band}` : '';
}

let panelTick = 0;
function updatePanels() {
  const s = JSON.parse(ST.state());
  lastState = s;
  if (!s.loaded) return;
  if (s.error && s.error !== showError.last) showError(s.error);
  const scale = $('scale');
  if (document.activeElement !== scale) scale.value = s.scale;
  $('scaleval').textContent = s.scale.toFixed(2);
  if (document.activeElement !== $('offset')) $('offset').value = s.offset;
  $('offsetval').textContent = s.offset.toFixed(2);
  $('levelname').textContent = `${s.level} · ${s.level_name}`;
  document.querySelectorAll('#levels button').forEach((b) => b.classList.toggle('on', +b.dataset.level === s.level));
  const bp = s.focus.bp >= 0 ? s.focus.bp.toLocaleString('en-US') : 'median fiber';
  $('focuslabel').textContent = `${s.focus.label}: ${bp}`;
  const t = $('tooltip');
  if (s.hover.title) {
    t.innerHTML = `<b>${esc(s.hover.title)}</b>${s.hover.lines.map(esc).join('<br>')}`;
    t.style.display = 'block';
  } else t.style.display = 'none';
  const fps = frameTimes.length > 1 ? (frameTimes.length - 1) / ((frameTimes[frameTimes.length - 1] - frameTimes[0]) / 1000) : 0;
  $('overlay').textContent = `${s.frame.ms.toFixed(0)} ms (${s.frame.full ? 'full' : 'motion'} ${s.frame.width}x${s.frame.height})` +
    `\nframe layer ${s.frame.build_ms.toFixed(0)} ms · ${s.frame.spheres.toLocaleString('en-US')} spheres` +
    (fps ? `\n${fps.toFixed(1)} fps while drawing` : '');
  $('statusbar').textContent = [s.genome, s.status, s.blank, ...(s.notes || [])].filter(Boolean).join(' · ');
  if (++panelTick % 10 === 1) drawIdeogram(false);
  if (!s.moving) scheduleHash(s);
}

let hashKey = '';
function scheduleHash(s) {
  const focus = s.focus.bp >= 0 ? `${s.focus.chromosome}${s.focus.copy ? '#' + s.focus.copy : ''}:${s.focus.bp}` : s.focus.chromosome;
  const key = `${focus}|${s.scale.toFixed(2)}|${s.offset.toFixed(2)}`;
  if (key === hashKey) return;
  hashKey = key;
  clearTimeout(hashTimer);
  hashTimer = setTimeout(() => {
    const next = { ...parseHash(), focus, scale: s.scale.toFixed(2), offset: s.offset.toFixed(2) };
    delete next.script;
    const text = '#' + Object.entries(next).map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&');
    if (text !== location.hash) history.replaceState(null, '', text);
  }, 400);
}

const esc = (t) => String(t).replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' }[c]));

function showError(e) {
  showError.last = e;
  $('errtext').textContent = e;
  $('errorbox').style.display = 'block';
}

// ---------------------------------------------------------------- images

function imageFrom(ptr) {
  const w = ST.image_width(), h = ST.image_height();
  if (!ptr || !w || !h) return null;
  return { width: w, height: h, rgba: new Uint8ClampedArray(M.HEAPU8.buffer, ptr, w * h * 4).slice() };
}

function toCanvas(img) {
  const c = document.createElement('canvas');
  c.width = img.width; c.height = img.height;
  c.getContext('2d').putImageData(new ImageData(img.rgba, img.width, img.height), 0, 0);
  return c;
}

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob); a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 5000);
}

function screenshot() {
  const m = $('shotsize').value.match(/^\s*(\d+)\s*[x×]\s*(\d+)\s*$/);
  const img = imageFrom(ST.screenshot(m ? +m[1] : 0, m ? +m[2] : 0));
  if (!img) return;
  const stamp = new Date().toISOString().replace(/[-:]/g, '').replace(/\..*/, '').replace('T', '-');
  toCanvas(img).toBlob((b) => download(b, `scaletrotter-${stamp}.png`), 'image/png');
}

// ---------------------------------------------------------------- scripts (the viewer's format)

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function runScript(text, name) {
  const e = ST.script_load(text, name);
  if (e) return { ok: false, message: e };
  const n = ST.script_size();
  for (let i = 0; i < n; ++i) {
    const r = JSON.parse(ST.script_run(i));
    if (r.kind === 'failed') return { ok: false, message: `${name} line ${r.line}: ${r.message}` };
    if (r.kind === 'quit') break;
    if (r.kind === 'wait') await sleep(r.seconds * 1000);
    if (r.kind === 'wait-idle') {
      const t0 = performance.now();
      await sleep(50);
      while (!ST.idle()) {
        if (performance.now() - t0 > 120000) return { ok: false, message: `${name}: wait-idle never ended` };
        await sleep(30);
      }
    }
    if (r.kind === 'drag') {  // window (device) pixels, as the viewer's scripts give them
      const d = window.devicePixelRatio || 1;
      ST.mouse_move(r.x0 / d, r.y0 / d); ST.mouse_button(r.button, 1, r.x0 / d, r.y0 / d);
      for (let k = 1; k <= r.steps; ++k) {
        await nextPaint();
        ST.mouse_move((r.x0 + (r.x1 - r.x0) * k / r.steps) / d, (r.y0 + (r.y1 - r.y0) * k / r.steps) / d);
      }
      ST.mouse_button(r.button, 0, r.x1 / d, r.y1 / d);
    }
    if (r.kind === 'screenshot') {
      const img = imageFrom(r.width > 0 ? ST.screenshot(r.width, r.height) : ST.read_canvas());
      test.shots[r.path] = img ? toCanvas(img).toDataURL('image/png') : null;
    }
    if (r.kind === 'open') {
      const resp = await fetch(r.path);
      if (!resp.ok) { await openBytes(r.path.split('/').pop(), new Uint8Array(0)); continue; }
      await openBytes(r.path.split('/').pop(), new Uint8Array(await resp.arrayBuffer()));
    }
    await nextPaint();
  }
  return { ok: true, message: '' };
}

async function runScriptUrl(url) {
  const resp = await fetch(url);
  const r = await runScript(await resp.text(), url);
  test.scriptResult = r;
  if (!r.ok) showError(r.message);
}

// The test hook (tests/web): ready, the state, scripts, canvas pixels.
window.scaletrotter = {
  test,
  ready: null,
  resolveReady: null,
  state: () => JSON.parse(ST.state()),
  runScript,
  openBytes,
  pixels: () => imageFrom(ST.read_canvas()),
};
window.scaletrotter.ready = new Promise((r) => { window.scaletrotter.resolveReady = r; });
