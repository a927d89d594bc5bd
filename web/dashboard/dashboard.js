// sampleline live dashboard: follows the dashboard server's event stream (/events).
//
// The server sends, as server-sent events, JSON objects with a "type":
//   snapshot       the whole current run (late joiners, resyncs, a new run): replaces all
//   heartbeat      when nothing else came for ~1 s: age of the twin's last message, counters
//   primary_cut, vezin_phase, vezin_cut, increment, cycle, station_state, pile_profile,
//   alarm, status  one per LCM message, fields as in messaging/types/*.lcm
// Every event is folded into one state object (applyEvent); drawing happens on a timer,
// so a burst of messages costs one redraw.
'use strict';

(() => {
  const STALE_AFTER_S = 3;        // "no data for N s" once the twin is silent this long
  const STREAM_SILENT_S = 5;      // no event at all (not even a heartbeat): reconnect
  // Simulated seconds shown on the cut timeline: 300 s, or 1.2 cycles once a cycle summary
  // tells how long a cycle lasts (primary cut to vezin park), within 60 s .. 2 h.
  const TIMELINE_DEFAULT_S = 300;
  const ROTOR_WINDOW_S = 60;      // simulated seconds of rotor speed history
  const MAX_INCREMENT_ROWS = 1000;
  const MAX_ALARMS = 200;
  const RENDER_PERIOD_MS = 250;
  const RATE_WINDOW_MS = 5000;

  const $ = (id) => document.getElementById(id);

  // ---------- state ----------
  function emptyRun() {
    return {
      run: 0,
      messages: 0,
      simTimeS: null,
      status: null,
      timeline: [],          // {lane, t0, t1, cycle, index}
      stations: new Map(),   // station -> last station_state
      rotorHistory: [],      // {t, speed}
      piles: new Map(),      // belt -> last pile_profile
      vezinCuts: new Map(),  // "cycle:index" -> vezin_cut
      increments: new Map(), // "cycle:index" -> increment
      cycles: new Map(),     // cycle -> cycle summary
      cycleChecks: new Map(), // "replicate:cycle" -> that cycle summary's checks (counted once)
      alarms: [],
      alarmsTotal: 0,
      currentCycle: -1,
      nClasses: 0,
      classSizesMm: [],      // from the twin status: class labels ("2.5 mm")
      belts: [],             // from the twin status: [{name, length_m}] in flow order
      rate: [],              // {wallMs, simS} of live status events: the stream's own speed
    };
  }
  let S = emptyRun();
  const conn = {
    state: 'connecting',
    source: null,             // the server's view of its input (url, counters, ended)
    client: null,             // this page's drop/coalesce counters
    clients: 0,
    lastEventWallMs: 0,       // any event from the server
    lastDataWallMs: null,     // the twin's last message, as the server saw it
    connectedWallMs: 0,
    reconnects: 0,
    snapshots: 0,
  };
  let dirty = { all: true };
  let es = null;

  const LANES = ['primary cut', 'vezin start', 'increment', 'vezin stop', 'vezin park'];
  const PHASE_LANE = { start: 'vezin start', stop: 'vezin stop', park: 'vezin park' };
  const LANE_COLOR = {
    'primary cut': '#2563eb', 'vezin start': '#16a34a', increment: '#9333ea',
    'vezin stop': '#ea580c', 'vezin park': '#6b7280',
  };
  const CLASS_COLORS = ['#2563eb', '#16a34a', '#ea580c', '#9333ea', '#0891b2', '#ca8a04',
    '#db2777', '#4b5563', '#65a30d', '#7c3aed'];

  function advanceTime(tS) {
    if (typeof tS === 'number' && (S.simTimeS === null || tS > S.simTimeS)) S.simTimeS = tS;
  }
  function noteCycle(cycle) {
    if (typeof cycle === 'number' && cycle > S.currentCycle) {
      S.currentCycle = cycle;
      dirty.increments = true;
    }
  }
  function pushTimeline(entry) {
    S.timeline.push(entry);
    if (S.timeline.length > 2000) S.timeline.splice(0, S.timeline.length - 2000);
  }

  function applyEvent(ev, live = true) {
    S.messages += 1;
    advanceTime(ev.t_s);
    switch (ev.type) {
      case 'status':
        S.status = ev;
        if ((ev.class_size_mm || []).length) S.classSizesMm = ev.class_size_mm;
        if ((ev.belts || []).length) S.belts = ev.belts;
        if (live) {
          // The speed the page receives the run at: in a replay it is the replay's, not the
          // real-time factor the twin recorded.
          const now = Date.now();
          S.rate.push({ wallMs: now, simS: ev.t_s, twinWallUs: ev.wall_utime });
          while (S.rate.length > 2 && now - S.rate[0].wallMs > RATE_WINDOW_MS) S.rate.shift();
        }
        dirty.header = dirty.piles = dirty.increments = dirty.cycles = true;
        break;
      case 'primary_cut':
        noteCycle(ev.cycle);
        pushTimeline({ lane: 'primary cut', t0: ev.enter_s, t1: ev.leave_s, cycle: ev.cycle,
          start: ev.start_s, end: ev.end_s });
        advanceTime(ev.end_s);
        break;
      case 'vezin_phase':
        noteCycle(ev.cycle);
        pushTimeline({ lane: PHASE_LANE[ev.phase_name] || 'vezin ' + ev.phase_name,
          t0: ev.t_s, t1: ev.t_s, cycle: ev.cycle });
        break;
      case 'vezin_cut':
        noteCycle(ev.cycle);
        S.vezinCuts.set(ev.cycle + ':' + ev.index, ev);
        pushTimeline({ lane: 'increment', t0: ev.enter_s, t1: ev.leave_s, cycle: ev.cycle,
          index: ev.index });
        break;
      case 'increment':
        noteCycle(ev.cycle);
        S.increments.set(ev.cycle + ':' + ev.index, ev);
        S.nClasses = Math.max(S.nClasses, (ev.extraction_pct || []).length);
        dirty.increments = true;
        break;
      case 'cycle':
        S.cycles.set(ev.cycle, ev);
        S.cycleChecks.set((S.status ? S.status.replicate : 0) + ':' + ev.cycle, { checks: ev.checks || [] });
        S.nClasses = Math.max(S.nClasses, (ev.extraction_pct || []).length);
        dirty.cycles = true;
        break;
      case 'station_state':
        S.stations.set(ev.station, ev);
        if (ev.station === 'vezin') {
          const h = S.rotorHistory;
          if (h.length && ev.t_s < h[h.length - 1].t) h.length = 0;
          h.push({ t: ev.t_s, speed: ev.speed });
          const from = ev.t_s - ROTOR_WINDOW_S;
          let drop = 0;
          while (drop < h.length && h[drop].t < from) drop += 1;
          if (drop) h.splice(0, drop);
          if (h.length > 3000) h.splice(0, h.length - 3000);
        }
        dirty.stations = true;
        break;
      case 'pile_profile':
        S.piles.set(ev.belt, ev);
        dirty.piles = true;
        break;
      case 'alarm':
        S.alarms.push(ev);
        S.alarmsTotal += 1;
        if (S.alarms.length > MAX_ALARMS) S.alarms.splice(0, S.alarms.length - MAX_ALARMS);
        dirty.alarms = dirty.header = true;
        break;
      default:
        return;  // unknown types from a newer server: ignore
    }
    conn.lastDataWallMs = Date.now();
    dirty.header = true;
  }

  function applySnapshot(snap) {
    const newRun = snap.run !== S.run;
    S = emptyRun();
    S.run = snap.run;
    for (const ev of snap.events || []) applyEvent(ev, false);
    applyServerInfo(snap);
    conn.snapshots += 1;
    if (newRun && snap.run > 1) flash('New run #' + snap.run + ' (the twin restarted)');
    dirty = { all: true };
  }

  function applyServerInfo(msg) {
    if (msg.source) conn.source = msg.source;
    if (msg.client) conn.client = msg.client;
    if (typeof msg.clients === 'number') conn.clients = msg.clients;
    if (msg.last_message_age_s === null || msg.last_message_age_s === undefined) {
      if (msg.run === 0) conn.lastDataWallMs = null;
    } else {
      conn.lastDataWallMs = Date.now() - msg.last_message_age_s * 1000;
    }
    dirty.header = true;
  }

  function handle(msg) {
    conn.lastEventWallMs = Date.now();
    if (msg.type === 'snapshot') {
      applySnapshot(msg);
    } else if (msg.type === 'heartbeat') {
      if (msg.run !== S.run && msg.run > S.run) {
        // A run we have no snapshot of: the server sends one right after; nothing to do.
      }
      applyServerInfo(msg);
    } else {
      applyEvent(msg);
    }
  }

  // ---------- connection ----------
  function connect() {
    if (es) es.close();
    conn.state = 'connecting';
    dirty.header = true;
    es = new EventSource('events');
    es.onopen = () => {
      conn.connectedWallMs = Date.now();
      conn.lastEventWallMs = Date.now();
      conn.state = 'open';
      dirty.header = true;
    };
    es.onmessage = (e) => {
      let msg;
      try { msg = JSON.parse(e.data); } catch (err) { return; }
      handle(msg);
    };
    es.onerror = () => {
      conn.state = 'reconnecting';
      dirty.header = true;
      // EventSource retries by itself after a network error; it gives up (CLOSED) on an
      // HTTP error (e.g. 503, too many browsers): then we retry ourselves.
      if (es.readyState === EventSource.CLOSED) {
        conn.reconnects += 1;
        setTimeout(connect, 2000);
      }
    };
  }
  // The stream can also stall without an error (a proxy, a frozen server): the server
  // sends a heartbeat every second, so silence means reconnect.
  setInterval(() => {
    if (conn.state === 'open' && Date.now() - conn.lastEventWallMs > STREAM_SILENT_S * 1000) {
      conn.reconnects += 1;
      connect();
    }
  }, 1000);

  // ---------- formatting ----------
  // Rounded to `digits`; a whole number is shown as one ("3", not "3.0000").
  function fmt(x, digits) {
    if (x === null || x === undefined || Number.isNaN(x)) return '—';
    const v = Number(x);
    return Number.isInteger(v) ? String(v) : v.toFixed(digits);
  }
  // Cycles, increments and replicates are 0-based on the wire, counted from 1 for people.
  const human = (i) => (typeof i === 'number' && i >= 0 ? String(i + 1) : '—');
  // A class's nominal size as the shortest decimal and " mm" ("2.5 mm", "13.3 mm"):
  // 12 significant digits hide the binary noise of diameter_m * 1e3.
  function classLabel(c) {
    const mm = S.classSizesMm[c];
    return typeof mm === 'number' ? String(Number(mm.toPrecision(12))) + ' mm' : 'class ' + (c + 1);
  }
  // A replay: read from a file, or the status' own wall clock (the recording's) runs at
  // another pace than ours (a replay at the recorded pace is the live run again).
  function isReplay(st) {
    if (conn.source && String(conn.source.url || '').startsWith('file://')) return true;
    const r = S.rate;
    if (r.length >= 2 && st) {
      const ours = r[r.length - 1].wallMs - r[0].wallMs;
      const theirs = (r[r.length - 1].twinWallUs - r[0].twinWallUs) / 1000;
      if (ours >= 1000 && (theirs < 0.8 * ours || theirs > 1.25 * ours)) return true;
    }
    return false;
  }
  function streamSpeed() {
    const r = S.rate;
    if (r.length < 2) return null;
    const dtS = (r[r.length - 1].wallMs - r[0].wallMs) / 1000;
    return dtS >= 1 ? (r[r.length - 1].simS - r[0].simS) / dtS : null;
  }
  function fmtSimTime(s) {
    if (s === null || s === undefined) return '—';
    const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = s % 60;
    const hhmm = (h ? h + ':' + String(m).padStart(2, '0') : String(m)) + ':';
    return hhmm + sec.toFixed(1).padStart(4, '0') + ' (' + s.toFixed(1) + ' s)';
  }
  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    if (attrs) for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function flash(text) {
    flashText = text;
    flashUntil = Date.now() + 5000;
    dirty.header = true;
  }
  let flashText = '', flashUntil = 0;

  // ---------- header, banner, counters ----------
  function renderHeader() {
    const st = S.status;
    $('run-id').textContent = S.run ? '#' + S.run : '—';
    $('run-id').dataset.run = S.run;
    $('sim-time').textContent = fmtSimTime(S.simTimeS);
    $('sim-time').dataset.simTimeS = S.simTimeS === null ? '' : S.simTimeS;
    // The speed the run arrives at here; the twin's own figure only when it is live (a
    // replay's status messages carry the recorded one).
    const speed = streamSpeed();
    const replay = isReplay(st);
    $('rtf').dataset.speed = speed === null ? '' : String(speed);
    $('rtf').dataset.replay = replay ? 'yes' : 'no';
    $('rtf').textContent = !st ? '—' : (speed === null ? '—' : fmt(speed, 1) + '×') +
      (replay ? ' (replay)' : (st.target_realtime_factor ? ' (target ' + fmt(st.target_realtime_factor, 2) + '×)' : ' (fast)'));
    $('replicate').textContent = st && st.replicates ? human(st.replicate) + ' of ' + st.replicates :
      (st ? human(st.replicate) : '—');
    $('alarm-total').textContent = String(S.alarmsTotal);
    $('alarm-total').dataset.count = S.alarmsTotal;
    $('alarm-total').classList.toggle('some', S.alarmsTotal > 0);
    $('lag').textContent = st ? fmt(st.lag_s, 2) + ' s (max ' + fmt(st.max_lag_s, 2) + ')' : '—';
    $('twin-state').textContent = st ? st.state_name : '—';
    $('current-cycle').textContent = human(S.currentCycle);

    const now = Date.now();
    const dataAgeS = conn.lastDataWallMs === null ? null : (now - conn.lastDataWallMs) / 1000;
    const ended = (st && st.state_name === 'ended') || (conn.source && conn.source.ended);
    let state, label, banner = null, kind = 'warn';
    if (conn.state === 'connecting' || conn.state === 'reconnecting') {
      state = 'reconnecting';
      label = conn.state === 'connecting' ? 'connecting…' : 'reconnecting…';
      banner = 'Dashboard server unreachable — reconnecting' +
        (conn.lastEventWallMs ? ' (no contact for ' + Math.round((now - conn.lastEventWallMs) / 1000) + ' s)' : '');
      kind = 'error';
    } else if (dataAgeS === null) {
      state = 'waiting';
      label = 'waiting for data';
      const waitS = Math.round((now - conn.connectedWallMs) / 1000);
      banner = 'No data for ' + waitS + ' s: waiting for the twin on ' +
        (conn.source ? conn.source.url + ' (channels ' + conn.source.prefix + '*)' : 'LCM') + '.';
    } else if (ended && dataAgeS > STALE_AFTER_S) {
      state = 'ended';
      label = 'run ended';
      kind = 'info';
      banner = (conn.source && conn.source.ended ? 'Recorded log finished' : 'Run ended') +
        ' at t = ' + fmt(S.simTimeS, 1) + ' s. The page follows the next run when the twin starts again.';
    } else if (dataAgeS > STALE_AFTER_S) {
      state = 'stale';
      label = 'no data ' + Math.round(dataAgeS) + ' s';
      banner = 'No data for ' + Math.round(dataAgeS) + ' s: the twin is silent (stopped, paused or ' +
        'unreachable). Last message at t = ' + fmt(S.simTimeS, 1) + ' s.';
    } else {
      state = 'live';
      label = 'live';
    }
    if (!banner && now < flashUntil) { banner = flashText; kind = 'info'; }
    const c = $('conn');
    c.dataset.state = state;
    c.textContent = label;
    const b = $('banner');
    if (banner) {
      b.hidden = false;
      b.textContent = banner;
      b.dataset.kind = kind;
      b.dataset.state = state;
    } else {
      b.hidden = true;
      b.textContent = '';
      b.dataset.state = state;
    }

    const src = conn.source || {};
    const cl = conn.client || {};
    $('counters').textContent = 'events on this page ' + S.messages +
      ' · received ' + (src.received ?? '—') + ', rejected ' + (src.rejected ?? '—') +
      ', lost in transit ' + (src.seq_missing ?? '—') +
      ' · this page: dropped ' + (cl.dropped ?? 0) + ', coalesced ' + (cl.coalesced ?? 0) +
      ', resyncs ' + (cl.resyncs ?? 0) + ', reconnects ' + conn.reconnects +
      ' · browsers ' + (conn.clients || '—') + ' · source ' + (src.url || '—');
  }
  setInterval(() => { dirty.header = true; }, 1000);  // ages tick even without events

  // ---------- timeline ----------
  function renderTimeline() {
    const canvas = $('timeline');
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr)) canvas.width = Math.round(w * dpr);
    if (canvas.height !== Math.round(h * dpr)) canvas.height = Math.round(h * dpr);
    const g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    const left = 92, right = 10, top = 8, bottom = 22;
    const now = S.simTimeS === null ? 0 : S.simTimeS;
    const windowS = timelineWindowS();
    const t1 = Math.max(now, windowS), t0 = t1 - windowS;
    $('timeline-window').textContent = 'last ' + Math.round(windowS) + ' s of simulated time';
    const x = (t) => left + (t - t0) / (t1 - t0) * (w - left - right);
    const laneH = (h - top - bottom) / LANES.length;
    g.font = '11px system-ui, sans-serif';
    g.textBaseline = 'middle';
    LANES.forEach((lane, i) => {
      const y = top + laneH * (i + 0.5);
      g.fillStyle = '#6b7280';
      g.fillText(lane, 4, y);
      g.strokeStyle = '#eef0f3';
      g.beginPath(); g.moveTo(left, y); g.lineTo(w - right, y); g.stroke();
    });
    // Time axis: about a dozen ticks at a round step.
    const step = [1, 2, 5, 10, 20, 30, 60, 120, 300, 600, 1200].find((st) => windowS / st <= 14) || 1800;
    g.fillStyle = '#6b7280';
    g.strokeStyle = '#e3e5ea';
    for (let t = Math.ceil(t0 / step) * step; t <= t1; t += step) {
      const xx = x(t);
      g.beginPath(); g.moveTo(xx, top); g.lineTo(xx, h - bottom); g.stroke();
      g.fillText(t.toFixed(0) + ' s', xx - 10, h - bottom / 2);
    }
    for (const e of S.timeline) {
      if (e.t1 < t0 || e.t0 > t1) continue;
      const i = LANES.indexOf(e.lane);
      if (i < 0) continue;
      const y = top + laneH * (i + 0.5);
      g.fillStyle = LANE_COLOR[e.lane];
      const xa = x(e.t0), xb = Math.max(x(e.t1), xa + 3);
      g.fillRect(xa, y - laneH * 0.3, xb - xa, laneH * 0.6);
      if (e.lane === 'primary cut' || e.lane === 'vezin start') {
        g.fillStyle = '#1d2330';
        g.fillText('cycle ' + human(e.cycle), xb + 3, y);
      }
    }
    // "Now" marker.
    g.strokeStyle = '#b3261e';
    g.beginPath(); g.moveTo(x(now), top); g.lineTo(x(now), h - bottom); g.stroke();
  }

  function timelineWindowS() {
    let span = 0;
    for (const cy of S.cycles.values()) span = Math.max(span, cy.vezin_park_s - cy.primary_cut_s);
    if (!(span > 0)) return TIMELINE_DEFAULT_S;
    return Math.min(7200, Math.max(60, 1.2 * span));
  }

  // ---------- rotor ----------
  function renderRotor() {
    const v = S.stations.get('vezin');
    const canvas = $('rotor-dial');
    const g = canvas.getContext('2d');
    const r = 62, cx = 75, cy = 75;
    g.clearRect(0, 0, 150, 150);
    g.strokeStyle = '#9ca3af'; g.lineWidth = 2;
    g.beginPath(); g.arc(cx, cy, r, 0, 2 * Math.PI); g.stroke();
    // Park flag at angle 0 (top).
    g.fillStyle = '#6b7280'; g.fillRect(cx - 2, cy - r - 6, 4, 10);
    if (v) {
      const a = v.position;  // rad, 0 at the top, clockwise
      g.strokeStyle = v.mode_name === 'fault' ? '#b3261e' : '#2563eb'; g.lineWidth = 5;
      g.beginPath(); g.moveTo(cx, cy); g.lineTo(cx + r * Math.sin(a), cy - r * Math.cos(a)); g.stroke();
      $('rotor-angle').textContent = fmt(a * 180 / Math.PI, 1) + '° (' + fmt(a, 3) + ' rad)';
      $('rotor-speed').textContent = fmt(v.speed, 3) + ' rad/s (' + fmt(v.speed * 60 / (2 * Math.PI), 1) + ' rpm)';
      $('rotor-mode').textContent = v.mode_name;
    }
    g.fillStyle = '#1d2330'; g.beginPath(); g.arc(cx, cy, 4, 0, 2 * Math.PI); g.fill();
    if (charts.rotor) {
      const h = S.rotorHistory;
      charts.rotor.data.datasets[0].data = h.map((p) => ({ x: p.t, y: p.speed }));
      const tEnd = S.simTimeS === null ? ROTOR_WINDOW_S : Math.max(S.simTimeS, ROTOR_WINDOW_S);
      charts.rotor.options.scales.x.min = tEnd - ROTOR_WINDOW_S;
      charts.rotor.options.scales.x.max = tEnd;
      charts.rotor.update('none');
    }
  }

  // ---------- stations and piles ----------
  function renderStations() {
    const body = $('stations').tBodies[0];
    body.textContent = '';
    for (const [name, st] of [...S.stations.entries()].sort()) {
      const rotor = name === 'vezin';
      const tr = el('tr', { 'data-station': name });
      tr.append(el('td', null, name),
        el('td', null, fmt(st.position, 3) + (rotor ? ' rad' : ' m')),
        el('td', null, fmt(st.speed, 3) + (rotor ? ' rad/s' : ' m/s')),
        el('td', null, st.mode_name));
      body.append(tr);
    }
  }
  // One chart per belt, each on its own length (0 to the head pulley): the belts of the
  // shipped plant are 0.6 m and 10.6 m long.
  function beltOrder() {
    const names = S.belts.map((b) => b.name);
    for (const belt of [...S.piles.keys()].sort()) if (!names.includes(belt)) names.push(belt);
    return names;
  }
  function renderPiles() {
    const box = $('piles');
    for (const belt of beltOrder()) {
      let panel = box.querySelector(`[data-belt="${CSS.escape(belt)}"]`);
      if (!panel) {
        panel = el('div', { class: 'pile', 'data-belt': belt });
        panel.append(el('div', { class: 'pile-label' }), el('div', { class: 'chart-box short' }));
        panel.lastChild.append(el('canvas'));
        box.append(panel);
      }
      const p = S.piles.get(belt);
      const geometry = S.belts.find((b) => b.name === belt);
      const total = p ? p.total_kg : 0;
      const empty = !p || !(total > 0);
      panel.dataset.totalKg = String(total);
      panel.dataset.empty = empty ? 'yes' : 'no';
      panel.dataset.lengthM = geometry ? String(geometry.length_m) : '';
      panel.firstChild.textContent = belt + (geometry ? ' (' + fmt(geometry.length_m, 2) + ' m)' : '') +
        ': ' + (empty ? 'empty' : fmt(total, 2) + ' kg');
      if (!charts.ready) continue;
      let chart = charts.piles.get(belt);
      if (!chart) {
        chart = new window.Chart(panel.querySelector('canvas'), {
          type: 'line',
          data: { datasets: [{ data: [], borderColor: CLASS_COLORS[charts.piles.size % CLASS_COLORS.length],
            backgroundColor: CLASS_COLORS[charts.piles.size % CLASS_COLORS.length] + '33',
            fill: true, pointRadius: 0, stepped: 'middle' }] },
          options: { maintainAspectRatio: false, parsing: false, plugins: { legend: { display: false } },
            scales: { x: { type: 'linear', min: 0, title: { display: true, text: 'position along ' + belt + ', m' } },
              y: { beginAtZero: true, title: { display: true, text: 'kg/m' } } } },
        });
        charts.piles.set(belt, chart);
      }
      if (geometry) chart.options.scales.x.max = geometry.length_m;
      const len = p && p.cell_length_m ? p.cell_length_m : 1;
      chart.data.datasets[0].data = empty ? [] : (p.cell_total_kg || []).map((kg, c) => {
        const start = p.first_cell_m + c * len;
        // The front cell may be partly over the head pulley: its mass is what is left on it.
        const on = geometry ? Math.max(Math.min(len, geometry.length_m - start), 1e-9) : len;
        return { x: start + on / 2, y: kg / on };
      });
      chart.update('none');
    }
  }

  // ---------- increments ----------
  function classHeaders(prefix) {
    const out = [];
    for (let c = 0; c < S.nClasses; c += 1) out.push(prefix ? prefix + ' ' + classLabel(c) : classLabel(c));
    return out;
  }
  function setHead(table, names) {
    const key = names.join('|');
    if (table.dataset.head === key) return;
    table.dataset.head = key;
    const tr = el('tr');
    for (const n of names) tr.append(el('th', null, n));
    table.tHead.textContent = '';
    table.tHead.append(tr);
  }
  function incrementRow(inc) {
    const cut = S.vezinCuts.get(inc.cycle + ':' + inc.index);
    const tr = el('tr', {
      'data-cycle': inc.cycle, 'data-index': inc.index,
      'data-sample-total-kg': String(inc.sample_total_kg),
      'data-extraction-pct': JSON.stringify(inc.extraction_pct),
      'data-has-extraction': String(inc.has_extraction),
    });
    tr.append(el('td', null, human(inc.cycle)), el('td', null, human(inc.index)),
      el('td', null, cut ? fmt(cut.enter_s, 3) : '—'), el('td', null, cut ? fmt(cut.leave_s, 3) : '—'),
      el('td', null, cut ? fmt(cut.speed_m_per_s, 3) : '—'),
      el('td', { class: 'sample-total-kg' }, fmt(inc.sample_total_kg, 6)));
    for (let c = 0; c < S.nClasses; c += 1) {
      tr.append(el('td', { class: 'extraction', 'data-class': c },
        fmt((inc.extraction_pct || [])[c], 3)));
    }
    if (inc.cycle === S.currentCycle) tr.className = 'current';
    return tr;
  }
  function renderIncrements() {
    const table = $('increments');
    setHead(table, ['cycle', '#', 'enter s', 'leave s', 'speed m/s', 'sample kg', ...classHeaders('extraction %')]);
    const all = [...S.increments.values()].sort((a, b) => a.cycle - b.cycle || a.index - b.index);
    const shown = all.slice(-MAX_INCREMENT_ROWS);
    const body = table.tBodies[0];
    const frag = document.createDocumentFragment();
    for (let i = shown.length - 1; i >= 0; i -= 1) frag.append(incrementRow(shown[i]));  // newest first
    body.textContent = '';
    body.append(frag);
    $('increment-count').textContent = all.length + ' this run' +
      (all.length > shown.length ? ' (newest ' + shown.length + ' shown)' : '');

    // The chart: the current cycle's increments, one bar group per increment.
    $('chart-cycle').textContent = human(S.currentCycle);
    if (!charts.extraction) return;
    const current = all.filter((inc) => inc.cycle === S.currentCycle);
    charts.extraction.data.labels = current.map((inc) => '#' + human(inc.index));
    charts.extraction.data.datasets = classHeaders('').map((label, c) => ({
      label,
      data: current.map((inc) => { const v = (inc.extraction_pct || [])[c]; return v === null ? null : v; }),
      backgroundColor: CLASS_COLORS[c % CLASS_COLORS.length],
    }));
    charts.extraction.update('none');
  }

  // ---------- cycles ----------
  function renderCycles() {
    const table = $('cycles');
    const head = ['cycle', 'primary cut s', 'vezin start s', 'stop s', 'park s', 'park °',
      'increments', 'lot kg', 'sample kg', ...classHeaders('extraction %')];
    setHead(table, head);
    const body = table.tBodies[0];
    const frag = document.createDocumentFragment();
    const cycles = [...S.cycles.values()].sort((a, b) => b.cycle - a.cycle);  // newest first
    for (const cy of cycles) {
      const verdicts = (cy.checks || []).map((c) => ({ rule: c.rule, verdict: c.verdict_name }));
      const lot = (cy.lot_kg || []).reduce((a, b) => a + b, 0);
      const tr = el('tr', {
        'data-cycle': cy.cycle, 'data-increments': cy.increments,
        'data-sample-total-kg': String(cy.sample_total_kg),
        'data-extraction-pct': JSON.stringify(cy.extraction_pct),
        'data-verdicts': JSON.stringify(verdicts),
      });
      tr.append(el('td', null, human(cy.cycle)), el('td', null, fmt(cy.primary_cut_s, 3)),
        el('td', null, fmt(cy.vezin_start_s, 3)), el('td', null, fmt(cy.vezin_stop_s, 3)),
        el('td', null, fmt(cy.vezin_park_s, 3)), el('td', null, fmt(cy.park_angle_rad * 180 / Math.PI, 1)),
        el('td', { class: 'increments' }, String(cy.increments)), el('td', null, fmt(lot, 3)),
        el('td', { class: 'sample-total-kg' }, fmt(cy.sample_total_kg, 6)));
      for (let c = 0; c < S.nClasses; c += 1) {
        tr.append(el('td', { class: 'extraction', 'data-class': c }, fmt((cy.extraction_pct || [])[c], 3)));
      }
      frag.append(tr);
      // The verdicts on a row of their own under the cycle: a dozen rules do not fit a cell.
      const vr = el('tr', { class: 'verdicts-row', 'data-verdicts-for': cy.cycle });
      const td = el('td', { class: 'text verdicts', colspan: head.length });
      for (const c of cy.checks || []) {
        const badge = el('span', { class: 'verdict ' + c.verdict_name, title: c.text, 'data-rule': c.rule },
          c.rule + ': ' + c.verdict_name);
        td.append(badge);
      }
      vr.append(td);
      frag.append(vr);
    }
    body.textContent = '';
    body.append(frag);
  }

  // ---------- check counts ----------
  // Counted as the twin counts them (check_counts.js, twin/check_rates.h).
  function renderCheckCounts() {
    const counter = window.samplelineCheckCounts;
    if (!counter) return;
    const { byRule, total } = counter.countChecks(S.cycleChecks.values());
    const body = $('check-counts').tBodies[0];
    body.textContent = '';
    for (const c of byRule) {
      const tr = el('tr', { 'data-rule': c.rule, 'data-counts': JSON.stringify(c) });
      tr.append(el('td', null, c.rule), el('td', { class: 'verdict ' + counter.worst(c) }, counter.worst(c)),
        el('td', null, String(c.passed)), el('td', null, String(c.warned)), el('td', null, String(c.failed)),
        el('td', null, String(c.checked)));
      body.append(tr);
    }
    $('check-total').textContent = total.checked ? counter.countsText(total) + ' (cycles received)' : '';
    $('check-total').dataset.counts = JSON.stringify(total);
  }

  // ---------- alarms ----------
  function renderAlarms() {
    const list = $('alarms');
    list.textContent = '';
    if (!S.alarms.length) list.append(el('li', { class: 'none' }, 'none'));
    for (let i = S.alarms.length - 1; i >= 0; i -= 1) {
      const a = S.alarms[i];
      const li = el('li', { 'data-rule': a.rule, 'data-severity': a.severity_name });
      li.append(el('span', { class: 'sev ' + a.severity_name }, a.severity_name), ' ',
        el('span', null, 't = ' + fmt(a.t_s, 3) + ' s · ' + a.rule + ' — ' + a.text));
      const figs = (a.figures || []).map((f) => f.name + ' = ' + fmt(f.value, 4)).join(', ');
      if (figs) li.append(el('span', { class: 'hint' }, ' (' + figs + ')'));
      list.append(li);
    }
    $('alarm-count').textContent = S.alarmsTotal ? S.alarmsTotal + ' this run' : '';
  }

  // ---------- charts ----------
  const charts = {};
  function makeCharts() {
    if (typeof window.Chart !== 'function') return;  // built without Chart.js: tables only
    const Chart = window.Chart;
    Chart.defaults.animation = false;
    Chart.defaults.font.size = 11;
    charts.rotor = new Chart($('rotor-speed-chart'), {
      type: 'line',
      data: { datasets: [{ label: 'rotor speed rad/s', data: [], borderColor: '#2563eb', pointRadius: 0, borderWidth: 1.5 }] },
      options: { maintainAspectRatio: false, parsing: false, plugins: { legend: { display: false } },
        scales: { x: { type: 'linear', title: { display: true, text: 'simulated s' } },
          y: { title: { display: true, text: 'rad/s' } } } },
    });
    charts.ready = true;
    charts.piles = new Map();  // belt -> chart, made as belts appear (renderPiles)
    charts.extraction = new Chart($('extraction-chart'), {
      type: 'bar',
      data: { labels: [], datasets: [] },
      options: { maintainAspectRatio: false,
        scales: { y: { beginAtZero: true, title: { display: true, text: 'extraction %' } },
          x: { title: { display: true, text: 'increment of the current cycle' } } } },
    });
  }

  function render() {
    const all = dirty.all;
    if (all || dirty.header) renderHeader();
    renderTimeline();  // scrolls with time: every tick
    if (all || dirty.stations) { renderStations(); renderRotor(); }
    if (all || dirty.piles) renderPiles();
    if (all || dirty.increments) renderIncrements();
    if (all || dirty.cycles) { renderCycles(); renderCheckCounts(); }
    if (all || dirty.alarms) renderAlarms();
    dirty = {};
  }

  // For tests and the console: the page's state.
  window.sampleline = { get state() { return S; }, conn, render };

  makeCharts();
  connect();
  render();
  setInterval(render, RENDER_PERIOD_MS);
})();
