// The page's θ(t) CSV reader (web/page/csv.js) in node, on hand-written inputs
// whose content is known: windbob's kinematics export (split by run, NULL as a
// missing angle, quoted fields), a plain two-column file, and bad files, whose
// errors must name the file, the line and the problem.
// Usage: node csv_test.js
"use strict";
const fs = require("fs");
const path = require("path");
const vm = require("vm");
vm.runInThisContext(fs.readFileSync(path.join(__dirname, "../page/csv.js"), "utf8"));

let failures = 0;
const check = (ok, what) => { console.log(`${ok ? "ok  " : "FAIL"} ${what}`); if (!ok) failures++; };
const rows = (n, f) => Array.from({ length: n }, (_, i) => f(i)).join("\n");

// windbob's csv/kinematics.csv: run_id, frame, t_s, theta_rad, ... (NULL empty).
const export_ = "run_id,frame,t_s,theta_rad,theta_dot_rad_s,theta_ddot_rad_s2,phi_rad\n" +
  rows(12, (i) => `free,${i},${i * 0.1},${i === 3 ? "" : 0.01 * i},,,`) + "\n" +
  rows(11, (i) => `"t 50, windy",${i},${i / 30},${-0.5 + i * 1e-3},0,0,`) + "\n";
const e = parseThetaCsv(export_, "kinematics.csv");
check(e.runs.size === 2, `two runs in the export (${[...e.runs.keys()].join(" | ")})`);
const free = e.runs.get("free"), windy = e.runs.get("t 50, windy");
check(free && free.t_s.length === 12 && Number.isNaN(free.theta_rad[3]) && free.theta_rad[4] === 0.04,
      "run free: 12 rows, an empty θ read as missing, values as written");
check(windy && windy.t_s.length === 11 && windy.t_s[10] === 10 / 30 && windy.theta_rad[0] === -0.5,
      "a quoted run id with a comma keeps its rows together");

const plain = parseThetaCsv("t_s,theta_rad\r\n" + rows(10, (i) => `${i},${Math.sin(i)}`) + "\r\n", "mine.csv");
check(plain.runs.size === 1 && plain.runs.get("").theta_rad[7] === Math.sin(7), "two columns, CRLF lines");

const bad = [
  ["time,angle\n1,2\n", /bad\.csv: line 1: expected a header with columns t_s and theta_rad, found: time, angle/],
  ["t_s,theta_rad\n" + rows(12, (i) => (i === 5 ? "0.5,abc" : `${i},0`)), /bad\.csv: line 7: theta_rad 'abc' is not a number/],
  ["t_s,theta_rad\n" + rows(12, (i) => (i === 6 ? "2,0" : `${i},0`)), /bad\.csv: line 8: t_s 2 does not increase/],
  ["t_s,theta_rad\n" + rows(12, (i) => (i === 2 ? "2,0,9" : `${i},0`)), /bad\.csv: line 4: 3 fields, the header has 2/],
  ["t_s,theta_rad\n0,\"0.1\n", /bad\.csv: line 2: unterminated quote/],
  ["t_s,theta_rad\n0,0\n1,0\n", /bad\.csv: run '' has 2 rows, at least 10 are needed/],
  ["\n\n", /bad\.csv: the file is empty/],
];
for (const [text, want] of bad) {
  let msg = "no error";
  try { parseThetaCsv(text, "bad.csv"); } catch (err) { msg = err.message; }
  check(want.test(msg), `bad input gives "${msg}"`);
}
process.exit(failures ? 1 : 0);
