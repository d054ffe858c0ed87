-- windbob store, version 6: a diagnosis can end 'unexplained' — no candidate
-- helps and the residual stays well above the noise floor (the last step's row,
-- effect 'none'). SQLite cannot change a CHECK constraint in place: the table is
-- rebuilt with its rows.

CREATE TABLE discrepancy_new (
  step                   INTEGER NOT NULL,
  effect                 TEXT NOT NULL,   -- identifiers of the synthetic generator, or 'none'
  parameter              TEXT,            -- name of the magnitude, in the generator's unit
  value                  REAL,
  sigma                  REAL,
  rms_before_rad         REAL NOT NULL,
  rms_after_rad          REAL NOT NULL,
  score                  REAL,            -- ΔBIC against the step's model plus the prior (lower is better)
  verdict                TEXT NOT NULL CHECK (verdict IN ('added', 'rejected', 'ambiguous', 'none', 'unexplained')),
  explained              REAL,            -- fraction of the excess residual variance explained
  heldout_rms_before_rad REAL,            -- predicted ends of every run (not fitted)
  heldout_rms_after_rad  REAL,
  message                TEXT NOT NULL,   -- evidence; why rejected; the separating experiment when ambiguous
  PRIMARY KEY (step, effect)
);
INSERT INTO discrepancy_new SELECT * FROM discrepancy;
DROP TABLE discrepancy;
ALTER TABLE discrepancy_new RENAME TO discrepancy;
