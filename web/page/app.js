// The simulator page: the sliders set a configuration, the model (WebAssembly,
// windbob's own C++) simulates it, and the canvases draw the result; the swing
// is replayed in real time. Query strings ?test=scenario and ?test=bench run
// the checks of web/test and write their numbers into the DOM.
"use strict";

const DEG = Math.PI / 180;
// Slider id -> [configuration key, slider value -> configuration value, inverse].
const MODEL_SLIDERS = {
  wind_m_s: ["wind_m_s", (v) => v, (v) => v],
  wind_dir_deg: ["wind_dir_deg", (v) => v, (v) => v],
  drag_coefficient: ["drag_coefficient", (v) => v, (v) => v],
  string_length_m: ["string_length_m", (v) => v, (v) => v],
  ball_mass_g: ["ball_mass_kg", (v) => v / 1000, (v) => v * 1000],
  ball_diameter_mm: ["ball_diameter_m", (v) => v / 1000, (v) => v * 1000],
  theta0_deg: ["theta0_deg", (v) => v, (v) => v],
  phi0_deg: ["phi0_deg", (v) => v, (v) => v],
  phi_dot0_rad_s: ["phi_dot0_rad_s", (v) => v, (v) => v],
  duration_s: ["duration_s", (v) => v, (v) => v],
};
const ESTIMATOR_SLIDERS = { noise_deg: 0.1, fps: 30, seed: 1 };
const COLORS = { theta: "#c74400", phi: "#0b63c5", sph: "#7a1fa2", truth: "#222",
                 equilibrium: "#9bbf3a", dynamic: "#e69f00", ekf: "#0b63c5" };

const $ = (id) => document.getElementById(id);
const fmt = (v, d) => (Number.isFinite(v) ? v.toFixed(d) : "–");

let M = null;         // the WebAssembly module
let cfg = null;       // the model configuration (page units, see web_api.cc)
let est = { ...ESTIMATOR_SLIDERS };
let sim = null, simDeg = null, thetaInPlane = null, der = null, estimates = null;
let cursor = 0, playing = true, lastFrameMs = null;
let dataRuns = null, dataName = "";

function check(result) {
  if (result && result.error) throw new Error(result.error);
  return result;
}

function showSlider(id, value) {
  const el = $(id);
  el.value = value;
  const out = document.querySelector(`output[for="${id}"]`);
  const step = parseFloat(el.step);
  out.textContent = (+value).toFixed(step < 0.01 ? 3 : step < 0.1 ? 2 : step < 1 ? 1 : 0);
}

function syncSliders() {
  for (const [id, [key, , toSlider]] of Object.entries(MODEL_SLIDERS)) showSlider(id, toSlider(cfg[key]));
  for (const id of Object.keys(ESTIMATOR_SLIDERS)) showSlider(id, est[id]);
}

function applyPreset(name) {
  cfg = check(M.presetConfig(name));
  cfg.theta_dot0_rad_s = cfg.theta_dot0_rad_s || 0;
  syncSliders();
}

function spherical() { return $("form-spherical").checked; }

function recompute() {
  sim = check(M.simulate({ ...cfg, spherical: spherical() }));
  thetaInPlane = new Float64Array(sim.t_s.length);
  for (let i = 0; i < thetaInPlane.length; i++) thetaInPlane[i] = Math.atan2(sim.x_m[i], -sim.z_m[i]);
  simDeg = { theta: sim.theta_rad.map((v) => v / DEG), phi: sim.phi_rad.map((v) => v / DEG) };
  if (spherical()) {
    simDeg.sph_theta = sim.spherical_theta_rad.map((v) => v / DEG);
    simDeg.sph_phi = sim.spherical_phi_rad.map((v) => v / DEG);
  }
  simDeg.theta_range = finiteRange([simDeg.theta], 0.08);
  der = check(M.derived(cfg, cfg.wind_m_s));
  cursor = Math.min(cursor, sim.t_s.length - 1);
  $("slack").textContent = sim.slack_steps > 0
    ? `The string went slack at t = ${sim.first_slack_t_s.toFixed(3)} s: the model keeps it taut, so the motion after that is not physical.`
    : "";
  updateFormNote();
  drawEquilibrium();
  fillFrequencyTable();
  recomputeEstimators();
}

