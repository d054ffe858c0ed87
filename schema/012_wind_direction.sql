-- windbob store, version 12: the wind in three dimensions. A camera that does
-- not look square at the swing plane has a pose (pan about the vertical, tilt
-- about the horizontal in-plane axis, and the pivot's depth)
-- fitted to the free swing's arc; kinematics keeps it per run with its 1σ, and
-- the ball's 3-D position in the pivot frame per frame. The 3-D estimators
-- give the horizontal wind's speed (wind_m_s) and its direction (wind_dir_deg,
-- from x, the camera's downwind, towards y, away from the camera); summaries
-- carry the direction's window mean and std. SQLite cannot change a CHECK in
-- place: `estimate` is rebuilt with its rows.

-- One row per run filmed with known intrinsics: source 'free_swing' (fitted)
-- or 'square' (assumed: no free swing to fit; pan, tilt 0 without σ).
CREATE TABLE camera_pose (
  run_id              TEXT PRIMARY KEY REFERENCES run (run_id) ON DELETE CASCADE,
  source              TEXT NOT NULL CHECK (source IN ('free_swing', 'square')),
  pan_deg             REAL NOT NULL,
  pan_sigma_deg       REAL,
  tilt_deg            REAL NOT NULL,
  tilt_sigma_deg      REAL,
  pivot_depth_m       REAL NOT NULL,  -- camera centre → pivot along the optical axis
  pivot_depth_sigma_m REAL,
  rms_px              REAL,           -- of the free-swing centres off the fitted circle
  n_points            INTEGER NOT NULL,
  camera_x_m          REAL NOT NULL,  -- the camera centre in the pivot frame
  camera_y_m          REAL NOT NULL,
  camera_z_m          REAL NOT NULL
);

-- NULL where the ball was not seen or no intrinsics were given.
ALTER TABLE kinematics ADD COLUMN x_m REAL;
ALTER TABLE kinematics ADD COLUMN y_m REAL;
ALTER TABLE kinematics ADD COLUMN z_m REAL;

CREATE TABLE estimate_new (
  run_id        TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  model         TEXT NOT NULL DEFAULT 'base',
  method        TEXT NOT NULL CHECK (method IN ('equilibrium', 'dynamic', 'ekf', 'ekf_smoothed',
                                                'equilibrium_3d', 'ekf_3d', 'ekf_3d_smoothed')),
  frame         INTEGER NOT NULL,
  t_s           REAL NOT NULL,
  wind_m_s      REAL,               -- NULL where the method has no estimate (no ball); 3-D: the speed
  sigma_m_s     REAL,               -- 1σ
  residual      REAL,               -- dynamic: RMS equation residual (rad/s²); ekf: innovation (rad); 3-D: m
  outlier       INTEGER NOT NULL DEFAULT 0 CHECK (outlier IN (0, 1)),
  wind_dir_deg  REAL,               -- 3-D methods: the wind's direction; NULL for the planar ones
  dir_sigma_deg REAL,
  PRIMARY KEY (run_id, model, method, frame)
) WITHOUT ROWID;
INSERT INTO estimate_new (run_id, model, method, frame, t_s, wind_m_s, sigma_m_s, residual, outlier)
  SELECT run_id, model, method, frame, t_s, wind_m_s, sigma_m_s, residual, outlier FROM estimate;
DROP TABLE estimate;
ALTER TABLE estimate_new RENAME TO estimate;

ALTER TABLE summary ADD COLUMN dir_mean_deg REAL;  -- 3-D methods: the window's mean direction
ALTER TABLE summary ADD COLUMN dir_std_deg REAL;
