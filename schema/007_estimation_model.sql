-- windbob store, version 7: estimates per model. Every estimate, summary and
-- calibration row names the model it was computed with: 'base' (the newest
-- windbob-fit) or the diagnosed model, e.g. 'base + wind_shear' (the final model
-- of windbob-diagnose, written by the reestimate stage beside the base rows,
-- never in their place). Summaries also carry the standard uncertainty of their
-- window mean, split into the scatter of the estimates, the fitted model's
-- parameters and the angle itself.
--
-- SQLite cannot change a primary key in place: before this file runs, the store
-- rebuilds estimate, estimate_info, summary and calibration from their stored
-- definitions (pipeline/store/schema_steps.cc) with a column
-- `model TEXT NOT NULL DEFAULT 'base'` before `method`, in the primary key too;
-- their rows become 'base'. estimate_info.params_json now carries "time_scale"
-- when it is not 1; calibration's 'anemometer' rows are under model 'base'.

-- The standard uncertainty of a summary's window mean.
ALTER TABLE summary ADD COLUMN u_scatter_m_s REAL;  -- from the estimates' scatter (batch means)
ALTER TABLE summary ADD COLUMN u_model_m_s REAL;    -- … from the fitted model parameters' covariance
ALTER TABLE summary ADD COLUMN u_angle_m_s REAL;    -- … from the angle, known as well as the fit reproduces it
ALTER TABLE summary ADD COLUMN u_m_s REAL;          -- the three in quadrature
