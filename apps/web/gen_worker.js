// The page's second core for making the built-in genome (app.js, startHelper):
// its own instance of the module (the page's compiled module, sent with
// the preset), with a Placer job of the same preset, places
// the chromosomes the page sends (their finest level's positions, the bulk
// of the work) and sends the positions back; the page copies them into its
// genome. No GL and no page here.
'use strict';
importScripts('scaletrotter.js');

let ready = null;
onmessage = async (e) => {
  const m = e.data;
  try {
    if (m.preset !== undefined) {
      const opts = { print: () => {}, printErr: () => {} };
      if (m.module) {
        opts.instantiateWasm = (imports, receive) => {
          WebAssembly.instantiate(m.module, imports).then((i) => receive(i, m.module),
            (err) => postMessage({ error: 'module: ' + err }));
          return {};
        };
      }
      ready = createScaleTrotter(opts).then((M) => {
        const err = M.ccall('st_placer_start', 'string', ['string'], [m.preset]);
        if (err) throw new Error(err);
        return M;
      });
      await ready;
      postMessage({ ready: true });
      return;
    }
    const M = await ready;
    const ptr = M.ccall('st_placer_place', 'number', ['number'], [m.t]);
    if (!ptr) throw new Error(M.ccall('st_placer_error', 'string', [], []));
    const n = M.ccall('st_placer_bytes', 'number', [], []);
    const bytes = M.HEAPU8.slice(ptr, ptr + n);
    postMessage({ t: m.t, bytes: bytes.buffer, heap: M.HEAPU8.length }, [bytes.buffer]);
  } catch (err) {
    postMessage({ error: String((err && err.message) || err), t: m.t });
  }
};
