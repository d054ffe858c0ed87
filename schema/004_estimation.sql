-- windbob store, version 4: wind estimation. windbob-estimate writes `estimate`
-- (every method's wind at every frame) and `estimate_info` (what it used);
-- windbob-summarize writes the anemometer readings it parsed, `summary` (last
-- window per run and method beside the anemometer) and `calibration` (the
-- throttle → wind line per method).

CREATE TABLE anemometer_source (
  run_id     TEXT PRIMARY KEY REFERENCES run (run_id) ON DELETE CASCADE,
  log_path   TEXT,              -- NULL for a single manifest reading
  unit       TEXT NOT NULL,     -- as the log's header spelled it, or 'm/s'
  clock_time INTEGER NOT NULL,  -- 1: the log gave wall-clock times
  n          INTEGER NOT NULL
);

CREATE TABLE anemometer (
  run_id    TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  idx       INTEGER NOT NULL,   -- order in the log
  t_s       REAL,               -- seconds from the video's first frame; NULL for a single reading
  speed_m_s REAL NOT NULL,
  PRIMARY KEY (run_id, idx)
) WITHOUT ROWID;

CREATE TABLE estimate (
  run_id    TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  method    TEXT NOT NULL CHECK (method IN ('equilibrium', 'dynamic', 'ekf', 'ekf_smoothed')),
  frame     INTEGER NOT NULL,
  t_s       REAL NOT NULL,
  wind_m_s  REAL,               -- NULL where the method has no estimate (no ball)
  sigma_m_s REAL,               -- 1σ
  residual  REAL,               -- dynamic: RMS equation residual (rad/s²); ekf: innovation (rad)
  outlier   INTEGER NOT NULL DEFAULT 0 CHECK (outlier IN (0, 1)),
  PRIMARY KEY (run_id, method, frame)
) WITHOUT ROWID;

-- Per run and method: the model and settings behind its estimate.
CREATE TABLE estimate_info (
  run_id       TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  method       TEXT NOT NULL,
  stage_run_id INTEGER REFERENCES stage_run (stage_run_id),
  fit_id       INTEGER,         -- the fit whose parameters were used, NULL if given by hand
  params_json  TEXT NOT NULL,   -- model parameters used
  options_json TEXT NOT NULL,   -- the method's settings, including measured noise levels
  n_frames     INTEGER NOT NULL,
  n_estimates  INTEGER NOT NULL,  -- frames with a wind value
  n_outliers   INTEGER NOT NULL,
  PRIMARY KEY (run_id, method)
);

CREATE TABLE summary (
  run_id              TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  method              TEXT NOT NULL,
  window_s            REAL NOT NULL,
  t_begin_s           REAL NOT NULL,  -- the window: the run's last window_s seconds
  t_end_s             REAL NOT NULL,
  mean_m_s            REAL,
  std_m_s             REAL,
  n                   INTEGER NOT NULL,
  anemometer_mean_m_s REAL,           -- NULL without a log or readings in the window
  anemometer_std_m_s  REAL,           -- NULL for a single reading
  anemometer_n        INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (run_id, method)
);

-- wind = intercept + slope · throttle over the wind runs; method also 'anemometer'.
CREATE TABLE calibration (
  method                      TEXT PRIMARY KEY,
  window_s                    REAL NOT NULL,
  n_runs                      INTEGER NOT NULL,
  slope_m_s_per_pct           REAL NOT NULL,
  slope_sigma_m_s_per_pct     REAL,   -- NULL with two runs
  intercept_m_s               REAL NOT NULL,
  intercept_sigma_m_s         REAL,
  slope_intercept_correlation REAL,
  residual_rms_m_s            REAL NOT NULL
);
