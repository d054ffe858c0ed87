// The damped frequency and decay rate measured on a simulated swing, to set
// beside the closed forms: successive maxima of δθ = θ − θ_eq give the period
// (ω_d = 2π / mean period) and the envelope's decay (σ = mean ln(A_i / A_{i+1}) / T).
"use strict";

function measureSwing(t, theta, thetaEq) {
  const peaks = [];
  for (let i = 1; i + 1 < theta.length; i++) {
    const d = theta[i] - thetaEq;
    if (theta[i] > theta[i - 1] && theta[i] >= theta[i + 1] && d > 1e-7) {
      // Parabola through the three samples: the peak between the samples.
      const y0 = theta[i - 1], y1 = theta[i], y2 = theta[i + 1], den = y0 - 2 * y1 + y2;
      const off = den !== 0 ? 0.5 * (y0 - y2) / den : 0, dt = t[i + 1] - t[i];
      peaks.push({ t: t[i] + off * dt, a: y1 - 0.25 * (y0 - y2) * off - thetaEq });
    }
  }
  if (peaks.length < 3) return null;
  let periods = 0, decay = 0;
  for (let i = 1; i < peaks.length; i++) {
    periods += peaks[i].t - peaks[i - 1].t;
    decay += Math.log(peaks[i - 1].a / peaks[i].a);
  }
  const T = periods / (peaks.length - 1);
  return { omega_d_rad_s: 2 * Math.PI / T, sigma_1_s: decay / (peaks.length - 1) / T, peaks: peaks.length };
}
