// Reads a θ(t) CSV: a header row naming t_s and theta_rad (other columns are
// ignored), RFC 4180 quoting, an empty field as a missing angle. windbob's
// csv/kinematics.csv export has a run_id column: its rows are split by run.
"use strict";

function parseCsvLine(line) {
  const out = [];
  let cur = "", quoted = false, i = 0;
  while (i <= line.length) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') { cur += '"'; i += 2; continue; }
      if (c === '"') { quoted = false; i++; continue; }
      if (c === undefined) throw new Error("unterminated quote");
      cur += c; i++;
    } else if (c === '"') { quoted = true; i++; }
    else if (c === "," || c === undefined) { out.push(cur.trim()); cur = ""; i++; }
    else { cur += c; i++; }
  }
  return out;
}

// Returns {runs: Map(id -> {t_s: [], theta_rad: []})}; throws an Error whose
// message names the file, the line and the problem.
function parseThetaCsv(text, fileName) {
  const lines = text.split(/\r?\n/);
  const fail = (line, msg) => { throw new Error(`${fileName}: line ${line}: ${msg}`); };
  let first = 0;
  while (first < lines.length && lines[first].trim() === "") first++;
  if (first === lines.length) throw new Error(`${fileName}: the file is empty`);
  const header = parseCsvLine(lines[first]);
  const it = header.indexOf("t_s"), ith = header.indexOf("theta_rad"), irun = header.indexOf("run_id");
  if (it < 0 || ith < 0)
    fail(first + 1, `expected a header with columns t_s and theta_rad, found: ${header.join(", ")}`);
  const runs = new Map();
  for (let k = first + 1; k < lines.length; k++) {
    if (lines[k].trim() === "") continue;
    let f;
    try { f = parseCsvLine(lines[k]); } catch (e) { fail(k + 1, e.message); }
    if (f.length !== header.length) fail(k + 1, `${f.length} fields, the header has ${header.length}`);
    const t = Number(f[it]), th = f[ith] === "" ? NaN : Number(f[ith]);
    if (f[it] === "" || !Number.isFinite(t)) fail(k + 1, `t_s '${f[it]}' is not a number`);
    if (f[ith] !== "" && !Number.isFinite(th)) fail(k + 1, `theta_rad '${f[ith]}' is not a number`);
    const id = irun >= 0 ? f[irun] : "";
    if (!runs.has(id)) runs.set(id, { t_s: [], theta_rad: [] });
    const r = runs.get(id);
    if (r.t_s.length && t <= r.t_s[r.t_s.length - 1]) fail(k + 1, `t_s ${t} does not increase`);
    r.t_s.push(t); r.theta_rad.push(th);
  }
  if (runs.size === 0) throw new Error(`${fileName}: no data rows after the header`);
  for (const [id, r] of runs)
    if (r.t_s.length < 10) throw new Error(`${fileName}: run '${id}' has ${r.t_s.length} rows, at least 10 are needed`);
  return { runs };
}
