// The walk viewer: RABBIT on its stones at the scrubber's sample, the current step's barrier circles, and the
// sample's plots. DATA (walk_viewer.py) carries every control sample of trajectory.csv; the link end points are the
// model's forward kinematics written by `rcbf walk` (trajectory.csv hip_x ... torso_top_z), not computed here.
"use strict";

const C = DATA.cols;
const N = C.t.length;
const T0 = C.t[0], T1 = C.t[N - 1];

const view = {
  canvas: document.getElementById("robot"),
  scale: 220,        // px per m
  ground: 372,       // px row of z = 0
  anchor: 0.4,       // the hip sits at this fraction of the width
};
view.cx = view.canvas.width * view.anchor;

const state = {index: 0, time: T0, playing: false, speed: 0.25, lastWall: 0, drawnHip: null, camera: 0};

function px(x, z) { return [view.cx + (x - state.camera) * view.scale, view.ground - z * view.scale]; }
function world(X, Y) { return [(X - view.cx) / view.scale + state.camera, (view.ground - Y) / view.scale]; }

function point(name, i) { return [C[name + "_x"][i], C[name + "_z"][i]]; }

const failureIndex = DATA.meta.failure ? sampleAt(C.t, DATA.meta.failure.time) : -1;

// The barrier window of sample i: the last one that began at or before it (summary.json barrier_circles).
function barrierOf(i) {
  let found = null;
  for (const b of DATA.barriers) if (b.t <= C.t[i]) found = b;
  return found;
}