// A dragged slider fires many input events per frame: recompute once per frame.
let recomputePending = false;
function scheduleRecompute() {
  if (recomputePending) return;
  recomputePending = true;
  requestAnimationFrame(() => { recomputePending = false; recompute(); if (!playing) drawFrame(); });
}

function updateFormNote() {
  if (!spherical()) {
    $("form-note").textContent = "The Cartesian form p̈ = (I − n nᵀ) F/m − |ṗ|²/L n has no special point; the pipeline simulates with it.";
    return;
  }
  const bad = sim.spherical_non_finite_t_s;
  let maxDiff = 0;
  const n = bad >= 0 ? Math.round(bad * cfg.sample_rate_hz) : sim.t_s.length;
  for (let i = 0; i < n; i++) maxDiff = Math.max(maxDiff, Math.abs(sim.spherical_theta_rad[i] - sim.theta_rad[i]));
  $("form-note").textContent = bad >= 0
    ? `Spherical form: the solution stops being finite at t = ${bad.toFixed(2)} s. Its φ equation divides by sin θ, which is 0 at the pole θ = 0 (hanging straight down), where φ has no meaning. Up to then it differed from the Cartesian form by at most ${(maxDiff / DEG).toExponential(2)}°.`
    : `Spherical form (dashed): largest difference from the Cartesian form ${(maxDiff / DEG).toExponential(2)}°. Start at θ₀ = 0, or pass close to the pole, to see it break down.`;
}

function drawAngles() {
  const t = sim.t_s, n = cursor + 1, tEnd = t[t.length - 1];
  const theta = [{ x: t, y: simDeg.theta, n, color: COLORS.theta, label: "θ, Cartesian form" }];
  const phi = [{ x: t, y: simDeg.phi, n, color: COLORS.phi, label: "φ, Cartesian form" }];
  if (spherical()) {
    theta.push({ x: t, y: simDeg.sph_theta, n, color: COLORS.sph, dash: [5, 4], label: "θ, spherical form" });
    phi.push({ x: t, y: simDeg.sph_phi, n, color: COLORS.sph, dash: [5, 4], label: "φ, spherical form" });
  }
  // Axes fixed for the whole run, so the trace grows into them.
  drawPlot($("angles"), { x: [0, tEnd], y: simDeg.theta_range, xlabel: "t (s)", ylabel: "θ (°)", series: theta, cursor_x: t[cursor] });
  drawPlot($("azimuth"), { x: [0, tEnd], y: [-180, 180], xlabel: "t (s)", ylabel: "φ (°)", series: phi, cursor_x: t[cursor] });
}

function drawEquilibrium() {
  const wmax = Math.max(10, cfg.wind_m_s * 1.2);
  const c = check(M.equilibriumCurve(cfg, wmax, 200));
  drawPlot($("equilibrium"), {
    x: [0, wmax], y: [0, 90], xlabel: "wind W (m/s)", ylabel: "θ_eq (°)",
    series: [{ x: c.wind_m_s, y: c.theta_eq_rad.map((v) => v / DEG), color: COLORS.theta, label: "tan θ_eq = c W²/(m g)" }],
    points: [{ x: cfg.wind_m_s, y: der.theta_eq_rad / DEG, color: COLORS.truth }],
  });
}

function fillFrequencyTable() {
  const m = measureSwing(sim.t_s, thetaInPlane, der.theta_eq_full_rad);
  const last = thetaInPlane[thetaInPlane.length - 1];
  const rows = [
    ["equilibrium angle θ_eq (°)", fmt(der.theta_eq_rad / DEG, 3), `${fmt(last / DEG, 3)} (at the end)`],
    ["natural frequency ω₀ = √(g / (L cos θ_eq)) (rad/s)", fmt(der.omega0_rad_s, 4), ""],
    ["still air √(g/L) (rad/s)", fmt(der.omega_still_rad_s, 4), ""],
    ["decay rate σ = (c/2m) W (1 + cos² θ_eq) (1/s)", fmt(der.sigma_1_s, 4), m ? fmt(m.sigma_1_s, 4) : "no swing"],
    ["damped frequency ω_d = √(ω₀² − σ²) (rad/s)", fmt(der.omega_d_rad_s, 4), m ? fmt(m.omega_d_rad_s, 4) : "no swing"],
    ["Reynolds number Re = ρ W D / μ", fmt(der.reynolds, 0), ""],
    ["sphere C_d at that Re (correlation)", fmt(der.cd_correlation, 3), ""],
  ];
  $("freq").querySelector("tbody").innerHTML = rows.map((r) => `<tr><td>${r[0]}</td><td>${r[1]}</td><td>${r[2]}</td></tr>`).join("");
}

