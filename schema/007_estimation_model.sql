-- windbob store, version 7: estimates per model. Every estimate, summary and
-- calibration row names the model it was computed with: 'base' (the newest
-- windbob-fit) or the diagnosed model, e.g. 'base + wind_shear' (the final model
-- of windbob-diagnose, written by the reestimate stage beside the base rows,
-- never in their place). Summaries also carry the standard uncertainty of their
-- window mean, split into the scatter of the estimates, the fitted model's
-- parameters and the angle itself. SQLite cannot change a primary key in place: the tables are
-- rebuilt with their rows, which become 'base'.

CREATE TABLE estimate_new (
  run_id    TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  model     TEXT NOT NULL DEFAULT 'base',
  method    TEXT NOT NULL CHECK (method IN ('equilibrium', 'dynamic', 'ekf', 'ekf_smoothed')),
  frame     INTEGER NOT NULL,
  t_s       REAL NOT NULL,
  wind_m_s  REAL,               -- NULL where the method has no estimate (no ball)
  sigma_m_s REAL,               -- 1σ
  residual  REAL,               -- dynamic: RMS equation residual (rad/s²); ekf: innovation (rad)
  outlier   INTEGER NOT NULL DEFAULT 0 CHECK (outlier IN (0, 1)),
  PRIMARY KEY (run_id, model, method, frame)
) WITHOUT ROWID;
INSERT INTO estimate_new (run_id, model, method, frame, t_s, wind_m_s, sigma_m_s, residual, outlier)
  SELECT run_id, 'base', method, frame, t_s, wind_m_s, sigma_m_s, residual, outlier FROM estimate;
DROP TABLE estimate;
ALTER TABLE estimate_new RENAME TO estimate;

CREATE TABLE estimate_info_new (
  run_id       TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  model        TEXT NOT NULL DEFAULT 'base',
  method       TEXT NOT NULL,
  stage_run_id INTEGER REFERENCES stage_run (stage_run_id),
  fit_id       INTEGER,         -- the fit whose parameters were used, NULL if given by hand
  params_json  TEXT NOT NULL,   -- model parameters used (with "time_scale" when not 1)
  options_json TEXT NOT NULL,   -- the method's settings, including measured noise levels
  n_frames     INTEGER NOT NULL,
  n_estimates  INTEGER NOT NULL,  -- frames with a wind value
  n_outliers   INTEGER NOT NULL,
  PRIMARY KEY (run_id, model, method)
);
INSERT INTO estimate_info_new (run_id, model, method, stage_run_id, fit_id, params_json,
                               options_json, n_frames, n_estimates, n_outliers)
  SELECT run_id, 'base', method, stage_run_id, fit_id, params_json, options_json, n_frames,
         n_estimates, n_outliers FROM estimate_info;
DROP TABLE estimate_info;
ALTER TABLE estimate_info_new RENAME TO estimate_info;

CREATE TABLE summary_new (
  run_id              TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  model               TEXT NOT NULL DEFAULT 'base',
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
  u_scatter_m_s       REAL,           -- standard uncertainty of the mean from the estimates' scatter (batch means)
  u_model_m_s         REAL,           -- … from the fitted model parameters' covariance
  u_angle_m_s         REAL,           -- … from the angle, known as well as the fit reproduces it
  u_m_s               REAL,           -- the three in quadrature
  PRIMARY KEY (run_id, model, method)
);
INSERT INTO summary_new (run_id, model, method, window_s, t_begin_s, t_end_s, mean_m_s, std_m_s, n,
                         anemometer_mean_m_s, anemometer_std_m_s, anemometer_n)
  SELECT run_id, 'base', method, window_s, t_begin_s, t_end_s, mean_m_s, std_m_s, n,
         anemometer_mean_m_s, anemometer_std_m_s, anemometer_n FROM summary;
DROP TABLE summary;
ALTER TABLE summary_new RENAME TO summary;

-- wind = intercept + slope · throttle over the wind runs; method also 'anemometer'
-- (its rows under model 'base').
CREATE TABLE calibration_new (
  model                       TEXT NOT NULL DEFAULT 'base',
  method                      TEXT NOT NULL,
  window_s                    REAL NOT NULL,
  n_runs                      INTEGER NOT NULL,
  slope_m_s_per_pct           REAL NOT NULL,
  slope_sigma_m_s_per_pct     REAL,   -- NULL with two runs
  intercept_m_s               REAL NOT NULL,
  intercept_sigma_m_s         REAL,
  slope_intercept_correlation REAL,
  residual_rms_m_s            REAL NOT NULL,
  PRIMARY KEY (model, method)
);
INSERT INTO calibration_new (model, method, window_s, n_runs, slope_m_s_per_pct,
                             slope_sigma_m_s_per_pct, intercept_m_s, intercept_sigma_m_s,
                             slope_intercept_correlation, residual_rms_m_s)
  SELECT 'base', method, window_s, n_runs, slope_m_s_per_pct, slope_sigma_m_s_per_pct,
         intercept_m_s, intercept_sigma_m_s, slope_intercept_correlation, residual_rms_m_s
  FROM calibration;
DROP TABLE calibration;
ALTER TABLE calibration_new RENAME TO calibration;
