// web/tune.js -- the page of `twodof tune SPEC`: knobs for the design method's parameters, the
// server's design, verdict and responses (POST /api/design), drawn as SVG plots with units on
// every axis, beside the ghost curves of the design the page opened with and of the 1DOF
// baseline.  No library, no network beyond this server.
//
// The page keeps two SPECs: `good`, the last one the server designed (what the plots, the
// tables, "Save SPEC" and "Export C" show), and `spec`, the one being edited.  A knob edits
// `spec` and asks for a design; one request is in flight at a time and moves made meanwhile are
// sent as one request when it returns.  A SPEC the server refuses (HTTP 400) shows the error
// and leaves `good` and everything drawn from it as they were.
'use strict';

(() => {
  // ---- knobs: per method, the [design] keys a person tunes ---------------------------------
  // scale: lin (min..max), log (v0/10..v0*10), log0 (0, then log), neglog (negative poles).
  // optional: the key may be absent (the method's own choice); its box then shows `from`
  // (the value the design used) and moving the knob sets it.  array: written as [value].
  // unit: 'y' and 'u' stand for the plant's units.
  const KNOBS = {
    'linear-motor': [
      {key: 'wc', unit: 'rad/s', scale: 'log', help: 'closed-loop bandwidth, T = wc/(s + wc) (000 eq 9)'},
      {key: 'N', scale: 'log', optional: true, def: 10, help: 'derivative filter, Tf = Kd/(Kp N)'},
    ],
    'auto': [
      {key: 'Ms', scale: 'lin', min: 1.1, max: 2.5, optional: true, def: 1.4,
       help: 'robustness target: max |S|'},
      {key: 'wc', unit: 'rad/s', scale: 'log', optional: true,
       from: (d) => d.achieved && d.achieved.wc, help: 'gain-crossover target'},
      {key: 'focus', options: ['balanced', 'disturbance', 'reference'], optional: true,
       def: 'balanced', help: 'what the design favours'},
      {key: 'b', scale: 'lin', min: 0, max: 1.5, optional: true, from: (d) => d.pid2 && d.pid2.b,
       help: 'setpoint weight of P (the design\'s choice when not set)'},
      {key: 'c', scale: 'lin', min: 0, max: 1.5, optional: true, from: (d) => d.pid2 && d.pid2.c,
       help: 'setpoint weight of D'},
    ],
    'taguchi-araki': [
      {key: 'controller', options: ['pid', 'pi'], optional: true, def: 'pid', help: 'Table 1-2 (PID) or 3 (PI)'},
      {key: 'delta', scale: 'log', optional: true, def: 10, help: 'derivative gain, tau = TD/delta (002 eq 1)'},
      {key: 'alpha', scale: 'lin', min: 0, max: 1, optional: true,
       from: (d) => d.params && d.params.alpha, help: 'setpoint weight, b = 1 - alpha (002 eq 2; the table\'s when not set)'},
      {key: 'beta', scale: 'lin', min: 0, max: 2, optional: true,
       from: (d) => d.params && d.params.beta, help: 'derivative setpoint weight, c = 1 - beta'},
    ],
    'h2hinf-pi': [
      {key: 'alphas', label: 'alpha', array: true, scale: 'lin', min: 0, max: 2, optional: true,
       from: (d) => d.knee && d.knee.alpha,
       help: 'E2 slack (003 eq 13): min Einf s.t. E2 <= min E2 + alpha (the knee of the list when not set)'},
      {key: 'k1', scale: 'lin', min: 0, max: 5, optional: true, def: 1, help: 'weight of the load ISE in E2 (eq 11)'},
      {key: 'k2', scale: 'lin', min: 0, max: 5, optional: true, def: 1, help: 'weight of Rw in Einf (eq 11)'},
    ],
    'rst': [
      {key: 'xi', scale: 'lin', min: 0.2, max: 2, help: 'damping of the dominant pair'},
      {key: 'w0', unit: 'rad/s', scale: 'log', help: 'natural frequency of the dominant pair'},
      {key: 'fast_pole', unit: '1/s', scale: 'neglog', optional: true,
       help: 'reference-model poles beyond the pair (s-plane)'},
      {key: 'observer_pole', unit: '1/s', scale: 'neglog', optional: true, help: 'observer roots (s-plane)'},
    ],
    'manual': [
      {key: 'Kp', unit: 'u/y', scale: 'log', help: 'proportional gain'},
      {key: 'Ki', unit: 'u/(y s)', scale: 'log0', optional: true, def: 0, help: 'integral gain'},
      {key: 'Kd', unit: 'u s/y', scale: 'log0', optional: true, def: 0, help: 'derivative gain'},
      {key: 'Tf', unit: 's', scale: 'log0', optional: true, def: 0, help: 'derivative filter time constant'},
      {key: 'b', scale: 'lin', min: 0, max: 1.5, optional: true, def: 1, help: 'setpoint weight of P'},
      {key: 'c', scale: 'lin', min: 0, max: 1.5, optional: true, def: 1, help: 'setpoint weight of D'},
    ],
  };
  const SLIDER_STEPS = 1000;

  const st = {
    session: null, initial: null, last: null,
    good: null, spec: null,
    knobs: [], knobsMethod: null, dragging: null,
    pending: null, inFlight: false, drawing: 0, idleWaiters: [],
    moves: [], saved: null, exported: null,
  };

  const $ = (id) => document.getElementById(id);
  const clone = (x) => JSON.parse(JSON.stringify(x));
  const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'}[c]));
  const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
  const shownHtml = new Map();
  function setInner(id, html) {  // a table left as it is when its text is (no new layout)
    if (shownHtml.get(id) !== html) shownHtml.set(id, html), $(id).innerHTML = html;
  }

  function fmt(v, digits = 4) {
    if (v === null || v === undefined) return '—';
    if (typeof v !== 'number') return String(v);
    if (!Number.isFinite(v)) return v > 0 ? '∞' : '-∞';
    if (v === 0) return '0';
    const a = Math.abs(v);
    if (a >= 1e5 || a < 1e-3) return v.toExponential(digits - 1).replace('e+', 'e');
    return String(Number(v.toPrecision(digits)));
  }

  function unitText(u) {
    const U = (st.last && st.last.units) || {};
    return u.replace(/\bu\b/g, U.u || 'u').replace(/\by\b/g, U.y || 'y');
  }

  // ---- talking to the server ----------------------------------------------------------------
  async function postJson(path, body) {
    let res;
    try {
      res = await fetch(path, {method: 'POST', headers: {'Content-Type': 'application/json'}, body: JSON.stringify(body)});
    } catch (e) {
      return {ok: false, data: {error: 'server: not reachable (' + e.message + ')'}};
    }
    let data, text = '';
    const tHeaders = performance.now();
    try {
      text = await res.text();
      data = JSON.parse(text);
    } catch (e) {
      data = {error: 'server: HTTP ' + res.status + ' without JSON'};
    }
    return {ok: res.ok, data, bytes: text.length, net: netTiming(path, tHeaders)};
  }

  // Where the time of the last request to `path` went (Resource Timing; the buffer is emptied,
  // so that it never fills): queue (to the request's start: connection setup, a socket),
  // wait (request sent to the answer's first byte: the server), body (its transfer), parse
  // (text and JSON.parse after the headers).
  function netTiming(path, tHeaders) {
    const entries = performance.getEntriesByType('resource').filter((e) => e.name.endsWith(path.split('?')[0]));
    performance.clearResourceTimings();
    const e = entries[entries.length - 1];
    if (!e || !e.requestStart) return null;
    return {queue_ms: e.requestStart - e.startTime, new_connection: e.connectEnd > e.connectStart,
            wait_ms: e.responseStart - e.requestStart, body_ms: e.responseEnd - e.responseStart,
            parse_ms: performance.now() - Math.max(tHeaders, e.responseEnd)};
  }

  function painted() {  // after the frame that shows the new DOM
    return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
  }

  // Coalescing: one request is in flight at a time; the moves made meanwhile replace each other
  // in `pending`, so a drag sends a request only when the previous one has answered, and always
  // ends on the last value.  The next request goes out as soon as an answer arrives, before
  // that answer is drawn: the server designs while the page draws.
  function schedule(spec, t0, source) {
    if (st.pending) st.pending.spec = spec, st.pending.source = source;
    else st.pending = {spec, t0, source};
    if (!st.inFlight) sendNext();
  }

  function settled() {  // nothing pending, in flight or being drawn: wake whoever waits
    if (st.pending || st.inFlight || st.drawing) return;
    setBusy(false);
    st.idleWaiters.splice(0).forEach((w) => w());
  }

  // Method auto's trade-off over Ms is nine more designs (20-30 ms of the server's CPU when wc,
  // focus or N move; the rows are kept while Ms, b, c or overshoot move), and the page draws
  // none of it: a move asks for the SPEC with tradeoff = false, draws that, and then, when no
  // other move waits, asks for the SPEC itself, whose answer (the same design, verdict and
  // curves, and the trade-off rows) becomes the page's design: what Save SPEC and `twodof
  // design --json` give.  st.moves calls the two answers "design" and "rest" ("all": one).
  function withoutTradeoff(spec) {
    const d = spec.design;
    if (!d || d.method !== 'auto' || d.tradeoff === false) return null;
    const ask = clone(spec);
    ask.design.tradeoff = false;
    return ask;
  }

  async function sendNext() {
    if (!st.pending) return settled();
    const {spec, t0, source, rest} = st.pending;
    st.pending = null;
    st.inFlight = true;
    setBusy(true);
    const first = rest ? null : withoutTradeoff(spec);
    const part = rest ? 'rest' : first ? 'design' : 'all';
    const tSend = performance.now();
    const {ok, data, bytes, net} = await postJson('/api/design', first || spec);
    const tReceived = performance.now();
    st.inFlight = false;
    if (ok) {
      st.good = spec;
      st.last = data;
      st.drawing += 1;
      if (st.pending) sendNext();
      clearError();
      const tRender = performance.now();
      render();
      const tRendered = performance.now();
      await painted();
      const tDrawn = performance.now();
      st.drawing -= 1;
      st.moves.push({source, redraw_ms: tDrawn - t0, server_ms: data.server_ms, server_cpu_ms: data.server_cpu_ms,
                     fetch_ms: tReceived - tSend, render_ms: tDrawn - tReceived,
                     script_ms: tRendered - tRender, bytes, cached: !!data.cached, net, part});
      if (first && !st.pending && !st.inFlight) st.pending = {spec, t0: performance.now(), source, rest: true};
    } else {
      showError(data.error || 'server: refused', source);
      if (!st.pending) {  // keep the last good design: edits continue from it
        st.spec = clone(st.good);
        $('method').value = st.good.design.method;
        if (st.knobsMethod !== st.good.design.method) buildKnobs();
      }
    }
    if (!st.inFlight) sendNext(); else settled();
  }

  function setBusy(on) {
    const s = $('status');
    if (on && !s.classList.contains('error')) s.textContent = 'designing…', s.className = 'status busy';
    if (!on && s.classList.contains('busy')) s.textContent = '', s.className = 'status';
  }

  function showError(message, source) {
    const s = $('status');
    s.textContent = message + ' (the plots show the last good design)';
    s.className = 'status error';
    st.knobs.forEach((k) => k.number.classList.toggle('bad', k.def.key === source));
  }

  function clearError() {
    $('status').textContent = '';
    $('status').className = 'status';
    st.knobs.forEach((k) => k.number.classList.remove('bad'));
  }

  function download(name, text) {
    const url = URL.createObjectURL(new Blob([text], {type: 'text/plain'}));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    a.textContent = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  }

  async function saveSpec() {
    const {ok, data} = await postJson('/api/spec', st.good);
    if (!ok) return showError(data.error, null);
    st.saved = data;
    download(data.file, data.toml);
  }

  // A stored (uncompressed) ZIP of the files (PKWARE APPNOTE.TXT 4.3: local headers, central
  // directory, end record): one download, as a browser allows one per click.
  function crc32(bytes) {
    let c, crc = 0xffffffff;
    for (const b of bytes) {
      c = (crc ^ b) & 0xff;
      for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crc = (crc >>> 8) ^ c;
    }
    return (crc ^ 0xffffffff) >>> 0;
  }

  function zip(files) {
    const enc = new TextEncoder(), parts = [], central = [];
    let offset = 0;
    const header = (size) => { const b = new Uint8Array(size); return [b, new DataView(b.buffer)]; };
    for (const f of files) {
      const name = enc.encode(f.name), data = enc.encode(f.text), crc = crc32(data);
      const [h, v] = header(30);
      v.setUint32(0, 0x04034b50, true); v.setUint16(4, 20, true); v.setUint16(8, 0, true);
      v.setUint16(12, 0x21, true);  // 1980-01-01: the files carry no time of their own
      v.setUint32(14, crc, true); v.setUint32(18, data.length, true); v.setUint32(22, data.length, true);
      v.setUint16(26, name.length, true);
      const [c, w] = header(46);
      w.setUint32(0, 0x02014b50, true); w.setUint16(4, 20, true); w.setUint16(6, 20, true);
      w.setUint16(14, 0x21, true);
      w.setUint32(16, crc, true); w.setUint32(20, data.length, true); w.setUint32(24, data.length, true);
      w.setUint16(28, name.length, true); w.setUint32(42, offset, true);
      parts.push(h, name, data);
      central.push(c, name);
      offset += 30 + name.length + data.length;
    }
    const size = central.reduce((n, b) => n + b.length, 0);
    const [e, x] = header(22);
    x.setUint32(0, 0x06054b50, true); x.setUint16(8, files.length, true); x.setUint16(10, files.length, true);
    x.setUint32(12, size, true); x.setUint32(16, offset, true);
    return new Blob([...parts, ...central, e], {type: 'application/zip'});
  }

  async function exportC() {
    const type = $('c-type').value;
    const {ok, data} = await postJson('/api/codegen?type=' + encodeURIComponent(type), st.good);
    if (!ok) return showError(data.error, null);
    st.exported = data;
    const name = data.files[0].name.replace(/\.h$/, '') + '_' + type + '.zip';
    const box = $('exports');
    box.textContent = 'C (' + type + '): ';
    for (const f of data.files) {  // each file on its own too, one click each
      const a = document.createElement('a');
      a.href = URL.createObjectURL(new Blob([f.text], {type: 'text/plain'}));
      a.download = f.name;
      a.textContent = f.name;
      box.appendChild(a);
    }
    const url = URL.createObjectURL(zip(data.files));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
  }

  // ---- knobs ------------------------------------------------------------------------------
  function knobDefs(method) {
    if (KNOBS[method]) return KNOBS[method];
    // another method: every number of its [design] table (Ts stays the SPEC's)
    const d = (st.good && st.good.design) || {};
    return Object.keys(d).filter((k) => k !== 'method' && k !== 'Ts' && isNum(d[k]))
      .map((k) => ({key: k, scale: d[k] > 0 ? 'log' : d[k] < 0 ? 'neglog' : 'lin', min: -1, max: 1}));
  }

  function designed(def) {  // the value the last design used, for a key the SPEC leaves out
    const d = st.last && st.last.design;
    if (d && def.from) {
      const v = def.from(d);
      if (v !== undefined && v !== null) return v;
    }
    return def.def;
  }

  function knobValue(def) {
    const v = st.good.design[def.key];
    if (v === undefined) return designed(def);
    return def.array && Array.isArray(v) ? (v.length === 1 ? v[0] : designed(def)) : v;
  }

  function isSet(def) {
    const v = st.good.design[def.key];
    return v !== undefined && !(def.array && Array.isArray(v) && v.length !== 1);
  }

  function range(def, v0) {
    const s = def.scale;
    if (s === 'lin') return [Math.min(def.min, isNum(v0) ? v0 : def.min), Math.max(def.max, isNum(v0) ? v0 : def.max)];
    let m = isNum(v0) && v0 !== 0 ? Math.abs(v0) : 0;
    if (m === 0) {  // a zero gain: a scale from the design's bandwidth and Kp
      const d = st.last && st.last.design, wb = d && d.verdict && d.verdict.bandwidth;
      const kp = d && d.pid2 ? Math.abs(d.pid2.Kp) || 1 : 1, w = isNum(wb) && wb > 0 ? wb : 1;
      m = def.key === 'Ki' ? kp * w : def.key === 'Kd' ? kp / w : def.key === 'Tf' ? 0.1 / w : 1;
    }
    return [m / 10, m * 10];
  }

  function toPos(k, v) {
    if (!isNum(v)) return 0;
    const [lo, hi] = k.range, s = k.def.scale;
    let f;
    if (s === 'lin') f = (v - lo) / (hi - lo);
    else if (s === 'log0' && v <= 0) return 0;
    else {
      const a = Math.abs(v);
      f = (Math.log(a) - Math.log(lo)) / (Math.log(hi) - Math.log(lo));
      if (s === 'log0') f = 1 / SLIDER_STEPS + f * (1 - 1 / SLIDER_STEPS);
    }
    return Math.round(Math.min(1, Math.max(0, f)) * SLIDER_STEPS);
  }

  function fromPos(k, p) {
    const [lo, hi] = k.range, s = k.def.scale;
    let f = p / SLIDER_STEPS, v;
    if (s === 'lin') v = lo + f * (hi - lo);
    else {
      if (s === 'log0') {
        if (p === 0) return 0;
        f = (f - 1 / SLIDER_STEPS) / (1 - 1 / SLIDER_STEPS);
      }
      v = Math.exp(Math.log(lo) + f * (Math.log(hi) - Math.log(lo)));
      if (s === 'neglog') v = -v;
    }
    return Number(v.toPrecision(3));  // a slider gives three digits: the saved SPEC stays readable
  }

  function buildKnobs() {
    const box = $('knobs');
    box.textContent = '';
    st.knobs = [];
    st.knobsMethod = st.good.design.method;
    for (const def of knobDefs(st.knobsMethod)) {
      const id = 'knob-' + def.key;
      const div = document.createElement('div');
      div.className = 'knob';
      div.dataset.key = def.key;
      const label = document.createElement('label');
      label.htmlFor = id;
      const unit = def.unit ? ' [' + unitText(def.unit) + ']' : '';
      label.innerHTML = esc((def.label || def.key) + unit) + (def.help ? ' <small>' + esc(def.help) + '</small>' : '');
      div.appendChild(label);
      const k = {def, div, range: null, slider: null, number: null, use: null};
      if (def.optional) {
        const use = document.createElement('input');
        use.type = 'checkbox';
        use.className = 'use';
        use.title = 'set in the SPEC (unchecked: the method\'s own choice)';
        use.addEventListener('change', () => {
          if (use.checked) knobEdited(k, valueOf(k), performance.now());
          else knobEdited(k, undefined, performance.now());
        });
        label.prepend(use);
        k.use = use;
      }
      if (def.options) {
        const sel = document.createElement('select');
        sel.id = id;
        for (const o of def.options) sel.appendChild(new Option(o, o));
        sel.addEventListener('change', () => knobEdited(k, sel.value, performance.now()));
        div.appendChild(sel);
        k.number = sel;
      } else {
        const v0 = knobValue(def);
        k.range = range(def, v0);
        const slider = document.createElement('input');
        slider.type = 'range';
        slider.min = 0;
        slider.max = SLIDER_STEPS;
        slider.step = 1;
        slider.id = id;
        slider.setAttribute('aria-label', def.key);
        const number = document.createElement('input');
        number.type = 'number';
        number.step = 'any';
        number.setAttribute('aria-label', def.key + ' value');
        slider.addEventListener('input', () => {
          const v = fromPos(k, Number(slider.value));
          number.value = String(v);
          st.dragging = k;
          knobEdited(k, v, performance.now());
        });
        slider.addEventListener('change', () => { st.dragging = null; });
        number.addEventListener('change', () => {
          const text = number.value.trim();
          if (text === '' && def.optional) return knobEdited(k, undefined, performance.now());
          const v = text === '' ? number.validationMessage || text : Number(text);
          if (isNum(v)) {  // a typed value outside the slider's range widens it
            if (def.scale === 'lin') k.range = [Math.min(k.range[0], v), Math.max(k.range[1], v)];
            else if (v !== 0) k.range = [Math.min(k.range[0], Math.abs(v)), Math.max(k.range[1], Math.abs(v))];
            slider.value = toPos(k, v);
          }
          knobEdited(k, isNum(v) ? v : text, performance.now());
        });
        div.appendChild(slider);
        div.appendChild(number);
        k.slider = slider;
        k.number = number;
      }
      box.appendChild(div);
      st.knobs.push(k);
    }
    if (!st.knobs.length) box.textContent = 'This method has no numeric knobs; switch the method above.';
    syncKnobs();
  }

  function valueOf(k) {
    if (k.def.options) return k.number.value;
    const v = Number(k.number.value);
    return isNum(v) ? v : knobValue(k.def);
  }

  function syncKnobs() {
    for (const k of st.knobs) {
      const v = knobValue(k.def), set = isSet(k.def);
      if (k.use) k.use.checked = set;
      k.div.classList.toggle('off', !!k.def.optional && !set);
      if (k.def.options) { k.number.value = v === undefined ? k.def.def : v; continue; }
      if (st.dragging === k) continue;  // never move the thumb under the person's hand
      if (document.activeElement !== k.number) k.number.value = isNum(v) ? String(v) : '';
      k.slider.value = toPos(k, v);
    }
  }

  function knobEdited(k, value, t0) {
    const spec = clone(st.spec);
    if (value === undefined) delete spec.design[k.def.key];
    else spec.design[k.def.key] = k.def.array && isNum(value) ? [value] : value;
    st.spec = spec;
    schedule(spec, t0, k.def.key);
  }

  // Seeds for a method switched to: its required keys from the design shown now.
  function seedDesign(method) {
    const d = st.last.design, pid = d.pid2, v = d.verdict || {};
    const wb = isNum(v.bandwidth) && v.bandwidth > 0 ? v.bandwidth : 1;
    const w = Number(wb.toPrecision(3));
    const Ts = st.good.simulation && st.good.simulation.Ts;
    switch (method) {
      case 'manual':
        return pid ? {Kp: pid.Kp, Ki: pid.Ki, Kd: pid.Kd, Tf: pid.Tf, b: pid.b, c: pid.c} : {Kp: 1};
      case 'linear-motor': return {wc: w};
      case 'rst': return {Ts, xi: 0.7, w0: w, fast_pole: -3 * w, observer_pole: -5 * w};
      case 'taguchi-araki': return {controller: 'pid', delta: 10};
      case 'auto': return {Ms: 1.4};
      default: return {};
    }
  }

  function switchMethod() {
    const m = $('method').value;
    const spec = clone(st.good);
    spec.design = Object.assign({method: m}, seedDesign(m));
    st.spec = spec;
    schedule(spec, performance.now(), 'method');
  }

  // ---- tables -----------------------------------------------------------------------------
  function cell(v, text, cls) {
    const a = isNum(v) ? ' data-value="' + String(v) + '"' : '';
    return '<td' + a + (cls ? ' class="' + cls + '"' : '') + '>' + esc(text === undefined ? fmt(v) : text) + '</td>';
  }

  function verdictRows(v) {
    if (!v) return null;
    const unstable = !v.stable;
    const gms = (v.gain_margins || []).map((g) => fmt(g.gm, 3) + ' at ' + fmt(g.w, 3)).join(', ') || '∞';
    return {
      stable: [v.stable, (v.stable ? 'yes' : 'NO') + (v.sampled ? ' (sampled)' : ''), unstable ? 'unstable' : ''],
      Ms: [v.Ms, v.Ms === null ? '∞' : fmt(v.Ms)],
      w_Ms: [v.w_Ms], Mt: [v.Mt, v.Mt === null ? '∞' : fmt(v.Mt)],
      gain_margins: [null, gms], phase_margin_deg: [v.phase_margin_deg, v.phase_margin_deg === null ? '∞' : fmt(v.phase_margin_deg)],
      wc: [v.wc], delay_margin: [v.delay_margin, v.delay_margin === null ? '∞' : fmt(v.delay_margin)],
      bandwidth: [v.bandwidth, v.bandwidth === null ? '∞' : fmt(v.bandwidth)],
    };
  }

  function renderVerdict() {
    const cols = [['this design', st.last.design.verdict], ['as opened', st.initial.design.verdict],
                  [st.last.baseline ? '1DOF baseline' : '', st.last.baseline && st.last.baseline.verdict]];
    const rows = [['stable', 'stable'], ['Ms', 'Ms'], ['w_Ms', 'at [rad/s]'], ['Mt', 'Mt'],
                  ['gain_margins', 'gain margins at [rad/s]'], ['phase_margin_deg', 'phase margin [deg]'],
                  ['wc', 'crossover [rad/s]'], ['delay_margin', 'delay margin [s]'], ['bandwidth', 'bandwidth [rad/s]']];
    const r = cols.map(([, v]) => verdictRows(v));
    let h = '<tr><th></th>' + cols.map(([n]) => '<th>' + esc(n) + '</th>').join('') + '</tr>';
    for (const [key, name] of rows) {
      h += '<tr data-key="' + key + '"><td>' + esc(name) + '</td>';
      for (let i = 0; i < cols.length; ++i) {
        const x = r[i] && r[i][key];
        h += x ? cell(x[0], x[1], x[2]).replace('<td', '<td data-col="' + i + '"') : '<td></td>';
      }
      h += '</tr>';
    }
    setInner('verdict', h);
    $('loop').textContent = (st.last.design.verdict && st.last.design.verdict.loop) || '';
  }

  function renderMetrics() {
    const U = st.last.units || {}, yu = U.y || 'y', uu = U.u || 'u';
    const cols = [st.last.metrics, st.initial.metrics, st.last.baseline && st.last.baseline.metrics];
    const rows = [
      ['setpoint step (unit)', null],
      ['rise time [s]', (m) => m.setpoint && m.setpoint.rise_time, 'sp_rise'],
      ['settling time [s]', (m) => m.setpoint && m.setpoint.settling_time, 'sp_settle'],
      ['overshoot [%]', (m) => m.setpoint && m.setpoint.overshoot, 'sp_overshoot'],
      ['IAE [' + yu + ' s]', (m) => m.setpoint && m.setpoint.iae, 'sp_iae'],
      ['max |u| [' + uu + ']', (m) => m.setpoint && m.setpoint.max_abs_u, 'sp_umax'],
      ['load step (unit, at the plant input)', null],
      ['peak |y| [' + yu + ']', (m) => m.load && m.load.peak, 'ld_peak'],
      ['settling time [s]', (m) => m.load && m.load.settling_time, 'ld_settle'],
      ['IAE [' + yu + ' s]', (m) => m.load && m.load.iae, 'ld_iae'],
      ['max |u| [' + uu + ']', (m) => m.load && m.load.max_abs_u, 'ld_umax'],
    ];
    let h = '<tr><th></th><th>this design</th><th>as opened</th><th>' + (cols[2] ? '1DOF baseline' : '') + '</th></tr>';
    for (const [name, get, key] of rows) {
      if (!get) { h += '<tr class="group"><td colspan="4">' + esc(name) + '</td></tr>'; continue; }
      h += '<tr data-key="' + key + '"><td>' + esc(name) + '</td>' +
           cols.map((m) => (m ? cell(get(m)) : '<td></td>')).join('') + '</tr>';
    }
    setInner('metrics', h);
  }

  function renderWarnings() {
    const list = [].concat(st.last.design.warnings || [], st.last.notes || []);
    setInner('warnings', list.length ? list.map((w) => '<li>' + esc(w) + '</li>').join('') : '<li>none</li>');
  }

  function render() {
    const d = st.last;
    $('plant').textContent = 'plant: ' + d.plant + '    design: ' + d.label;
    $('method').value = st.good.design.method;
    const m = st.session.methods.find((x) => x.name === st.good.design.method);
    $('method-summary').textContent = m ? m.summary : '';
    if (st.knobsMethod !== st.good.design.method) buildKnobs(); else syncKnobs();
    renderVerdict();
    renderMetrics();
    renderWarnings();
    renderLegend();
    renderPlots();
  }

  // ---- plots ------------------------------------------------------------------------------
  const W = 440, H = 270, M = {l: 60, r: 12, t: 22, b: 40};

  function niceStep(span, n) {
    const raw = span / n, p = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
  }

  function tickLabel(v) {
    if (Math.abs(v) < 1e-12) return '0';
    const a = Math.abs(v);
    if (a >= 1e4 || a < 1e-3) return v.toExponential(0).replace('e+', 'e');
    return String(Number(v.toPrecision(6)));
  }

  function finiteRange(arrs) {
    let lo = Infinity, hi = -Infinity;
    for (const a of arrs) for (const v of a || []) if (isNum(v)) lo = Math.min(lo, v), hi = Math.max(hi, v);
    return lo <= hi ? [lo, hi] : null;
  }

  // The y range: the design's curves always, ghosts unless they would dwarf it (a diverging
  // baseline is drawn clipped at the edge instead of flattening everything else).
  function yRange(series) {
    const main = finiteRange(series.filter((s) => s.main).map((s) => s.y));
    let r = main;
    for (const s of series) {
      if (s.main) continue;
      const g = finiteRange([s.y]);
      if (!g) continue;
      if (!r) { r = g; continue; }
      const span = Math.max(main ? main[1] - main[0] : 0, 1e-12);
      if (main && (g[1] - g[0]) > 20 * span) continue;
      r = [Math.min(r[0], g[0]), Math.max(r[1], g[1])];
    }
    if (!r) return [-1, 1];
    if (r[1] - r[0] < 1e-12 * Math.max(1, Math.abs(r[0]))) {
      const d = Math.max(Math.abs(r[0]) * 0.1, 1e-9);
      return [r[0] - d, r[1] + d];
    }
    const pad = 0.06 * (r[1] - r[0]);
    return [r[0] - pad, r[1] + pad];
  }

  // A plot is drawn once and then updated: the frame (grid, ticks, labels) is rebuilt only when
  // its ranges or texts change, and each series is one <path> whose `d` is set; a slider move
  // rewrites a few attributes instead of parsing new SVG.
  function drawPlot(fig, cfg) {
    const pw = W - M.l - M.r, ph = H - M.t - M.b;
    const xs = cfg.series.map((s) => s.x);
    let [x0, x1] = cfg.xrange || finiteRange(xs) || [0, 1];
    if (cfg.xlog) x0 = Math.log10(x0), x1 = Math.log10(x1);
    if (x1 <= x0) x1 = x0 + 1;
    let [y0, y1] = cfg.yrange || sticky(fig, yRange(cfg.series));
    const X = (v) => M.l + ((cfg.xlog ? Math.log10(v) : v) - x0) / (x1 - x0) * pw;
    const Y = (v) => M.t + (1 - (v - y0) / (y1 - y0)) * ph;
    const clampPx = (p, lo, hi) => Math.min(hi + 10 * (hi - lo), Math.max(lo - 10 * (hi - lo), p));
    const frameKey = [x0, x1, y0, y1, cfg.xlog, cfg.title, cfg.xlabel, cfg.ylabel].join('|');
    if (fig.frameKey !== frameKey) {
      fig.frameKey = frameKey;
      let g = '';
      const xt = [];
      if (cfg.xlog) for (let k = Math.ceil(x0); k <= Math.floor(x1); ++k) xt.push(Math.pow(10, k));
      else { const s = niceStep(x1 - x0, 6); for (let v = Math.ceil(x0 / s) * s; v <= x1 + 1e-9 * s; v += s) xt.push(v); }
      const ys = niceStep(y1 - y0, 5), yt = [];
      for (let v = Math.ceil(y0 / ys) * ys; v <= y1 + 1e-9 * ys; v += ys) yt.push(v);
      for (const v of xt) {
        const px = X(v).toFixed(1);
        g += '<line class="grid" x1="' + px + '" x2="' + px + '" y1="' + M.t + '" y2="' + (M.t + ph) + '"/>';
        g += '<text x="' + px + '" y="' + (M.t + ph + 14) + '" text-anchor="middle">' + esc(tickLabel(v)) + '</text>';
      }
      for (const v of yt) {
        const py = Y(v).toFixed(1);
        g += '<line class="grid" x1="' + M.l + '" x2="' + (M.l + pw) + '" y1="' + py + '" y2="' + py + '"/>';
        g += '<text x="' + (M.l - 4) + '" y="' + (Number(py) + 4) + '" text-anchor="end">' + esc(tickLabel(v)) + '</text>';
      }
      g += '<rect class="axis" x="' + M.l + '" y="' + M.t + '" width="' + pw + '" height="' + ph + '"/>';
      g += '<text class="title" x="' + M.l + '" y="14">' + esc(cfg.title) + '</text>';
      g += '<text class="xlabel" x="' + (M.l + pw / 2) + '" y="' + (H - 6) + '" text-anchor="middle">' + esc(cfg.xlabel) + '</text>';
      g += '<text class="ylabel" transform="translate(13 ' + (M.t + ph / 2) + ') rotate(-90)" text-anchor="middle">' + esc(cfg.ylabel) + '</text>';
      fig.frame.innerHTML = g;
    }
    let circles = '';
    for (const c of cfg.circles || []) {
      const cx = X(c.x), cy = Y(c.y), r = Math.abs(X(c.x + c.r) - cx);
      if (isNum(cx) && isNum(r)) circles += '<circle class="' + c.cls + '" cx="' + cx.toFixed(1) + '" cy="' + cy.toFixed(1) + '" r="' + r.toFixed(1) + '"/>';
    }
    setHtml(fig, 'circles', circles);
    const names = new Set();
    let order = [];
    for (const s of cfg.series) {
      if (!s.x || !s.y) continue;
      let d = '', pen = false;
      for (let i = 0; i < s.x.length; ++i) {
        const xv = s.x[i], yv = s.y[i];
        if (!isNum(xv) || !isNum(yv) || (cfg.xlog && xv <= 0)) { pen = false; continue; }
        const px = clampPx(X(xv), M.l, M.l + pw), py = clampPx(Y(yv), M.t, M.t + ph);
        d += (pen ? 'L' : 'M') + px.toFixed(1) + ' ' + py.toFixed(1);
        pen = true;
      }
      if (!d) continue;
      let p = fig.paths.get(s.name);
      if (!p) {
        p = document.createElementNS(SVG_NS, 'path');
        p.setAttribute('data-series', s.name);
        fig.paths.set(s.name, p);
      }
      const cls = 'series ' + s.cls;
      if (p.getAttribute('class') !== cls) p.setAttribute('class', cls);
      if (p.getAttribute('d') !== d) p.setAttribute('d', d);
      names.add(s.name);
      order.push(p);
    }
    for (const [name, p] of fig.paths) if (!names.has(name)) p.remove(), fig.paths.delete(name);
    // z-order as listed (the design on top); moved only when it differs
    const now = [...fig.lines.children];
    if (now.length !== order.length || order.some((p, i) => now[i] !== p)) order.forEach((p) => fig.lines.appendChild(p));
    let marks = '';
    for (const p of cfg.marks || []) {
      const px = X(p.x), py = Y(p.y);
      marks += '<path class="critical" d="M' + (px - 4) + ' ' + py + 'L' + (px + 4) + ' ' + py + 'M' + px + ' ' + (py - 4) + 'L' + px + ' ' + (py + 4) + '"/>';
    }
    setHtml(fig, 'marks', marks);
    let notes = '', ny = M.t + 14;
    for (const n of cfg.notes || []) {
      notes += '<text class="note" x="' + (M.l + 6) + '" y="' + ny + '">' + esc(n) + '</text>';
      ny += 14;
    }
    setHtml(fig, 'notes', notes);
  }

  // The y axis stays while the curves fit in it and fill at least 60 % of it: a slider move
  // then redraws the curves only, not the grid and ticks (and the eye keeps its reference).
  function sticky(fig, r) {
    const k = fig.yKept;
    if (k && r[0] >= k[0] && r[1] <= k[1] && r[1] - r[0] >= 0.6 * (k[1] - k[0])) return k;
    fig.yKept = r;
    return r;
  }

  function setHtml(fig, part, html) {
    if (fig.html[part] !== html) fig.html[part] = html, fig[part].innerHTML = html;
  }

  const SVG_NS = 'http://www.w3.org/2000/svg';
  const figures = new Map();

  function figure(id) {
    let fig = figures.get(id);
    if (fig) return fig;
    const f = document.createElement('figure');
    f.id = id;
    const svg = document.createElementNS(SVG_NS, 'svg');
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    svg.setAttribute('role', 'img');
    const pw = W - M.l - M.r, ph = H - M.t - M.b, clip = 'clip-' + id;
    svg.innerHTML = '<g class="frame"></g><clipPath id="' + clip + '"><rect x="' + M.l + '" y="' + M.t +
      '" width="' + pw + '" height="' + ph + '"/></clipPath><g clip-path="url(#' + clip + ')">' +
      '<g class="circles"></g><g class="lines"></g><g class="marks"></g></g><g class="notes"></g>';
    f.appendChild(svg);
    $('plots').appendChild(f);
    const q = (c) => svg.querySelector('g.' + c);
    fig = {id, svg, frame: q('frame'), circles: q('circles'), lines: q('lines'), marks: q('marks'),
           notes: q('notes'), paths: new Map(), frameKey: null, html: {}};
    figures.set(id, fig);
    return fig;
  }

  function renderLegend() {
    const b = st.last.baseline;
    setInner('legend', '<span><i></i>this design: ' + esc(st.last.label) + '</span>' +
      '<span><i class="opened"></i>as opened: ' + esc(st.initial.label) + '</span>' +
      (b ? '<span><i class="baseline"></i>' + esc(b.label) + '</span>' : '') +
      '<span><i class="ref"></i>reference r</span>');
  }

  function renderPlots() {
    const U = st.last.units || {};
    const yl = 'y [' + (U.y || 'plant output units') + ']', ul = 'u [' + (U.u || 'plant input units') + ']';
    const now = st.last.curves, open = st.initial.curves, base = st.last.baseline && st.last.baseline.curves;
    const step = (kind, sig, title, ylabel, withRef) => {
      const s = [], notes = [];
      if (withRef && now[kind].r) s.push({name: 'r', cls: 'ref', x: now[kind].t, y: now[kind].r});
      const add = (c, name, cls, main) => {
        if (!c) return;
        if (c[kind].error) notes.push(name + ': ' + c[kind].error);
        else s.push({name, cls, main, x: c[kind].t, y: c[kind][sig]});
      };
      add(open, 'opened', 'opened', false);
      add(base, 'baseline', 'baseline', false);
      add(now, 'design', 'design', true);
      drawPlot(figure('plot-' + kind + '-' + sig), {title, xlabel: 'time [s]', ylabel, series: s, notes,
                                                     xrange: [0, finiteRange([now[kind].t, open[kind].t]) ? finiteRange([now[kind].t, open[kind].t])[1] : 1]});
    };
    step('setpoint', 'y', 'Setpoint step: output', yl, true);
    step('setpoint', 'u', 'Setpoint step: control', ul, false);
    step('load', 'y', 'Load step at the plant input: output', yl, false);
    step('load', 'u', 'Load step at the plant input: control', ul, false);
    const freq = (sig, title, ylabel, sig2) => {
      const s = [];
      const add = (c, name, cls, main, k) => c && s.push({name, cls, main, x: c.frequency.w, y: c.frequency[k]});
      add(open, 'opened', 'opened', false, sig);
      if (sig2) add(open, 'opened ' + sig2, 'opened2', false, sig2);
      add(base, 'baseline', 'baseline', false, sig);
      if (sig2) add(base, 'baseline ' + sig2, 'baseline2', false, sig2);
      add(now, 'design', 'design', true, sig);
      if (sig2) add(now, 'design ' + sig2, 'design2', true, sig2);
      drawPlot(figure('plot-' + sig + (sig2 ? '-' + sig2 : '')), {title, xlabel: 'frequency [rad/s]', ylabel, xlog: true, series: s});
    };
    freq('L_db', 'Loop L = P Cy: magnitude', '|L| [dB]');
    freq('L_deg', 'Loop L = P Cy: phase', 'phase of L [deg]');
    freq('S_db', '|S| (solid) and |T| (purple)', 'magnitude [dB]', 'T_db');
    renderNyquist(now, open, base);
  }

  function renderNyquist(now, open, base) {
    const v = st.last.design.verdict || {}, v0 = st.initial.design.verdict || {};
    const s = [], circles = [], notes = [];
    const add = (c, name, cls, main) => c && s.push({name, cls, main, x: c.nyquist.re, y: c.nyquist.im});
    add(open, 'opened', 'opened', false);
    add(base, 'baseline', 'baseline', false);
    add(now, 'design', 'design', true);
    if (isNum(v0.Ms)) circles.push({x: -1, y: 0, r: 1 / v0.Ms, cls: 'ms-opened'});
    if (isNum(v.Ms)) circles.push({x: -1, y: 0, r: 1 / v.Ms, cls: 'ms'});
    else notes.push('unstable: no Ms circle');
    // the window: -1, 0, the circle and the design's curve where |L| <= 2.5, equal aspect
    let x0 = -1.6, x1 = 0.2, y0 = -1.2, y1 = 0.6;
    const re = now.nyquist.re, im = now.nyquist.im;
    for (let i = 0; i < re.length; ++i) {
      if (!isNum(re[i]) || !isNum(im[i]) || Math.hypot(re[i], im[i]) > 2.5) continue;
      x0 = Math.min(x0, re[i]), x1 = Math.max(x1, re[i]), y0 = Math.min(y0, im[i]), y1 = Math.max(y1, im[i]);
    }
    const pw = W - M.l - M.r, ph = H - M.t - M.b;
    let sx = (x1 - x0) * 1.1, sy = (y1 - y0) * 1.1;
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    if (sx / pw > sy / ph) sy = sx * ph / pw; else sx = sy * pw / ph;
    drawPlot(figure('plot-nyquist'), {
      title: 'Nyquist of L with the Ms circle (|1 + L| = 1/Ms)', xlabel: 'Re L [-]', ylabel: 'Im L [-]',
      xrange: [cx - sx / 2, cx + sx / 2], yrange: [cy - sy / 2, cy + sy / 2], series: s, circles, notes,
      marks: [{x: -1, y: 0}],
    });
  }

  // ---- start ------------------------------------------------------------------------------
  async function start() {
    const res = await fetch('/api/session');
    const session = await res.json();
    st.session = session;
    st.initial = session.initial;
    st.last = session.initial;
    st.good = clone(session.spec);
    st.spec = clone(session.spec);
    $('spec-path').textContent = session.spec_path;
    document.title = 'twodof tune: ' + session.spec_path;
    const sel = $('method');
    for (const m of session.methods) sel.appendChild(new Option(m.name, m.name));
    sel.addEventListener('change', switchMethod);
    $('save-spec').addEventListener('click', saveSpec);
    $('export-c').addEventListener('click', exportC);
    render();
    await painted();
    // The opened SPEC once more, answered from the server's kept answers and drawn as any
    // answer (nothing changes on the page): the first slider move then finds the request
    // path, the parsing and the drawing code warm instead of paying for them itself.
    const {ok, data} = await postJson('/api/design', st.spec);
    if (ok && st.last === session.initial && !st.pending && !st.inFlight) {
      st.last = data;
      render();
      await painted();
    }
  }

  // For people who script the page, and for the browser test (tests/serve/browser/).
  window.twodofTune = {
    state: st,
    ready: null,
    idle: () => (st.inFlight || st.pending || st.drawing ? new Promise((r) => st.idleWaiters.push(r)) : Promise.resolve()),
    fmt,
  };
  window.twodofTune.ready = new Promise((resolve, reject) => {
    const go = () => start().then(resolve, (e) => { $('status').textContent = 'cannot start: ' + e.message; reject(e); });
    if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', go); else go();
  });
})();
