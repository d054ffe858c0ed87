-- windbob store, version 3: model fits (windbob-fit). `fit` is the contract
-- table, one row per fitted global parameter (the drag coefficient under
-- param = 'cd', the base model named 'base'); fit_info keeps, per fit_id, the
-- covariance, the solver's report and the theoretical C_d(Re) beside the fitted
-- one; fit_run the runs used with their windows, residuals and nuisance terms.

CREATE TABLE fit_info (
  fit_id           INTEGER PRIMARY KEY AUTOINCREMENT,
  model            TEXT NOT NULL,
  created_at       TEXT NOT NULL,
  stage_run_id     INTEGER REFERENCES stage_run (stage_run_id),
  params_json      TEXT NOT NULL,  -- every model parameter after the fit (fitted or fixed)
  covariance_json  TEXT NOT NULL,  -- {"params": [names], "matrix": [[...]]} over all free parameters
  solver_report    TEXT NOT NULL,  -- Ceres BriefReport
  converged        INTEGER NOT NULL,
  n_samples        INTEGER NOT NULL,
  cd_theory        REAL,           -- sphere correlation C_d(Re), drag-power weighted over the fit
  reynolds         REAL            -- the matching Reynolds number
);

CREATE TABLE fit (
  fit_id           INTEGER NOT NULL REFERENCES fit_info (fit_id) ON DELETE CASCADE,
  model            TEXT NOT NULL,
  param            TEXT NOT NULL,
  value            REAL NOT NULL,
  sigma            REAL,           -- NULL when the covariance is rank deficient
  cost             REAL NOT NULL,  -- Ceres cost ½ Σ r² over the fit (rad²)
  residual_rms_rad REAL NOT NULL,
  PRIMARY KEY (fit_id, param)
);
CREATE INDEX fit_by_model ON fit (model, fit_id);

CREATE TABLE fit_run (
  fit_id      INTEGER NOT NULL REFERENCES fit_info (fit_id) ON DELETE CASCADE,
  run_id      TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  t_start_s   REAL NOT NULL,       -- fit window
  t_end_s     REAL NOT NULL,
  n_samples   INTEGER NOT NULL,
  rms_rad     REAL NOT NULL,
  params_json TEXT NOT NULL,       -- nuisance terms: {"theta0_rad": {"value", "sigma"}, …}
  PRIMARY KEY (fit_id, run_id)
);
