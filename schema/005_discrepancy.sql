-- windbob store, version 5: the discrepancy workflow (windbob-diagnose). The
-- newest diagnosis replaces the previous one. `discrepancy` is the contract
-- table: one row per candidate tried per step, RMS pooled over the campaign;
-- verdict added | rejected | ambiguous | none (the last step's row 'none').

CREATE TABLE discrepancy (
  step                   INTEGER NOT NULL,
  effect                 TEXT NOT NULL,   -- identifiers of the synthetic generator, or 'none'
  parameter              TEXT,            -- name of the magnitude, in the generator's unit
  value                  REAL,
  sigma                  REAL,
  rms_before_rad         REAL NOT NULL,
  rms_after_rad          REAL NOT NULL,
  score                  REAL,            -- ΔBIC against the step's model (lower is better)
  verdict                TEXT NOT NULL CHECK (verdict IN ('added', 'rejected', 'ambiguous', 'none')),
  explained              REAL,            -- fraction of the excess residual variance explained
  heldout_rms_before_rad REAL,            -- predicted ends of every run (not fitted)
  heldout_rms_after_rad  REAL,
  message                TEXT NOT NULL,   -- evidence; the separating experiment when ambiguous
  PRIMARY KEY (step, effect)
);

-- The gap per run: residual RMS before and after each candidate.
CREATE TABLE discrepancy_run (
  step           INTEGER NOT NULL,
  effect         TEXT NOT NULL,
  run_id         TEXT NOT NULL,
  rms_before_rad REAL NOT NULL,
  rms_after_rad  REAL NOT NULL,
  PRIMARY KEY (step, effect, run_id)
);

-- The disagreement measured at the start of each step, per run ('' = pooled).
CREATE TABLE discrepancy_metric (
  step   INTEGER NOT NULL,
  run_id TEXT NOT NULL,
  metric TEXT NOT NULL,
  value  REAL,
  PRIMARY KEY (step, run_id, metric)
);

CREATE TABLE discrepancy_info (
  diagnosis_id  INTEGER PRIMARY KEY CHECK (diagnosis_id = 1),
  created_at    TEXT NOT NULL,
  stage_run_id  INTEGER REFERENCES stage_run (stage_run_id),
  base_fit_id   INTEGER REFERENCES fit_info (fit_id),  -- base model fitted to every run
  final_fit_id  INTEGER REFERENCES fit_info (fit_id),  -- with the added effects
  final_model   TEXT NOT NULL,                         -- e.g. 'base + linear_damping'
  summary       TEXT NOT NULL,
  elapsed_s     REAL
);