function windowText(r) {
  if (!r.window_ok) return "the record is shorter than 10 s: no window mean";
  const f = (k, name) => `${name} ${fmt(r[k + "_window"].mean_m_s, 3)} ± ${fmt(r[k + "_window"].std_m_s, 3)} m/s`;
  return "Mean ± std over the last 10 s: " + [f("equilibrium", "equilibrium"), f("dynamic", "dynamic"), f("ekf", "EKF")].join(", ");
}

function drawEstimates(canvas, r, truth) {
  const top = Math.max(1, 2 * Math.abs(truth || 0), Math.abs(r.ekf_window ? r.ekf_window.mean_m_s : 0) * 1.5);
  const series = [
    { x: r.t_s, y: r.equilibrium_m_s, color: COLORS.equilibrium, width: 1, label: "equilibrium" },
    { x: r.t_s, y: r.dynamic_m_s, color: COLORS.dynamic, width: 1, label: "dynamic" },
    { x: r.t_s, y: r.ekf_m_s, color: COLORS.ekf, width: 2, label: "EKF" },
  ];
  if (truth !== undefined) series.push({ x: [r.t_s[0], r.t_s[r.t_s.length - 1]], y: [truth, truth], color: COLORS.truth, dash: [6, 4], label: "true wind" });
  drawPlot(canvas, { x: [r.t_s[0], r.t_s[r.t_s.length - 1]], y: [-0.25 * top, top], xlabel: "t (s)", ylabel: "wind (m/s)", series });
}

function recomputeEstimators() {
  estimates = check(M.estimatorsOnSimulation(cfg, est.noise_deg, est.fps, est.seed));
  // The wind along x, which the planar estimators read.
  const truth = cfg.wind_m_s * Math.cos(cfg.wind_dir_deg * DEG);
  drawEstimates($("estimates"), estimates, truth);
  $("est-summary").textContent = `True wind along x ${fmt(truth, 3)} m/s. ${windowText(estimates)}.`;
}

function drawFrame() {
  drawAngles();
  drawView3d($("view3d"), sim, cursor, cfg.wind_dir_deg);
}

function animate(nowMs) {
  if (playing && sim) {
    if (lastFrameMs !== null) {
      const dt = (nowMs - lastFrameMs) / 1000;
      cursor = Math.min(sim.t_s.length - 1, cursor + Math.max(1, Math.round(dt * cfg.sample_rate_hz)));
      if (cursor === sim.t_s.length - 1) setPlaying(false);
    }
    lastFrameMs = nowMs;
    drawFrame();
  }
  requestAnimationFrame(animate);
}

function setPlaying(p) {
  playing = p;
  lastFrameMs = null;
  $("play").textContent = p ? "Pause" : "Play";
  $("play").setAttribute("aria-pressed", String(p));
  if (!p && sim) drawFrame();
}

// --- Bring your own data ---------------------------------------------------
function loadCsv(file) {
  $("data-error").textContent = "";
  return file.text().then((text) => {
    try {
      dataRuns = parseThetaCsv(text, file.name).runs;
      dataName = file.name;
    } catch (e) { dataRuns = null; $("data-error").textContent = e.message; return; }
    const sel = $("run-select");
    sel.innerHTML = [...dataRuns.keys()].map((id) => `<option value="${id}">${id || "(the only run)"}</option>`).join("");
    $("run-row").hidden = false;
    analyseData();
  });
}

function selectedRun() { return dataRuns.get($("run-select").value); }