function drawRobotView(i) {
  const cv = view.canvas, c = cv.getContext("2d");
  state.camera = C.hip_x[i];
  c.fillStyle = "#fff";
  c.fillRect(0, 0, cv.width, cv.height);
  // Ground level and the stones: blocks from their tops (summary.json `top`, 0 on flat terrain) down to 5 cm below
  // the lowest top.
  c.strokeStyle = "#eee"; c.lineWidth = 1;
  c.beginPath(); c.moveTo(0, view.ground + 0.5); c.lineTo(cv.width, view.ground + 0.5); c.stroke();
  c.font = "10px sans-serif"; c.textAlign = "center"; c.textBaseline = "top";
  const base = Math.min(...DATA.stones.map((s) => s[2] || 0)) - 0.05;
  DATA.stones.forEach(([center, width, top = 0], k) => {
    const [a, y] = px(center - width / 2, top), [b, yb] = px(center + width / 2, base);
    c.fillStyle = "#666";
    c.fillRect(a, y, b - a, yb - y);
    c.fillStyle = "#444";
    c.fillText(String(k), (a + b) / 2, yb + 2);
  });
  // The barrier circles of the current step, relative to its stance foot.
  const b = barrierOf(i);
  if (b) {
    c.save();
    c.setLineDash([6, 4]);
    const line = b.exit_line === null || b.exit_line === undefined ? null : px(b.stance_x + b.exit_line, 0)[0];
    for (const o of b.circles) {
      const [X, Y] = px(b.stance_x + o.cx, o.cz);
      c.save();
      // g3 = max(O3, l_f - exit_line): O3 forbids only what lies behind its exit line.
      if (o.name === "O3" && line !== null) { c.beginPath(); c.rect(0, 0, line, c.canvas.height); c.clip(); }
      c.beginPath(); c.arc(X, Y, o.r * view.scale, 0, 2 * Math.PI);
      if (o.keep === "outside") { c.fillStyle = "rgba(198,40,40,0.08)"; c.fill(); }
      c.strokeStyle = o.keep === "inside" ? "#2e7d32" : "#c62828";
      c.lineWidth = 1.2; c.stroke();
      c.restore();
    }
    if (line !== null) {
      const [, y0] = px(0, 0), [, y1] = px(0, 0.05);
      c.strokeStyle = "#c62828"; c.lineWidth = 1.2;
      c.beginPath(); c.moveTo(line, y0); c.lineTo(line, y1); c.stroke();
    }
    c.restore();
    const [wa, wy] = px(b.stance_x + b.l_min, 0), [wb] = px(b.stance_x + b.l_max, 0);
    c.fillStyle = "rgba(46,125,50,0.6)";
    c.fillRect(wa, wy - 3, wb - wa, 3);
  }
  // The swing foot's path in this step (every 5th sample: drawing only).
  c.strokeStyle = "rgba(214,39,40,0.45)"; c.lineWidth = 1; c.beginPath();
  let j = i;
  while (j > 0 && C.step[j - 1] === C.step[i]) --j;
  let first = true;
  for (let k = j; k <= i; k += 5) {
    const [X, Y] = px(C.swing_foot_x[k], C.swing_foot_z[k]);
    if (first) { c.moveTo(X, Y); first = false; } else c.lineTo(X, Y);
  }
  { const [X, Y] = px(C.swing_foot_x[i], C.swing_foot_z[i]); if (!first) c.lineTo(X, Y); }
  c.stroke();
  // Landings.
  for (const l of DATA.landings) {
    if (l.t > C.t[i]) continue;
    const [X, Y] = px(l.foot_x, 0);
    c.fillStyle = l.inside ? "#2e7d32" : "#c62828";
    c.beginPath(); c.moveTo(X, Y - 2); c.lineTo(X - 5, Y - 10); c.lineTo(X + 5, Y - 10); c.closePath(); c.fill();
  }
  // The robot: legs, torso, load.
  const link = (a, bb, color, w) => {
    const [x0, y0] = px(a[0], a[1]), [x1, y1] = px(bb[0], bb[1]);
    c.strokeStyle = color; c.lineWidth = w; c.lineCap = "round";
    c.beginPath(); c.moveTo(x0, y0); c.lineTo(x1, y1); c.stroke();
  };
  const hip = point("hip", i);
  link(point("stance_foot", i), point("stance_knee", i), "#1f77b4", 5);
  link(point("stance_knee", i), hip, "#1f77b4", 5);
  link(point("swing_foot", i), point("swing_knee", i), "#d62728", 5);
  link(point("swing_knee", i), hip, "#d62728", 5);
  const top = point("torso_top", i);
  link(hip, top, "#333", 7);
  if (DATA.meta.load_kg > 0) {
    const len = Math.hypot(top[0] - hip[0], top[1] - hip[1]);
    const f = DATA.meta.load_position / len;
    const [X, Y] = px(hip[0] + f * (top[0] - hip[0]), hip[1] + f * (top[1] - hip[1]));
    c.fillStyle = "#ff7f0e";
    c.beginPath(); c.arc(X, Y, 3 + 0.4 * DATA.meta.load_kg, 0, 2 * Math.PI); c.fill();
  }
  // Where the failure happened (the hip at the failing sample), once it is in view.
  if (failureIndex >= 0) {
    const [X, Y] = px(C.hip_x[failureIndex], C.hip_z[failureIndex]);
    c.strokeStyle = "#c62828"; c.lineWidth = 2;
    c.beginPath(); c.moveTo(X - 8, Y - 8); c.lineTo(X + 8, Y + 8); c.moveTo(X + 8, Y - 8); c.lineTo(X - 8, Y + 8);
    c.stroke();
    if (i >= failureIndex) {
      c.fillStyle = "#c62828"; c.font = "bold 14px sans-serif"; c.textAlign = "left"; c.textBaseline = "top";
      c.fillText("failure: " + DATA.meta.failure.reason + " at t = " + DATA.meta.failure.time.toFixed(3) + " s", 10, 10);
    }
  }
  // The hip last, in its own colour (read back by hipPixel()).
  const [hx, hy] = px(hip[0], hip[1]);
  c.fillStyle = "#ff00ff";
  c.beginPath(); c.arc(hx, hy, 5, 0, 2 * Math.PI); c.fill();
  state.drawnHip = [hx, hy];
  c.fillStyle = "#222"; c.font = "12px monospace"; c.textAlign = "right"; c.textBaseline = "top";
  c.fillText("t = " + C.t[i].toFixed(3) + " s, step " + C.step[i], cv.width - 8, 8);
}

