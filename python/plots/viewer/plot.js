// Small canvas helpers shared by the viewer pages (plain JavaScript, no libraries, no network).
"use strict";

// Nice tick values covering [lo, hi] (about n of them).
function niceTicks(lo, hi, n) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / Math.max(1, n);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  const step = (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

function fmtTick(v) {
  const a = Math.abs(v);
  if (a === 0) return "0";
  if (a >= 1000 || a < 0.01) return v.toExponential(0);
  return String(Number(v.toPrecision(3)));
}

// A time-series panel on its own canvas: series drawn once into an offscreen canvas (one min / max segment per
// pixel column, so a 1 kHz series keeps its spikes however it is decimated for drawing), then the cursor on top.
class TimePlot {
  constructor(canvas, opts) {
    this.canvas = canvas;
    this.opts = opts;  // {t, series: [{y, color, label}], hlines: [{y, color}], marks: [{t, color}], ylabel, ylim}
    this.pad = {l: 58, r: 10, t: 8, b: 18};
    this.background = null;
  }
  tRange() { return [this.opts.t0, this.opts.t1]; }
  xOf(t) {
    const w = this.canvas.width - this.pad.l - this.pad.r;
    return this.pad.l + (t - this.opts.t0) / (this.opts.t1 - this.opts.t0) * w;
  }
  tOf(x) {
    const w = this.canvas.width - this.pad.l - this.pad.r;
    return this.opts.t0 + (x - this.pad.l) / w * (this.opts.t1 - this.opts.t0);
  }
  yOf(y) {
    const h = this.canvas.height - this.pad.t - this.pad.b;
    const [lo, hi] = this.ylim;
    return this.pad.t + (hi - y) / (hi - lo) * h;
  }
  computeYlim() {
    if (this.opts.ylim) return this.opts.ylim;
    let lo = Infinity, hi = -Infinity;
    for (const s of this.opts.series)
      for (const v of s.y) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    for (const h of this.opts.hlines || []) { lo = Math.min(lo, h.y); hi = Math.max(hi, h.y); }
    if (!isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const m = 0.06 * (hi - lo);
    return [lo - m, hi + m];
  }
  render() {
    this.ylim = this.computeYlim();
    const bg = document.createElement("canvas");
    bg.width = this.canvas.width;
    bg.height = this.canvas.height;
    const c = bg.getContext("2d");
    c.fillStyle = "#fff";
    c.fillRect(0, 0, bg.width, bg.height);
    c.font = "10px sans-serif";
    c.strokeStyle = "#ddd";
    c.fillStyle = "#444";
    c.lineWidth = 1;
    const x0 = this.pad.l, x1 = bg.width - this.pad.r, y0 = this.pad.t, y1 = bg.height - this.pad.b;
    c.textAlign = "right";
    c.textBaseline = "middle";
    for (const v of niceTicks(this.ylim[0], this.ylim[1], 3)) {
      const y = this.yOf(v);
      c.beginPath(); c.moveTo(x0, y); c.lineTo(x1, y); c.stroke();
      c.fillText(fmtTick(v), x0 - 4, y);
    }
    c.textAlign = "center";
    c.textBaseline = "top";
    for (const v of niceTicks(this.opts.t0, this.opts.t1, 10)) {
      const x = this.xOf(v);
      c.beginPath(); c.moveTo(x, y0); c.lineTo(x, y1); c.stroke();
      c.fillText(fmtTick(v), x, y1 + 2);
    }
    c.save();
    c.beginPath(); c.rect(x0, y0, x1 - x0, y1 - y0); c.clip();
    for (const m of this.opts.marks || []) {
      c.strokeStyle = m.color; c.lineWidth = m.width || 1;
      c.setLineDash(m.dash || []);
      const x = this.xOf(m.t);
      c.beginPath(); c.moveTo(x, y0); c.lineTo(x, y1); c.stroke();
    }
    c.setLineDash([]);
    for (const h of this.opts.hlines || []) {
      c.strokeStyle = h.color; c.lineWidth = 1; c.setLineDash([5, 3]);
      const y = this.yOf(h.y);
      c.beginPath(); c.moveTo(x0, y); c.lineTo(x1, y); c.stroke();
    }
    c.setLineDash([]);
    const t = this.opts.t;
    for (const s of this.opts.series) {
      c.strokeStyle = s.color; c.fillStyle = s.color; c.lineWidth = 1.2;
      if (s.points) {  // isolated samples (e.g. QP fallbacks): a tick each
        for (let i = 0; i < t.length; ++i) {
          if (!s.y[i]) continue;
          const x = this.xOf(t[i]), y = this.yOf(s.y[i]);
          c.fillRect(x - 1, y - 3, 2, 6);
        }
        continue;
      }
      c.beginPath();
      let col = null, mn = 0, mx = 0, last = 0, started = false;
      const flush = () => {
        if (col === null) return;
        const ya = this.yOf(mn), yb = this.yOf(mx), yl = this.yOf(last);
        c.lineTo(col + 0.5, ya); c.lineTo(col + 0.5, yb); c.lineTo(col + 0.5, yl);
      };
      for (let i = 0; i < t.length; ++i) {
        const v = s.y[i];
        if (!Number.isFinite(v)) continue;
        const px = Math.floor(this.xOf(t[i]));
        if (px !== col) {
          flush();
          if (!started) { c.moveTo(px + 0.5, this.yOf(v)); started = true; } else c.lineTo(px + 0.5, this.yOf(v));
          col = px; mn = v; mx = v;
        }
        if (v < mn) mn = v;
        if (v > mx) mx = v;
        last = v;
      }
      flush();
      c.stroke();
    }
    c.restore();
    c.strokeStyle = "#888"; c.lineWidth = 1;
    c.strokeRect(x0 + 0.5, y0 + 0.5, x1 - x0 - 1, y1 - y0 - 1);
    c.save();
    c.translate(10, (y0 + y1) / 2); c.rotate(-Math.PI / 2);
    c.textAlign = "center"; c.textBaseline = "middle"; c.fillStyle = "#222"; c.font = "11px sans-serif";
    c.fillText(this.opts.ylabel || "", 0, 0);
    c.restore();
    this.background = bg;
  }
  // Draws the panel with the cursor at time t.
  draw(t) {
    if (!this.background) this.render();
    const c = this.canvas.getContext("2d");
    c.drawImage(this.background, 0, 0);
    const x = this.xOf(t);
    c.strokeStyle = "#000"; c.lineWidth = 1;
    c.beginPath(); c.moveTo(x, this.pad.t); c.lineTo(x, this.canvas.height - this.pad.b); c.stroke();
  }
}

// Index of the last sample with t[i] <= time (0 when before the first).
function sampleAt(t, time) {
  let lo = 0, hi = t.length - 1;
  if (time <= t[0]) return 0;
  if (time >= t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid; else hi = mid;
  }
  return lo;
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, ch => ({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\"": "&quot;", "'": "&#39;"}[ch]));
}