function analyseData() {
  if (!dataRuns) return;
  const run = selectedRun();
  const r = M.estimatorsOnData(cfg, run.t_s, run.theta_rad);
  if (r.error) { $("data-error").textContent = `${dataName}: ${r.error}`; return; }
  $("data-figure").hidden = false;
  drawEstimates($("data-plot"), r, undefined);
  $("data-summary").textContent = `${run.t_s.length} samples, angle noise ${fmt(r.ekf_noise_rad / DEG, 4)}° (${r.ekf_noise_source}). ${windowText(r)}.`;
}

function fitCdToData() {
  if (!dataRuns) return;
  const run = selectedRun();
  const f = M.fitCd(cfg, run.t_s, run.theta_rad);
  if (f.error) { $("data-error").textContent = `${dataName}: ${f.error}`; return; }
  $("data-summary").textContent = `Fitted C_d = ${fmt(f.drag_coefficient, 4)} (RMS misfit ${fmt(f.rms_rad / DEG, 4)}°, ${f.evaluations} simulations); the C_d slider now uses it.`;
  cfg.drag_coefficient = f.drag_coefficient;
  showSlider("drag_coefficient", f.drag_coefficient);
  recompute();
}

// --- Test hooks (web/test) --------------------------------------------------
function writeTestOutput(id, attrs, text) {
  const pre = document.createElement("pre");
  pre.id = id;
  for (const [k, v] of Object.entries(attrs)) pre.setAttribute("data-" + k, String(v));
  pre.textContent = text;
  document.body.appendChild(pre);
}

// Every preset as the page runs it: preset -> configuration -> simulate.
function testScenarios() {
  for (const name of M.presetNames()) {
    applyPreset(name);
    const s = check(M.simulate({ ...cfg, spherical: false }));
    writeTestOutput("test-scenario-" + name, { preset: name, n: s.theta_rad.length },
                    Array.from(s.theta_rad, (v) => v.toPrecision(17)).join("\n"));
  }
  // The CSV path on fig7 written as windbob's csv/kinematics.csv export: two
  // runs, a frame without a ball (empty θ), the user's run second.
  applyPreset("fig7");
  const s = check(M.simulate({ ...cfg, spherical: false }));
  const rows = ["run_id,frame,t_s,theta_rad,theta_dot_rad_s,theta_ddot_rad_s2,phi_rad"];
  for (let i = 0; i < 20; i++) rows.push(`free,${i},${i / 30},0.5,,,`);
  for (let i = 0; i < s.t_s.length; i++) {
    const theta = i === 1234 ? "" : Math.atan2(s.x_m[i], -s.z_m[i]).toPrecision(17);
    rows.push(`"t50",${i},${s.t_s[i].toPrecision(17)},${theta},,,`);
  }
  const run = parseThetaCsv(rows.join("\n") + "\n", "kinematics.csv").runs.get("t50");
  const r = check(M.estimatorsOnData(cfg, run.t_s, run.theta_rad));
  writeTestOutput("test-data", { "equilibrium-mean": r.equilibrium_window.mean_m_s, "ekf-mean": r.ekf_window.mean_m_s, n: run.t_s.length }, "");
  // The same file through the page's own drop handler (the run chosen second).
  const dropped = loadCsv(new File([rows.join("\n") + "\n"], "kinematics.csv")).then(() => {
    $("run-select").value = "t50";
    analyseData();
  });
  // C_d from the first 15 s of the free swing (large_swing, C_d 0.45) at 30 fps.
  applyPreset("large_swing");
  const f = check(M.simulate({ ...cfg, spherical: false }));
  const t = [], th = [];
  for (let i = 0; i < f.t_s.length && f.t_s[i] <= 15; i += 3) { t.push(f.t_s[i]); th.push(Math.atan2(f.x_m[i], -f.z_m[i])); }
  const fit = check(M.fitCd({ ...cfg, drag_coefficient: 1.0 }, t, th));
  writeTestOutput("test-cd-fit", { cd: fit.drag_coefficient, "rms-rad": fit.rms_rad, evaluations: fit.evaluations }, "");
  return dropped;
}