// The plots.
const marks = DATA.landings.map(l => ({t: l.t, color: "#bbb"}));
if (DATA.meta.failure) marks.push({t: DATA.meta.failure.time, color: "#c62828", width: 2});
const L = DATA.limits;
const logV = C.V.map(v => (v > 0 ? Math.log10(v) : null));
const PLOTS = [
  {id: "h", ylabel: "h1 h2 h3 (m/s)", height: 130,
   series: [{key: "h1", color: "#1f77b4"}, {key: "h2", color: "#ff7f0e"}, {key: "h3", color: "#2ca02c"}],
   hlines: [{y: 0, color: "#c62828"}]},
  {id: "normal", ylabel: "N / (m g)", height: 100, series: [{key: "N_over_mg", color: "#1f77b4"}],
   hlines: [{y: L.normal_min, color: "#c62828"}]},
  {id: "friction", ylabel: "F / N", height: 100, series: [{key: "F_over_N", color: "#1f77b4"}],
   hlines: [{y: L.friction, color: "#c62828"}, {y: -L.friction, color: "#c62828"}]},
  {id: "torque", ylabel: "u (N m)", height: 130,
   series: [{key: "u31", color: "#1f77b4"}, {key: "u32", color: "#ff7f0e"}, {key: "u41", color: "#2ca02c"},
            {key: "u42", color: "#9467bd"}],
   hlines: [{y: L.torque, color: "#c62828"}, {y: -L.torque, color: "#c62828"}]},
  {id: "V", ylabel: "log10 V", height: 100, series: [{key: "V", y: logV, color: "#1f77b4"}]},
  {id: "fallback", ylabel: "fallback", height: 60, ylim: [0, 2.5],
   series: [{key: "fallback", color: "#e65100", points: true}]},
];
const plots = [];
const plotDiv = document.getElementById("plots");
for (const p of PLOTS) {
  const box = document.createElement("div");
  box.className = "plot";
  box.id = "plot-" + p.id;
  const label = document.createElement("div");
  label.className = "label";
  const cv = document.createElement("canvas");
  cv.width = 960; cv.height = p.height;
  box.appendChild(label); box.appendChild(cv); plotDiv.appendChild(box);
  const tp = new TimePlot(cv, {t: C.t, t0: T0, t1: T1, ylabel: p.ylabel, ylim: p.ylim, marks,
                              hlines: p.hlines || [], series: p.series.map(s => ({y: s.y || C[s.key], color: s.color,
                                                                                  points: s.points}))});
  tp.spec = p; tp.label = label;
  cv.addEventListener("click", ev => {
    const r = cv.getBoundingClientRect();
    seek(tp.tOf((ev.clientX - r.left) * cv.width / r.width));
  });
  plots.push(tp);
}

function fmt(v, d) { return v === null || v === undefined ? "-" : Number(v).toFixed(d); }
const FALLBACK = ["QP solved", "slack QP", "saturation"];

function drawPlots(i) {
  for (const p of plots) {
    p.draw(C.t[i]);
    const parts = p.spec.series.map(s => {
      const v = C[s.key][i];
      const txt = s.key === "V" ? (v === null ? "-" : Number(v).toExponential(3)) :
                  s.key === "fallback" ? v + " (" + FALLBACK[v] + ")" : fmt(v, s.key[0] === "u" ? 2 : 4);
      return "<span style='color:" + s.color + "'>" + s.key + " = " + txt + "</span>";
    });
    const lim = p.spec.hlines ? "  limits " + p.spec.hlines.map(h => h.y).join(", ") : "";
    p.label.innerHTML = parts.join("  ") + "<span class='note'>" + escapeHtml(lim) + "</span>";
  }
}

