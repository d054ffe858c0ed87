-- windbob store, version 2: what the video stages measure. Ball detections per
-- frame (windbob-track), the camera reference (rest position, pivot) and the
-- angle histories with their filter settings (windbob-kinematics).

CREATE TABLE detection (
  run_id    TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  frame     INTEGER NOT NULL,
  t_s       REAL NOT NULL,
  cx_px     REAL,        -- NULL when no credible ball
  cy_px     REAL,
  radius_px REAL,
  score     REAL,        -- detector confidence in [0, 1]
  status    TEXT NOT NULL CHECK (status IN ('ok', 'lost', 'occluded', 'rejected')),
  PRIMARY KEY (run_id, frame)
) WITHOUT ROWID;

-- How windbob-track saw the ball in a run: the colour range it used (from the
-- manifest or calibrated from the still first frames) and its other settings.
CREATE TABLE tracking_settings (
  run_id        TEXT PRIMARY KEY REFERENCES run (run_id) ON DELETE CASCADE,
  colour_source TEXT NOT NULL CHECK (colour_source IN ('manifest', 'auto')),
  h_low  REAL NOT NULL, s_low  REAL NOT NULL, v_low  REAL NOT NULL,  -- OpenCV HSV: H 0..179
  h_high REAL NOT NULL, s_high REAL NOT NULL, v_high REAL NOT NULL,  -- h_low > h_high wraps through 0
  decoder       TEXT NOT NULL,   -- e.g. libav:h264 or opencv:image_sequence
  params_json   TEXT NOT NULL
);

-- Image geometry of a run: where the ball hangs at rest and where the pivot is.
CREATE TABLE reference (
  run_id          TEXT PRIMARY KEY REFERENCES run (run_id) ON DELETE CASCADE,
  rest_x_px       REAL NOT NULL,
  rest_y_px       REAL NOT NULL,
  rest_radius_px  REAL,
  pivot_x_px      REAL NOT NULL,
  pivot_y_px      REAL NOT NULL,
  pivot_source    TEXT NOT NULL CHECK (pivot_source IN ('manifest', 'fit')),
  pivot_fit_rms_px REAL,
  length_px       REAL,       -- pivot to rest position
  downwind_sign   INTEGER NOT NULL CHECK (downwind_sign IN (-1, 1)),  -- image x direction of θ > 0
  pixels_per_m    REAL
);

CREATE TABLE kinematics (
  run_id            TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  frame             INTEGER NOT NULL,
  t_s               REAL NOT NULL,
  theta_rad         REAL,    -- θ > 0 downwind; NULL where the ball was not seen
  theta_dot_rad_s   REAL,
  theta_ddot_rad_s2 REAL,
  phi_rad           REAL,
  PRIMARY KEY (run_id, frame)
) WITHOUT ROWID;

-- How θ̇ and θ̈ were obtained, so downstream stages and the report can say so.
CREATE TABLE kinematics_filter (
  run_id      TEXT PRIMARY KEY REFERENCES run (run_id) ON DELETE CASCADE,
  method      TEXT NOT NULL,     -- e.g. forward_difference_lowpass, zero_phase
  cutoff_hz   REAL,
  order_n     INTEGER,
  params_json TEXT NOT NULL
);
