// The report of a campaign or stress suite: per group (the campaign, or each scenario) the success rates with
// their 95 % Wilson intervals, the failure reasons and an outcome map per controller (load x mean step length), and
// where the runs draw the MuJoCo contact a contact map per controller (time constant x damping ratio); then one
// sortable table of every run with the `rcbf walk` command that repeats it. DATA: report.py.
"use strict";

const COLS = DATA.columns;
const COL = Object.fromEntries(COLS.map((c, k) => [c, k]));
const ROWS = DATA.rows;
const SVGNS = "http://www.w3.org/2000/svg";
const REASON_COLORS = ["#c62828", "#6a1b9a", "#ef6c00", "#283593", "#00838f", "#4e342e", "#ad1457", "#558b2f",
                       "#37474f", "#f9a825"];
const reasons = [...new Set(ROWS.filter(r => !r[COL.success]).map(r => r[COL.reason]))].sort();
const reasonColor = Object.fromEntries(reasons.map((r, k) => [r, REASON_COLORS[k % REASON_COLORS.length]]));

function pct(x) { return (100 * x).toFixed(1) + " %"; }

function el(tag, attrs, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}
function svg(tag, attrs) {
  const e = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  return e;
}

// Outcome map of one controller in one group: load (kg) against mean step length (m), one mark per run.
function outcomeMap(group, controller, rows) {
  const W = 340, H = 250, P = {l: 46, r: 10, t: 24, b: 34};
  const s = svg("svg", {width: W, height: H, class: "map", "data-group": group.name, "data-controller": controller});
  const xs = rows.map(r => r[COL.load]), ys = rows.map(r => r[COL.mean_step]);
  let [x0, x1] = [Math.min(...xs), Math.max(...xs)], [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  if (!(x1 > x0)) { x0 -= 1; x1 += 1; }
  if (!(y1 > y0)) { y0 -= 0.01; y1 += 0.01; }
  const mx = 0.05 * (x1 - x0), my = 0.05 * (y1 - y0);
  x0 -= mx; x1 += mx; y0 -= my; y1 += my;
  const X = x => P.l + (x - x0) / (x1 - x0) * (W - P.l - P.r);
  const Y = y => H - P.b - (y - y0) / (y1 - y0) * (H - P.t - P.b);
  s.appendChild(svg("rect", {x: P.l, y: P.t, width: W - P.l - P.r, height: H - P.t - P.b, fill: "#fafafa",
                             stroke: "#999"}));
  for (const v of niceTicks(x0, x1, 5)) {
    const t = svg("text", {x: X(v), y: H - P.b + 13, "text-anchor": "middle", "font-size": 10});
    t.textContent = fmtTick(v); s.appendChild(t);
  }
  for (const v of niceTicks(y0, y1, 4)) {
    const t = svg("text", {x: P.l - 4, y: Y(v) + 3, "text-anchor": "end", "font-size": 10});
    t.textContent = fmtTick(v); s.appendChild(t);
  }
  const lx = svg("text", {x: (P.l + W - P.r) / 2, y: H - 4, "text-anchor": "middle", "font-size": 11});
  lx.textContent = "load (kg)"; s.appendChild(lx);
  const ly = svg("text", {x: 11, y: (P.t + H - P.b) / 2, "text-anchor": "middle", "font-size": 11,
                          transform: `rotate(-90 11 ${(P.t + H - P.b) / 2})`});
  ly.textContent = "mean step (m)"; s.appendChild(ly);
  const st = rows.filter(r => r[COL.success]).length;
  const title = svg("text", {x: P.l, y: 15, "font-size": 12, "font-weight": "bold"});
  title.textContent = `${controller}: ${st} / ${rows.length} succeed`;
  s.appendChild(title);
  // Stones at different heights: each mark shaded by its run's largest height change (runs.csv max_height_change;
  // absent or 0 on flat terrain, where the map is as before).
  const hc = r => (COL.max_height_change === undefined ? 0 : r[COL.max_height_change] || 0);
  const hcMax = Math.max(0, ...rows.map(hc));
  if (hcMax > 0) title.textContent += ` (shade: height change up to ${hcMax.toFixed(3)} m)`;
  const shade = r => (hcMax > 0 ? 0.2 + 0.8 * hc(r) / hcMax : 0.7);
  for (const r of rows) {
    const ok = r[COL.success];
    const m = ok ? svg("circle", {cx: X(r[COL.load]), cy: Y(r[COL.mean_step]), r: 3, fill: "#2e7d32",
                                   "fill-opacity": shade(r)})
                 : svg("path", {d: `M${X(r[COL.load]) - 4},${Y(r[COL.mean_step]) - 4}l8,8m0,-8l-8,8`,
                                stroke: reasonColor[r[COL.reason]], "stroke-width": 2,
                                ...(hcMax > 0 ? {"stroke-opacity": shade(r)} : {})});
    m.setAttribute("class", ok ? "success" : "failure");
    const tip = svg("title");
    tip.textContent = `run ${r[COL.run]}: ${ok ? "success" : r[COL.reason] + " at t = " + r[COL.fail_time] + " s"}` +
                      `, load ${r[COL.load].toFixed(2)} kg, mean step ${r[COL.mean_step].toFixed(3)} m` +
                      (hcMax > 0 ? `, largest height change ${hc(r).toFixed(3)} m` : "");
    m.appendChild(tip);
    m.style.cursor = "pointer";
    m.addEventListener("click", () => selectRun(r));
    s.appendChild(m);
  }
  return s;
}

// Contact map of one controller in one group whose runs draw the MuJoCo contact (runs.csv contact_timeconst and
// contact_dampratio vary): success over time constant x damping ratio, 6 x 5 bins equal in width over the runs'
// range, as python/plots/plot_contact.py bins them; colour = success rate (red 0 -> yellow -> green 1), text =
// successes / runs. null when the group's runs do not vary both.
const TC_BINS = 6, DR_BINS = 5;
function contactVaries(rows) {
  if (COL.contact_timeconst === undefined || COL.contact_dampratio === undefined) return false;
  const v = c => rows.map(r => r[COL[c]]).filter(x => x !== null && x !== undefined);
  const tc = v("contact_timeconst"), dr = v("contact_dampratio");
  return tc.length === rows.length && dr.length === rows.length && Math.max(...tc) > Math.min(...tc) &&
         Math.max(...dr) > Math.min(...dr);
}
function rateColor(x) {  // 0 red, 0.5 yellow, 1 green
  const r = x < 0.5 ? 215 : Math.round(215 - (x - 0.5) * 2 * 170), g = x < 0.5 ? Math.round(48 + x * 2 * 167) : 215;
  return `rgb(${r},${g},60)`;
}
function contactMap(group, controller, rows) {
  const tc = rows.map(r => r[COL.contact_timeconst]), dr = rows.map(r => r[COL.contact_dampratio]);
  const [t0, t1] = [Math.min(...tc), Math.max(...tc)], [d0, d1] = [Math.min(...dr), Math.max(...dr)];
  const bin = (x, a, b, n) => Math.min(n - 1, Math.max(0, Math.floor((x - a) / (b - a) * n)));
  const n = [...Array(TC_BINS)].map(() => Array(DR_BINS).fill(0)), s = n.map(row => row.slice());
  rows.forEach((r, k) => {
    const i = bin(tc[k], t0, t1, TC_BINS), j = bin(dr[k], d0, d1, DR_BINS);
    n[i][j] += 1;
    if (r[COL.success]) s[i][j] += 1;
  });
  const W = 340, H = 250, P = {l: 52, r: 10, t: 24, b: 34};
  const e = svg("svg", {width: W, height: H, class: "contact-map", "data-group": group.name,
                        "data-controller": controller});
  const cw = (W - P.l - P.r) / DR_BINS, ch = (H - P.t - P.b) / TC_BINS;
  for (let i = 0; i < TC_BINS; ++i) {
    for (let j = 0; j < DR_BINS; ++j) {
      const x = P.l + j * cw, y = H - P.b - (i + 1) * ch;  // time constant upwards
      const c = svg("rect", {x, y, width: cw, height: ch, stroke: "#fff",
                             fill: n[i][j] ? rateColor(s[i][j] / n[i][j]) : "#eee"});
      c.setAttribute("class", "cell");
      c.dataset.successes = s[i][j];
      c.dataset.runs = n[i][j];
      const tip = svg("title");
      tip.textContent = `time constant ${(1e3 * (t0 + i * (t1 - t0) / TC_BINS)).toFixed(1)}-` +
                        `${(1e3 * (t0 + (i + 1) * (t1 - t0) / TC_BINS)).toFixed(1)} ms, damping ratio ` +
                        `${(d0 + j * (d1 - d0) / DR_BINS).toFixed(2)}-${(d0 + (j + 1) * (d1 - d0) / DR_BINS).toFixed(2)}:` +
                        ` ${s[i][j]} / ${n[i][j]} succeed`;
      c.appendChild(tip);
      e.appendChild(c);
      if (n[i][j]) {
        const t = svg("text", {x: x + cw / 2, y: y + ch / 2 + 4, "text-anchor": "middle", "font-size": 10});
        t.textContent = `${s[i][j]}/${n[i][j]}`;
        e.appendChild(t);
      }
    }
  }
  for (let j = 0; j <= DR_BINS; j += 1) {
    const t = svg("text", {x: P.l + j * cw, y: H - P.b + 13, "text-anchor": "middle", "font-size": 10});
    t.textContent = (d0 + j * (d1 - d0) / DR_BINS).toFixed(2); e.appendChild(t);
  }
  for (let i = 0; i <= TC_BINS; i += 2) {
    const t = svg("text", {x: P.l - 4, y: H - P.b - i * ch + 3, "text-anchor": "end", "font-size": 10});
    t.textContent = (1e3 * (t0 + i * (t1 - t0) / TC_BINS)).toFixed(1); e.appendChild(t);
  }
  const lx = svg("text", {x: (P.l + W - P.r) / 2, y: H - 4, "text-anchor": "middle", "font-size": 11});
  lx.textContent = "contact damping ratio"; e.appendChild(lx);
  const ly = svg("text", {x: 11, y: (P.t + H - P.b) / 2, "text-anchor": "middle", "font-size": 11,
                          transform: `rotate(-90 11 ${(P.t + H - P.b) / 2})`});
  ly.textContent = "time constant (ms)"; e.appendChild(ly);
  const title = svg("text", {x: P.l, y: 15, "font-size": 12, "font-weight": "bold"});
  title.textContent = `${controller}: success over the drawn contact`;
  e.appendChild(title);
  return e;
}

function renderGroups() {
  const box = document.getElementById("groups");
  for (const g of DATA.groups) {
    const sec = el("section", {class: "group", "data-group": g.name});
    if (g.name) sec.appendChild(el("h2", {}, "scenario " + g.name));
    if (g.set) sec.appendChild(el("div", {class: "note"}, g.set + (g.file ? " (" + g.file + ")" : "")));
    const tab = el("table", {class: "rates"});
    const head = el("tr");
    for (const h of ["controller", "runs", "successes", "success rate", "95 % Wilson interval", "failures by reason"])
      head.appendChild(el("th", {class: h === "controller" || h === "failures by reason" ? "text" : ""}, h));
    tab.appendChild(head);
    for (const c of g.controllers) {
      const tr = el("tr", {"data-controller": c.name});
      tr.appendChild(el("td", {class: "text"}, c.name));
      tr.appendChild(el("td", {}, String(c.runs)));
      tr.appendChild(el("td", {}, String(c.successes)));
      tr.appendChild(el("td", {}, pct(c.success_rate)));
      tr.appendChild(el("td", {}, pct(c.wilson95[0]) + " - " + pct(c.wilson95[1])));
      const f = Object.entries(c.failures).sort((a, b) => b[1] - a[1]).map(([k, n]) => k + " " + n).join(", ");
      tr.appendChild(el("td", {class: "text"}, f || "-"));
      tab.appendChild(tr);
    }
    sec.appendChild(tab);
    const maps = el("div", {class: "maps"});
    for (const c of g.controllers) {
      const rows = ROWS.filter(r => r[COL.scenario] === g.name && r[COL.controller] === c.name);
      maps.appendChild(outcomeMap(g, c.name, rows));
    }
    for (const c of g.controllers) {
      const rows = ROWS.filter(r => r[COL.scenario] === g.name && r[COL.controller] === c.name);
      if (rows.length && contactVaries(rows)) maps.appendChild(contactMap(g, c.name, rows));
    }
    sec.appendChild(maps);
    box.appendChild(sec);
  }
  const leg = el("div", {class: "legend note"});
  leg.innerHTML = "<span style='color:#2e7d32'>&#9679; success</span>" +
      reasons.map(r => `<span style='color:${reasonColor[r]}'>&#10005; ${escapeHtml(r)}</span>`).join("");
  box.appendChild(leg);
}

// The runs table.
const SHOWN = DATA.table_columns;
const LIMIT = 3000;  // rows drawn at once (filter or sort to reach the others)
const table = {sort: null, dir: 1, filters: {}, view: []};

function cellText(r, c) {
  const v = r[COL[c]];
  if (c === "success") return v ? "yes" : "no";
  if (v === null || v === undefined || v === "") return "";
  if (typeof v === "number" && !Number.isInteger(v)) return String(Number(v.toPrecision(6)));
  return String(v);
}

function renderTable() {
  let view = ROWS.filter(r => Object.entries(table.filters).every(([c, v]) => v === "" || String(r[COL[c]]) === v));
  if (table.sort !== null) {
    const k = COL[table.sort], d = table.dir;
    view = view.slice().sort((a, b) => {
      const x = a[k], y = b[k];
      if (typeof x === "number" && typeof y === "number") return d * (x - y);
      return d * String(x).localeCompare(String(y));
    });
  }
  table.view = view;
  const tb = document.querySelector("#runs tbody");
  tb.textContent = "";
  const frag = document.createDocumentFragment();
  for (const r of view.slice(0, LIMIT)) {
    const tr = el("tr", {class: r[COL.success] ? "" : "fail"});
    tr.dataset.key = rowKey(r);
    for (const c of SHOWN) {
      const td = el("td", {class: typeof r[COL[c]] === "number" ? "" : "text"});
      if (c === "command") td.appendChild(el("code", {}, r[COL.command]));
      else td.textContent = cellText(r, c);
      tr.appendChild(td);
    }
    frag.appendChild(tr);
  }
  tb.appendChild(frag);
  document.getElementById("shown").textContent =
      `${view.length} of ${ROWS.length} runs` + (view.length > LIMIT ? `, the first ${LIMIT} shown` : "");
  for (const th of document.querySelectorAll("#runs th")) {
    th.classList.toggle("asc", th.dataset.col === table.sort && table.dir > 0);
    th.classList.toggle("desc", th.dataset.col === table.sort && table.dir < 0);
  }
}

function rowKey(r) { return [r[COL.scenario], r[COL.run], r[COL.controller]].join("/"); }

function sortBy(col, dir) {
  if (dir === undefined) dir = table.sort === col ? -table.dir : 1;
  table.sort = col; table.dir = dir;
  renderTable();
}

function selectRun(r) {
  for (const k of Object.keys(table.filters)) table.filters[k] = "";
  for (const s of document.querySelectorAll("#filters select")) s.value = "";
  renderTable();
  let tr = document.querySelector(`#runs tbody tr[data-key="${CSS.escape(rowKey(r))}"]`);
  if (!tr) {  // beyond the drawn rows: filter down to it
    table.filters.controller = r[COL.controller];
    renderTable();
    tr = document.querySelector(`#runs tbody tr[data-key="${CSS.escape(rowKey(r))}"]`);
  }
  for (const s of document.querySelectorAll("#runs tr.selected")) s.classList.remove("selected");
  if (tr) { tr.classList.add("selected"); tr.scrollIntoView({block: "center"}); }
}

function renderFilters() {
  const box = document.getElementById("filters");
  const add = (col, label) => {
    const values = [...new Set(ROWS.map(r => String(r[COL[col]])))].sort();
    if (values.length < 2) return;
    const s = el("select", {"data-col": col});
    s.appendChild(el("option", {value: ""}, "all"));
    for (const v of values) s.appendChild(el("option", {value: v}, col === "success" ? (v === "true" ? "yes" : "no") : v));
    s.addEventListener("change", () => { table.filters[col] = s.value; renderTable(); });
    const l = el("label", {}, label + " ");
    l.appendChild(s);
    box.appendChild(l);
    table.filters[col] = "";
  };
  if (DATA.kind === "stress") add("scenario", "scenario");
  add("controller", "controller");
  add("success", "success");
  add("reason", "reason");
}

function renderHead() {
  const tr = el("tr");
  for (const c of SHOWN) {
    const th = el("th", {"data-col": c, class: c === "command" ? "text" : ""}, c);
    th.addEventListener("click", () => sortBy(c));
    tr.appendChild(th);
  }
  document.querySelector("#runs thead").appendChild(tr);
}

document.getElementById("title").textContent = DATA.title;
document.getElementById("meta").textContent = DATA.meta;
renderGroups();
renderFilters();
renderHead();
renderTable();

// For tests and scripts.
window.rcbfReport = {
  total: ROWS.length,
  shown: () => document.querySelectorAll("#runs tbody tr").length,
  sortBy: (col, dir) => sortBy(col, dir),
  column: col => table.view.slice(0, LIMIT).map(r => r[COL[col]]),
  filter: (col, value) => { table.filters[col] = value; renderTable(); },
  maps: () => Array.from(document.querySelectorAll("svg.map")).map(s => ({
    group: s.dataset.group, controller: s.dataset.controller,
    successes: s.querySelectorAll(".success").length, failures: s.querySelectorAll(".failure").length})),
  contactMaps: () => Array.from(document.querySelectorAll("svg.contact-map")).map(s => ({
    group: s.dataset.group, controller: s.dataset.controller,
    cells: Array.from(s.querySelectorAll("rect.cell")).map(c => [+c.dataset.successes, +c.dataset.runs])})),
  command: (scenario, run, controller) => {
    const r = ROWS.find(x => x[COL.scenario] === scenario && x[COL.run] === run && x[COL.controller] === controller);
    return r ? r[COL.command] : null;
  },
};
