// The replay page around its data: layout, legend and the script that draws it (one canvas for the map, three
// small ones for the plots). Self-contained: no external script, style sheet, font or image.
//
// Test hooks: the address may hold `#t=SECONDS&run=INDEX`; after every draw the page writes into
// <pre id="bgonav-check"> a JSON object with the run, the time, the map transform (scale, pad, bounds) and,
// for the UAV and every mover, the world position, the pixel it was drawn at, the colour read back from the
// canvas there and whether it is the colour it was drawn in. Script errors are written into <pre id="errors">
// and counted in body[data-errors]. window.bgonavReplay offers seek(t), selectRun(i), state() and check().
#include "bgonav/harness/ReplayHtml.h"

const char *const bgonav::harness::kReplayDataMarker = "/*BGONAV_REPLAY_DATA*/";

const char *const bgonav::harness::kReplayPageTemplate = R"PAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>bgonav replay</title>
<style>
body{margin:0;font:13px sans-serif;color:#222}
#map{position:absolute;left:0;top:0}
#side{position:absolute;top:4px;width:330px}
#side h1{font-size:15px;margin:2px 0 6px}
select{width:320px}
option.failed{color:#cb181d}
#status.failed{color:#cb181d;font-weight:bold}
#legend span.sw{display:inline-block;width:14px;height:10px;margin-right:5px;vertical-align:middle}
#legend div{margin:1px 0}
canvas.plot{display:block;margin:3px 0;border:1px solid #ddd}
#errors{color:#cb181d;white-space:pre-wrap}
#bgonav-check{display:none}
input[type=range]{width:320px}
</style></head>
<body data-errors="0" data-ready="0">
<canvas id="map"></canvas>
<div id="side">
<h1 id="title"></h1>
<div>Runs (failed ones marked &#x2717;):</div>
<select id="runs" size="5"></select>
<div id="status"></div>
<div id="simControls">
<div><button id="play">play</button> <select id="speed" style="width:70px"><option value="1">1x</option>
<option value="2">2x</option><option value="4" selected>4x</option><option value="10">10x</option></select>
<span id="clock"></span></div>
<input type="range" id="slider" min="0" max="0" value="0" step="1">
<div id="readout"></div>
<canvas class="plot" id="plotV" width="320" height="80"></canvas>
<canvas class="plot" id="plotW" width="320" height="80"></canvas>
<canvas class="plot" id="plotC" width="320" height="80"></canvas>
</div>
<div id="treeNote"></div>
<div id="legend"></div>
<pre id="errors"></pre>
</div>
<pre id="bgonav-check"></pre>
<script>
window.onerror = function (msg, src, line) {
  var e = document.getElementById('errors');
  e.textContent += 'error: ' + msg + ' (line ' + line + ')\n';
  document.body.setAttribute('data-errors', String(Number(document.body.getAttribute('data-errors')) + 1));
};
(function () {
  'use strict';
  var D = /*BGONAV_REPLAY_DATA*/;
  var C = {obstacle: '#8c8c8c', border: '#444444', treeStart: '#9ecae1', treeGoal: '#fdd0a2', path: '#3182bd',
    key: '#08519c', flown: '#08306b', flownFailed: '#cb181d', subGoal: '#7b3294', r1: '#fd8d3c', r2: '#e31a1c',
    mover: '#ff7f00', moverEdge: '#a63603', uav: '#0050ff', heading: '#001a66', start: '#2ca02c', goal: '#d62728',
    planned: '#08306b'};
  var W = 720, PAD = 12, BAND = 40;
  var b = D.bounds, wx = b[2] - b[0], wy = b[3] - b[1];
  var S = Math.min((W - 2 * PAD) / wx, (720 - 2 * PAD) / wy);
  var H = Math.round(2 * PAD + wy * S) + BAND;
  var map = document.getElementById('map');
  map.width = W; map.height = H;
  document.getElementById('side').style.left = (W + 12) + 'px';
  var g = map.getContext('2d', {willReadFrequently: true});
  var backdrop = document.createElement('canvas');
  backdrop.width = W; backdrop.height = H;
  var state = {run: 0, i: 0, timer: null};

  function px(x, y) { return [PAD + (x - b[0]) * S, PAD + (b[3] - y) * S]; }
  function run() { return D.runs[state.run]; }
  // a run without a global path has no flight to replay
  function flown(r) { return r.kind === 'sim' && r.traj.t.length > 0; }
  function fmt(v, d) { return v === null || v === undefined ? '-' : v.toFixed(d); }

  function polyline(ctx, pts, colour, width, dash) {
    if (pts.length < 2) return;
    ctx.beginPath(); ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.setLineDash(dash || []);
    pts.forEach(function (p, k) { var q = px(p[0], p[1]); if (k) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]); });
    ctx.stroke(); ctx.setLineDash([]);
  }
  function disc(ctx, p, r, fill, stroke) {
    var q = px(p[0], p[1]);
    ctx.beginPath(); ctx.arc(q[0], q[1], r, 0, 2 * Math.PI); ctx.fillStyle = fill; ctx.fill();
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1; ctx.stroke(); }
  }
  function rect(ctx, x0, y0, x1, y1, fill, stroke) {
    var a = px(x0, y1), c = px(x1, y0);
    if (fill) { ctx.fillStyle = fill; ctx.fillRect(a[0], a[1], c[0] - a[0], c[1] - a[1]); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1; ctx.strokeRect(a[0], a[1], c[0] - a[0], c[1] - a[1]); }
  }
  function niceLength(target) {
    var p = Math.pow(10, Math.floor(Math.log10(target))), best = p;
    [1, 2, 5, 10].forEach(function (m) { if (m * p <= target) best = m * p; });
    return best;
  }
  function scaleBar(ctx) {
    var len = niceLength(120 / S), x0 = PAD, y = H - BAND / 2, x1 = x0 + len * S;
    ctx.strokeStyle = '#000'; ctx.lineWidth = 2; ctx.beginPath();
    ctx.moveTo(x0, y - 5); ctx.lineTo(x0, y); ctx.lineTo(x1, y); ctx.lineTo(x1, y - 5); ctx.stroke();
    ctx.fillStyle = '#000'; ctx.font = '12px sans-serif';
    ctx.fillText(len + ' m', x1 + 6, y + 4);
    ctx.fillText(D.file + ' (' + wx.toFixed(0) + ' x ' + wy.toFixed(0) + ' m)', x1 + 60, y + 4);
  }

  // Everything that does not move within a run: drawn once per run into the backdrop.
  function drawBackdrop() {
    var ctx = backdrop.getContext('2d'), r = run();
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
    D.boxes.forEach(function (o) { rect(ctx, o[0], o[1], o[2], o[3], C.obstacle, null); });
    rect(ctx, b[0], b[1], b[2], b[3], null, C.border);
    if (r.tree) {
      ctx.lineWidth = 0.7;
      [[1, C.treeStart], [2, C.treeGoal]].forEach(function (pass) {
        ctx.beginPath(); ctx.strokeStyle = pass[1];
        for (var k = 0; k + 4 < r.tree.length; k += 5) {
          if ((r.tree[k + 4] === 2) !== (pass[0] === 2)) continue;
          var a = px(r.tree[k], r.tree[k + 1]), c = px(r.tree[k + 2], r.tree[k + 3]);
          ctx.moveTo(a[0], a[1]); ctx.lineTo(c[0], c[1]);
        }
        ctx.stroke();
      });
    }
    if (r.kind === 'sim') {
      polyline(ctx, r.path, C.path, 1.5, [6, 4]);
      var flown = r.traj.x.map(function (x, k) { return [x, r.traj.y[k]]; });
      polyline(ctx, flown, r.success ? C.flown : C.flownFailed, 1.5);
      (r.keys || []).forEach(function (k) { disc(ctx, k, 3.5, '#9ecae1', C.key); });
    } else {
      polyline(ctx, r.path, C.planned, 2.5);
    }
    disc(ctx, D.start[0], 5, C.start, '#000');
    disc(ctx, D.goal[0], 5, C.goal, '#000');
    scaleBar(ctx);
  }

  function drawPlot(id, values, label, unit, colour) {
    var cv = document.getElementById(id), ctx = cv.getContext('2d'), r = run(), t = r.traj.t;
    var w = cv.width, h = cv.height, L = 34, T = 14, B = 12;
    var finite = values.filter(function (v) { return v !== null; });
    var lo = Math.min(0, Math.min.apply(null, finite.length ? finite : [0]));
    var hi = Math.max.apply(null, finite.length ? finite : [1]);
    if (hi - lo < 1e-6) hi = lo + 1;
    var tEnd = t[t.length - 1] || 1;
    function X(tt) { return L + (w - L - 4) * tt / tEnd; }
    function Y(v) { return T + (h - T - B) * (hi - Math.min(hi, v)) / (hi - lo); }
    ctx.clearRect(0, 0, w, h);
    ctx.fillStyle = '#222'; ctx.font = '11px sans-serif';
    ctx.fillText(label + ' (' + unit + ')', L, 10);
    ctx.fillText(hi.toFixed(1), 2, T + 4); ctx.fillText(lo.toFixed(1), 2, h - B);
    ctx.fillText(tEnd.toFixed(0) + ' s', w - 30, h - 1);
    ctx.strokeStyle = '#bbb'; ctx.lineWidth = 1; ctx.beginPath();
    ctx.moveTo(L, Y(0)); ctx.lineTo(w - 4, Y(0)); ctx.stroke();
    ctx.strokeStyle = colour; ctx.lineWidth = 1.2; ctx.beginPath();
    var pen = false;
    values.forEach(function (v, k) {
      if (v === null) { pen = false; return; }
      if (pen) ctx.lineTo(X(t[k]), Y(v)); else ctx.moveTo(X(t[k]), Y(v));
      pen = true;
    });
    ctx.stroke();
    ctx.strokeStyle = '#e31a1c'; ctx.beginPath();
    ctx.moveTo(X(t[state.i]), T - 4); ctx.lineTo(X(t[state.i]), h - B); ctx.stroke();
  }

  function draw() {
    var r = run();
    g.drawImage(backdrop, 0, 0);
    if (flown(r)) {
      var tr = r.traj, i = state.i, uav = [tr.x[i], tr.y[i]];
      disc(g, [tr.sx[i], tr.sy[i]], 5, C.subGoal, '#000');
      if (r.danger) {
        var q = px(uav[0], uav[1]);
        [[r.r1, C.r1], [r.r2, C.r2]].forEach(function (ring) {
          g.beginPath(); g.setLineDash([5, 3]); g.strokeStyle = ring[1]; g.lineWidth = 1.5;
          g.arc(q[0], q[1], (D.uavRadius + ring[0]) * S, 0, 2 * Math.PI); g.stroke(); g.setLineDash([]);
        });
      }
      r.movers.forEach(function (m) {
        var x = m.x[i], y = m.y[i];
        rect(g, x - m.w / 2, y - m.h / 2, x + m.w / 2, y + m.h / 2, C.mover, C.moverEdge);
      });
      var rp = Math.max(D.uavRadius * S, 6), c = px(uav[0], uav[1]), hd = tr.h[i];
      disc(g, uav, rp, C.uav, null);
      g.strokeStyle = C.heading; g.lineWidth = 2; g.beginPath();
      g.moveTo(c[0] + rp * Math.cos(hd), c[1] - rp * Math.sin(hd));
      g.lineTo(c[0] + (rp + 10) * Math.cos(hd), c[1] - (rp + 10) * Math.sin(hd)); g.stroke();
      document.getElementById('slider').value = String(i);
      document.getElementById('clock').textContent = 't = ' + tr.t[i].toFixed(1) + ' / ' + tr.t[tr.t.length - 1].toFixed(1) + ' s';
      var zone = ['safe', 'r1: controllable', 'r2: extreme'][tr.z[i]] || '-';
      document.getElementById('readout').textContent = 'v ' + fmt(tr.v[i], 2) + ' m/s, yaw rate ' + fmt(tr.w[i], 2) +
        ' rad/s, clearance ' + fmt(tr.c[i], 2) + ' m, zone ' + zone;
      drawPlot('plotV', tr.v, 'speed', 'm/s', '#08519c');
      drawPlot('plotW', tr.w, 'yaw rate', 'rad/s', '#756bb1');
      drawPlot('plotC', tr.c, 'clearance', 'm', '#31a354');
    }
    document.getElementById('bgonav-check').textContent = JSON.stringify(check());
    document.body.setAttribute('data-ready', '1');
  }

  function colourAt(p) {
    var d = g.getImageData(Math.floor(p[0]), Math.floor(p[1]), 1, 1).data;
    return [d[0], d[1], d[2]];
  }
  function hexRgb(h) { return [parseInt(h.substr(1, 2), 16), parseInt(h.substr(3, 2), 16), parseInt(h.substr(5, 2), 16)]; }
  function probe(world, colour, extra) {
    var p = px(world[0], world[1]), got = colourAt(p), want = hexRgb(colour);
    var ok = got.every(function (v, k) { return Math.abs(v - want[k]) <= 8; });
    var out = {world: world, px: p, colour: got, expected: want, ok: ok};
    for (var k in extra) out[k] = extra[k];
    return out;
  }
  function check() {
    var r = run(), out = {run: state.run, kind: r.kind, scale: S, pad: PAD, bounds: b, width: W, height: H,
      devicePixelRatio: window.devicePixelRatio, errors: Number(document.body.getAttribute('data-errors'))};
    if (!flown(r)) return out;
    var tr = r.traj, i = state.i;
    out.index = i; out.t = tr.t[i];
    out.uav = probe([tr.x[i], tr.y[i]], C.uav, {});
    out.movers = r.movers.map(function (m) { return probe([m.x[i], m.y[i]], C.mover, {size: [m.w, m.h]}); });
    return out;
  }

  function indexAt(t) {
    var ts = run().traj.t, lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
    return Math.abs(ts[hi] - t) < Math.abs(ts[lo] - t) ? hi : lo;
  }
  function seek(t) { if (flown(run())) state.i = indexAt(t); draw(); return check(); }
  function pause() { if (state.timer) clearInterval(state.timer); state.timer = null; document.getElementById('play').textContent = 'play'; }
  function play() {
    var r = run();
    if (!flown(r)) return;
    if (state.i >= r.traj.t.length - 1) state.i = 0;
    var speed = Number(document.getElementById('speed').value);
    document.getElementById('play').textContent = 'pause';
    state.timer = setInterval(function () {
      if (state.i >= run().traj.t.length - 1) { pause(); return; }
      state.i += 1; draw();
    }, Math.max(10, 1000 * r.dt / speed));
  }

  function legend(r) {
    var items = r.kind === 'sim'
      ? [[C.obstacle, 'static obstacle'], [C.path, 'global path (dashed)'], ['#9ecae1', 'key points'],
         [r.success ? C.flown : C.flownFailed, 'flown trajectory'], [C.uav, 'UAV (line: heading)'],
         [C.mover, 'moving obstacle at this time'], [C.subGoal, 'current sub-goal'],
         [C.r1, 'danger range r1 = ' + r.r1 + ' m'], [C.r2, 'danger range r2 = ' + r.r2 + ' m'],
         [C.start, 'start'], [C.goal, 'goal']]
      : [[C.obstacle, 'obstacle'], [C.treeStart, 'tree from the start'], [C.treeGoal, 'tree from the goal'],
         [C.planned, 'path'], [C.start, 'start'], [C.goal, 'goal']];
    if (r.kind === 'sim' && !r.danger) items = items.filter(function (it) { return it[0] !== C.r1 && it[0] !== C.r2; });
    document.getElementById('legend').innerHTML = '';
    items.forEach(function (it) {
      var d = document.createElement('div'), s = document.createElement('span');
      s.className = 'sw'; s.style.background = it[0]; d.appendChild(s);
      d.appendChild(document.createTextNode(it[1])); document.getElementById('legend').appendChild(d);
    });
  }

  function describe(r) {
    if (r.kind === 'sim')
      return (r.success ? 'reached the goal' : 'FAILED: ' + r.outcome) + ', ' + r.simTime.toFixed(1) + ' s, ' +
        r.length.toFixed(1) + ' m, ' + r.collisions + ' collisions';
    return (r.success ? 'solved' : 'no path (' + r.outcome + ')') + ' in ' + (1000 * r.time).toFixed(1) + ' ms, length ' +
      r.length.toFixed(1) + ' m, ' + r.vertices + ' vertices';
  }

  function selectRun(k) {
    pause();
    state.run = Math.max(0, Math.min(D.runs.length - 1, k));
    var r = run();
    document.getElementById('runs').value = String(state.run);
    var st = document.getElementById('status');
    st.textContent = describe(r); st.className = r.success ? '' : 'failed';
    document.getElementById('simControls').style.display = flown(r) ? '' : 'none';
    document.getElementById('treeNote').textContent = r.kind === 'plan' && r.treeNote ? 'Tree: ' + r.treeNote : '';
    if (flown(r)) document.getElementById('slider').max = String(r.traj.t.length - 1);
    state.i = 0;
    legend(r); drawBackdrop(); draw();
  }

  function fromHash() {
    var q = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) { var p = kv.split('='); if (p[0]) q[p[0]] = p[1]; });
    var k = q.run !== undefined ? Number(q.run) : state.run;
    if (k !== state.run) selectRun(k);
    if (q.t !== undefined) seek(Number(q.t));
  }

  document.getElementById('title').textContent = D.title;
  var list = document.getElementById('runs');
  D.runs.forEach(function (r, k) {
    var o = document.createElement('option');
    o.value = String(k); o.textContent = (r.success ? '' : '\u2717 ') + r.label + (r.success ? '' : ' (' + r.outcome + ')');
    if (!r.success) o.className = 'failed';
    list.appendChild(o);
  });
  list.onchange = function () { selectRun(Number(list.value)); };
  document.getElementById('slider').oninput = function (e) { pause(); state.i = Number(e.target.value); draw(); };
  document.getElementById('play').onclick = function () { if (state.timer) pause(); else play(); };
  window.addEventListener('hashchange', fromHash);
  window.bgonavReplay = {seek: seek, selectRun: function (k) { selectRun(k); return check(); }, check: check,
    state: function () { return {run: state.run, index: state.i, scale: S, pad: PAD, bounds: b}; },
    worldToPixel: px};
  selectRun(0);
  fromHash();
})();
</script>
</body></html>
)PAGE";
