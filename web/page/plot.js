// Line plots on a 2-D canvas: axes with round ticks, several series, a cursor.
"use strict";

// Sizes the canvas's pixels to its CSS box (sharp on high-density screens) and
// returns the context in CSS pixels.
function setupCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 600, h = canvas.clientHeight || 280;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, w, h };
}

function niceStep(span, target) {
  const raw = span / target, mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const r = raw / mag;
  return (r < 1.5 ? 1 : r < 3 ? 2 : r < 7 ? 5 : 10) * mag;
}

function finiteRange(arrays, pad) {
  let lo = Infinity, hi = -Infinity;
  for (const a of arrays) for (const v of a) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
  const p = (hi - lo) * (pad || 0.05);
  return [lo - p, hi + p];
}

// spec: {x: [lo, hi], y: [lo, hi], xlabel, ylabel, series: [{x, y, color, n, dash, label}],
//        cursor_x, points: [{x, y, color}]}
function drawPlot(canvas, spec) {
  const { ctx, w, h } = setupCanvas(canvas);
  const m = { l: 56, r: 10, t: 10, b: 38 };
  const pw = w - m.l - m.r, ph = h - m.t - m.b;
  const [x0, x1] = spec.x, [y0, y1] = spec.y;
  const X = (v) => m.l + (v - x0) / (x1 - x0) * pw;
  const Y = (v) => m.t + (1 - (v - y0) / (y1 - y0)) * ph;
  ctx.font = "12px system-ui, sans-serif";
  ctx.strokeStyle = "#ddd"; ctx.fillStyle = "#444"; ctx.lineWidth = 1;
  const xs = niceStep(x1 - x0, Math.max(3, pw / 90)), ys = niceStep(y1 - y0, Math.max(3, ph / 45));
  ctx.textAlign = "center"; ctx.textBaseline = "top";
  for (let v = Math.ceil(x0 / xs) * xs; v <= x1 + 1e-12; v += xs) {
    ctx.beginPath(); ctx.moveTo(X(v), m.t); ctx.lineTo(X(v), m.t + ph); ctx.stroke();
    ctx.fillText(+v.toPrecision(6) + "", X(v), m.t + ph + 4);
  }
  ctx.textAlign = "right"; ctx.textBaseline = "middle";
  for (let v = Math.ceil(y0 / ys) * ys; v <= y1 + 1e-12; v += ys) {
    ctx.beginPath(); ctx.moveTo(m.l, Y(v)); ctx.lineTo(m.l + pw, Y(v)); ctx.stroke();
    ctx.fillText(+v.toPrecision(6) + "", m.l - 4, Y(v));
  }
  ctx.textAlign = "center"; ctx.textBaseline = "bottom";
  ctx.fillText(spec.xlabel || "", m.l + pw / 2, h - 2);
  ctx.save(); ctx.translate(12, m.t + ph / 2); ctx.rotate(-Math.PI / 2);
  ctx.textBaseline = "middle"; ctx.fillText(spec.ylabel || "", 0, 0); ctx.restore();
  ctx.save();
  ctx.beginPath(); ctx.rect(m.l, m.t, pw, ph); ctx.clip();
  for (const s of spec.series) {
    const n = s.n === undefined ? s.x.length : s.n;
    ctx.strokeStyle = s.color; ctx.lineWidth = s.width || 1.5; ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    let pen = false;
    for (let i = 0; i < n; i++) {
      const a = s.x[i], b = s.y[i];
      if (!Number.isFinite(a) || !Number.isFinite(b)) { pen = false; continue; }
      if (pen) ctx.lineTo(X(a), Y(b)); else { ctx.moveTo(X(a), Y(b)); pen = true; }
    }
    ctx.stroke();
  }
  ctx.setLineDash([]);
  if (spec.cursor_x !== undefined) {
    ctx.strokeStyle = "#999"; ctx.beginPath();
    ctx.moveTo(X(spec.cursor_x), m.t); ctx.lineTo(X(spec.cursor_x), m.t + ph); ctx.stroke();
  }
  for (const p of spec.points || []) {
    ctx.fillStyle = p.color; ctx.beginPath(); ctx.arc(X(p.x), Y(p.y), 5, 0, 2 * Math.PI); ctx.fill();
  }
  ctx.restore();
  // Legend, top right.
  let ly = m.t + 6;
  ctx.textAlign = "right"; ctx.textBaseline = "top";
  for (const s of spec.series) {
    if (!s.label) continue;
    ctx.fillStyle = s.color; ctx.fillRect(m.l + pw - 14, ly + 5, 10, 3);
    ctx.fillStyle = "#222"; ctx.fillText(s.label, m.l + pw - 18, ly);
    ly += 16;
  }
}
