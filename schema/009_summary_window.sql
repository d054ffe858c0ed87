-- windbob store, version 9: where each summary window comes from. The window
-- is the last window_s seconds after the wind has settled (found from the
-- run's angles, not assumed), so it may be shorter than window_s: such a row
-- is marked. Coverage says how much of the window had an angle to estimate from.

ALTER TABLE summary ADD COLUMN settle_s REAL;  -- when θ had settled at its final level; NULL: not found
ALTER TABLE summary ADD COLUMN coverage REAL;  -- fraction of the window's frames with an angle; NULL: no frames
ALTER TABLE summary ADD COLUMN window_short INTEGER NOT NULL DEFAULT 0
  CHECK (window_short IN (0, 1));              -- 1: less than window_s after settling
