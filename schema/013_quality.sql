-- windbob store, version 13: what the numbers rest on. A frame the video file
-- has damaged (the decoder flagged it, could not decode it, or predicted it
-- from a damaged frame) is stored as detection status 'corrupt', with no ball.
-- SQLite cannot change a CHECK in place: before this file runs, the store
-- rebuilds detection with its rows from its stored definition
-- (pipeline/store/schema_steps.cc), its status admitting 'corrupt'.
-- Each summary row gains what its window holds of such frames, the EKF's
-- consistency (mean NIS and the χ² band a consistent filter's mean lies in),
-- the dynamic estimator's share of flagged frames, and the reasons the row is
-- suspect (docs/quality.md), NULL when there are none.

ALTER TABLE summary ADD COLUMN corrupt_frames INTEGER NOT NULL DEFAULT 0;  -- of the window's frames
ALTER TABLE summary ADD COLUMN ekf_mean_nis REAL;   -- the run's EKF; NULL for the other methods
ALTER TABLE summary ADD COLUMN ekf_nis_low REAL;    -- 95 % band of a consistent filter's mean NIS
ALTER TABLE summary ADD COLUMN ekf_nis_high REAL;
ALTER TABLE summary ADD COLUMN outlier_share REAL;  -- dynamic: flagged share of the window's estimates
ALTER TABLE summary ADD COLUMN suspect TEXT;        -- '; '-separated reasons, NULL: none