const scrubber = document.getElementById("scrubber");
scrubber.min = T0; scrubber.max = T1;
const readout = document.getElementById("readout");

function update() {
  const i = state.index;
  drawRobotView(i);
  drawPlots(i);
  scrubber.value = state.time;
  const hip = point("hip", i);
  readout.textContent = "sample " + i + " / " + (N - 1) + "   t = " + C.t[i].toFixed(4) + " s   step " + C.step[i] +
                        "   hip (" + hip[0].toFixed(4) + ", " + hip[1].toFixed(4) + ") m";
}

function seek(t) {
  state.time = Math.min(Math.max(t, T0), T1);
  state.index = sampleAt(C.t, state.time);
  update();
}

function setPlaying(on) {
  state.playing = on;
  document.getElementById("play").textContent = on ? "pause" : "play";
  if (on) {
    if (state.time >= T1) seek(T0);
    state.lastWall = performance.now();
    requestAnimationFrame(frame);
  }
}

function frame(now) {
  if (!state.playing) return;
  const dt = (now - state.lastWall) / 1000;
  state.lastWall = now;
  seek(state.time + dt * state.speed);
  if (state.time >= T1) { setPlaying(false); return; }
  requestAnimationFrame(frame);
}

document.getElementById("play").addEventListener("click", () => setPlaying(!state.playing));
scrubber.addEventListener("input", () => { setPlaying(false); seek(Number(scrubber.value)); });
document.getElementById("speed").addEventListener("change", ev => { state.speed = Number(ev.target.value); });
document.addEventListener("keydown", ev => {
  if (ev.key === " ") { ev.preventDefault(); setPlaying(!state.playing); }
  else if (ev.key === "ArrowRight") seek(C.t[Math.min(N - 1, state.index + 1)]);
  else if (ev.key === "ArrowLeft") seek(C.t[Math.max(0, state.index - 1)]);
});
if (DATA.meta.failure) {
  const b = document.getElementById("to-failure");
  b.style.display = "";
  b.addEventListener("click", () => { setPlaying(false); seek(DATA.meta.failure.time); });
}

// Header.
const M = DATA.meta;
document.getElementById("title").textContent =
    M.controller + " controller, " + M.plant + " plant, load " + M.load_kg + " kg at " + M.load_position.toFixed(3) +
    " m, seed " + M.seed;
const out = document.getElementById("outcome");
if (M.success) { out.textContent = "success: " + M.steps + " steps"; out.className = "ok"; }
else {
  out.textContent = "failure: " + M.failure.reason + " at t = " + M.failure.time.toFixed(4) + " s, step " +
                    M.failure.step + " (" + M.failure.detail + ")";
  out.className = "fail";
}
document.getElementById("meta").textContent =
    N + " control samples, " + M.sim_time.toFixed(3) + " s simulated; footstep barriers " +
    (M.barriers_in_qp ? "in the QP" : "not in this controller's QP (shown for reference)") + "; " + M.version;

// For tests and scripts: the state of the page, the hip as drawn (canvas pixels and back to world metres).
window.rcbfViewer = {
  samples: N,
  seek: t => { setPlaying(false); seek(t); },
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  playing: () => state.playing,
  index: () => state.index,
  time: () => C.t[state.index],
  drawnHip: () => ({canvas: state.drawnHip, world: world(state.drawnHip[0], state.drawnHip[1])}),
  hipPixel: () => Array.from(view.canvas.getContext("2d").getImageData(Math.round(state.drawnHip[0]),
                                                                       Math.round(state.drawnHip[1]), 1, 1).data),
  plots: () => plots.map(p => ({id: p.spec.id, series: p.spec.series.map(s => s.key), drawn: !!p.background})),
  barrierCircles: () => (barrierOf(state.index) || {circles: []}).circles.length,
};
seek(T0);
