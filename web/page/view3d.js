// A simple 3-D view of the ball's path: an oblique projection (x downwind to
// the right, z up, y into the page drawn up and to the right), the pivot, the
// string to the ball, the path so far, and the wind direction.
"use strict";

function drawView3d(canvas, sim, index, windDirDeg) {
  const { ctx, w, h } = setupCanvas(canvas);
  const L = sim.length_m;
  const scale = Math.min(w / (2.4 * L), h / (1.35 * L));
  const cx = w / 2, cy = h * 0.06;
  const k = 0.45, a = Math.PI / 6;  // depth foreshortening and angle
  const P = (x, y, z) => [cx + scale * (x + k * y * Math.cos(a)), cy - scale * (z + k * y * Math.sin(a))];
  // The floor circle at the rest height and the vertical, for depth cues.
  ctx.strokeStyle = "#ddd"; ctx.lineWidth = 1; ctx.beginPath();
  for (let i = 0; i <= 64; i++) {
    const t = (i / 64) * 2 * Math.PI, [u, v] = P(L * Math.cos(t), L * Math.sin(t), -L);
    if (i) ctx.lineTo(u, v); else ctx.moveTo(u, v);
  }
  ctx.stroke();
  let [u0, v0] = P(0, 0, 0), [u1, v1] = P(0, 0, -L);
  ctx.setLineDash([4, 4]); ctx.beginPath(); ctx.moveTo(u0, v0); ctx.lineTo(u1, v1); ctx.stroke(); ctx.setLineDash([]);
  // Wind arrow in the floor plane.
  const d = windDirDeg * Math.PI / 180;
  const [a0, b0] = P(-1.2 * L * Math.cos(d), -1.2 * L * Math.sin(d), -L), [a1, b1] = P(-0.7 * L * Math.cos(d), -0.7 * L * Math.sin(d), -L);
  ctx.strokeStyle = "#0b63c5"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(a0, b0); ctx.lineTo(a1, b1); ctx.stroke();
  ctx.beginPath(); ctx.arc(a1, b1, 3, 0, 2 * Math.PI); ctx.fill();
  // The path so far, fading with age: a few strokes of one shade each, as one
  // stroke per segment costs most of a frame.
  ctx.lineWidth = 1.2;
  const start = Math.max(0, index - 2000), chunks = 12;
  for (let c = 0; c < chunks; c++) {
    const i0 = start + Math.floor((index - start) * c / chunks), i1 = start + Math.floor((index - start) * (c + 1) / chunks);
    if (i1 <= i0) continue;
    ctx.strokeStyle = `rgba(200,80,0,${0.15 + 0.85 * (c + 1) / chunks})`;
    ctx.beginPath();
    for (let i = i0; i <= i1; i++) {
      const [p, q] = P(sim.x_m[i], sim.y_m[i], sim.z_m[i]);
      if (i === i0) ctx.moveTo(p, q); else ctx.lineTo(p, q);
    }
    ctx.stroke();
  }
  const [bx, by] = P(sim.x_m[index], sim.y_m[index], sim.z_m[index]);
  ctx.strokeStyle = "#333"; ctx.lineWidth = 1; ctx.beginPath(); ctx.moveTo(u0, v0); ctx.lineTo(bx, by); ctx.stroke();
  ctx.fillStyle = "#f60"; ctx.beginPath(); ctx.arc(bx, by, 7, 0, 2 * Math.PI); ctx.fill();
  ctx.fillStyle = "#333"; ctx.fillRect(u0 - 8, v0 - 3, 16, 3);
  ctx.font = "12px system-ui, sans-serif"; ctx.textAlign = "left"; ctx.textBaseline = "top";
  ctx.fillText(`t = ${sim.t_s[index].toFixed(2)} s`, 8, 8);
}