// Frame time: N replayed frames (the animated canvases) and full recomputes.
function testBench() {
  const frames = 300, recomputes = 5;
  let t0 = performance.now();
  for (let k = 0; k < recomputes; k++) recompute();
  const recomputeMs = (performance.now() - t0) / recomputes;
  t0 = performance.now();
  for (let k = 0; k < frames; k++) { cursor = (k * 5) % sim.t_s.length; drawFrame(); }
  const frameMs = (performance.now() - t0) / frames;
  t0 = performance.now();
  for (let k = 0; k < recomputes; k++) check(M.simulate({ ...cfg, spherical: false }));
  const simMs = (performance.now() - t0) / recomputes;
  writeTestOutput("test-bench", { "frame-ms": frameMs.toFixed(3), "recompute-ms": recomputeMs.toFixed(2),
                                  "simulate-ms": simMs.toFixed(2), frames, samples: sim.t_s.length,
                                  preset: cfg.name }, "");
}

async function main() {
  M = await createWindbobModel();
  const sel = $("preset");
  sel.innerHTML = M.presetNames().map((n) => `<option value="${n}">${n}</option>`).join("");
  const params = new URLSearchParams(location.search);
  const test = params.get("test");
  sel.value = params.get("preset") || "out_of_plane_wind";
  if (params.get("form") === "spherical") $("form-spherical").checked = true;
  // Any slider by its id, e.g. ?preset=fig7&wind_m_s=2&noise_deg=0.3: a link
  // that opens the page on one set-up (for a worksheet).
  const fromQuery = () => {
    for (const [id, [key, toCfg]] of Object.entries(MODEL_SLIDERS))
      if (params.has(id)) cfg[key] = toCfg(parseFloat(params.get(id)));
    for (const id of Object.keys(ESTIMATOR_SLIDERS)) if (params.has(id)) est[id] = parseFloat(params.get(id));
    syncSliders();
  };
  applyPreset(sel.value);
  if (test === "scenario") { await testScenarios(); document.body.setAttribute("data-test-done", "1"); return; }

  for (const id of Object.keys(MODEL_SLIDERS)) {
    $(id).addEventListener("input", (e) => {
      const [key, toCfg] = MODEL_SLIDERS[id];
      cfg[key] = toCfg(parseFloat(e.target.value));
      showSlider(id, e.target.value);
      scheduleRecompute();
    });
  }
  for (const id of Object.keys(ESTIMATOR_SLIDERS)) {
    $(id).addEventListener("input", (e) => {
      est[id] = parseFloat(e.target.value);
      showSlider(id, e.target.value);
      recomputeEstimators();
    });
  }
  sel.addEventListener("change", () => { applyPreset(sel.value); cursor = 0; recompute(); setPlaying(true); });
  for (const r of document.querySelectorAll('input[name="form"]')) r.addEventListener("change", () => { recompute(); drawFrame(); });
  $("play").addEventListener("click", () => setPlaying(!playing));
  $("restart").addEventListener("click", () => { cursor = 0; setPlaying(true); });
  const drop = $("drop");
  drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => { e.preventDefault(); drop.classList.remove("over"); if (e.dataTransfer.files[0]) loadCsv(e.dataTransfer.files[0]); });
  drop.addEventListener("keydown", (e) => { if (e.key === "Enter" || e.key === " ") { e.preventDefault(); $("csv-file").click(); } });
  $("csv-file").addEventListener("change", (e) => { if (e.target.files[0]) loadCsv(e.target.files[0]); });
  $("run-select").addEventListener("change", analyseData);
  $("fit-cd").addEventListener("click", fitCdToData);
  window.addEventListener("resize", () => { drawEquilibrium(); recomputeEstimators(); drawFrame(); });

  fromQuery();
  recompute();
  if (test === "bench") { testBench(); document.body.setAttribute("data-test-done", "1"); return; }
  if (params.has("t")) { cursor = Math.round(parseFloat(params.get("t")) * cfg.sample_rate_hz); setPlaying(false); }
  requestAnimationFrame(animate);
}

main().catch((e) => {
  document.body.setAttribute("data-error", e.message);
  const p = document.createElement("p");
  p.className = "warn"; p.setAttribute("role", "alert");
  p.textContent = "The simulator failed to start: " + e.message;
  document.body.prepend(p);
});
