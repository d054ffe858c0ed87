// Reads the DOM the page wrote under ?test=scenario and checks it against
// independent oracles: windbob-simulate's θ for the same preset (to 1e-9 rad),
// the known wind of the fig7 preset read back through the page's CSV path,
// and a <label for> for every control.
// Usage: node check_page.js DOM.html WINDBOB_SIMULATE
"use strict";
const fs = require("fs");
const { execFileSync } = require("child_process");

const [domPath, simulate] = process.argv.slice(2);
const dom = fs.readFileSync(domPath, "utf8");
let failures = 0;
const fail = (msg) => { console.log("FAIL " + msg); failures++; };

if (!dom.includes('data-test-done="1"')) {
  const err = /data-error="([^"]*)"/.exec(dom);
  console.log("FAIL the page's test hook did not finish" + (err ? ": " + err[1] : "") +
              "; DOM starts: " + dom.slice(0, 300));
  process.exit(1);
}

const presets = execFileSync(simulate, ["--list-presets"], { encoding: "utf8" }).trim().split("\n");
if (presets.length < 5) fail(`windbob-simulate lists ${presets.length} presets`);
for (const name of presets) {
  const m = new RegExp(`<pre id="test-scenario-${name}"[^>]*data-n="(\\d+)"[^>]*>([^<]*)</pre>`).exec(dom);
  if (!m) { fail(`${name}: the page wrote no samples`); continue; }
  const page = m[2].trim().split("\n").map(Number);
  const csv = execFileSync(simulate, ["--preset", name], { encoding: "utf8", maxBuffer: 1 << 26 }).trim().split("\n");
  const col = csv[0].split(",").indexOf("theta_rad");
  const native = csv.slice(1).map((line) => Number(line.split(",")[col]));
  if (page.length !== native.length) { fail(`${name}: ${page.length} samples on the page, ${native.length} from windbob-simulate`); continue; }
  let worst = 0, at = 0;
  for (let i = 0; i < page.length; i++) {
    const d = Math.abs(page[i] - native[i]);
    if (!(d <= worst)) { worst = d; at = i; }
  }
  // windbob-simulate prints 10 significant digits: up to 5e-10 of rounding.
  const ok = worst <= 1e-9;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}: ${page.length} θ samples, max |page − windbob-simulate| = ${worst.toExponential(2)} rad (sample ${at})`);
  if (!ok) failures++;
}

// The CSV path: fig7 (wind 4.35 m/s, settled after 20 s) in windbob's export format.
const d = /<pre id="test-data"[^>]*data-equilibrium-mean="([^"]+)"[^>]*data-ekf-mean="([^"]+)"/.exec(dom);
if (!d) fail("the page wrote no test-data result");
else {
  for (const [method, v] of [["equilibrium", +d[1]], ["ekf", +d[2]]]) {
    const ok = Math.abs(v - 4.35) < 0.01;
    console.log(`${ok ? "ok  " : "FAIL"} CSV of fig7: ${method} mean over the last 10 s ${v} m/s (true 4.35)`);
    if (!ok) failures++;
  }
}

// The same file dropped on the page: the text it shows the user.
const shown = /id="data-summary"[^>]*>([^<]*)</.exec(dom);
const okShown = shown && /Mean ± std over the last 10 s: equilibrium 4\.350 ± [0-9.]+ m\/s, dynamic 4\.35\d ± [0-9.]+ m\/s, EKF 4\.350 ±/.test(shown[1]);
console.log(`${okShown ? "ok  " : "FAIL"} the dropped CSV shows: ${shown ? shown[1] : "nothing"}`);
if (!okShown) failures++;

// The C_d fit on a simulated free swing whose C_d is known (0.45).
const c = /<pre id="test-cd-fit"[^>]*data-cd="([^"]+)"[^>]*data-rms-rad="([^"]+)"/.exec(dom);
if (!c) fail("the page wrote no test-cd-fit result");
else {
  const ok = Math.abs(+c[1] - 0.45) < 1e-3;
  console.log(`${ok ? "ok  " : "FAIL"} C_d fitted to the large_swing free swing: ${c[1]} (true 0.45, RMS ${(+c[2]).toExponential(2)} rad)`);
  if (!ok) failures++;
}

// Accessibility: every input and select has a <label for> (the file input too).
const ids = [...dom.matchAll(/<(?:input|select)\b[^>]*\bid="([^"]+)"/g)].map((m) => m[1]);
const ranges = [...dom.matchAll(/<input\b[^>]*type="range"[^>]*>/g)].length;
const labelled = new Set([...dom.matchAll(/<label\b[^>]*\bfor="([^"]+)"/g)].map((m) => m[1]));
const missing = ids.filter((id) => !labelled.has(id));
if (ranges < 13) fail(`only ${ranges} sliders on the page`);
if (missing.length) fail(`controls without a <label for>: ${missing.join(", ")}`);
else console.log(`ok   ${ids.length} controls (${ranges} sliders), each with a <label for>`);

process.exit(failures ? 1 : 0);
