-- windbob store, version 11: the camera's calibration from a board video or
-- image folder (windbob-calibrate --store): intrinsics, lens distortion and how
-- well they reproduce the detected corners, overall and per view. The newest
-- row is the campaign's; older ones are kept for comparison.

CREATE TABLE camera (
  calibration_id   INTEGER PRIMARY KEY,
  created_at       TEXT NOT NULL,     -- ISO-8601 UTC
  source           TEXT NOT NULL,     -- the board video or image folder
  calibration_file TEXT,              -- the OpenCV YAML/XML written beside it
  model            TEXT NOT NULL CHECK (model IN ('pinhole', 'fisheye')),
  image_width_px   INTEGER NOT NULL,
  image_height_px  INTEGER NOT NULL,
  fx_px            REAL NOT NULL,
  fy_px            REAL NOT NULL,
  cx_px            REAL NOT NULL,     -- pixel centres at integers
  cy_px            REAL NOT NULL,
  distortion       TEXT NOT NULL,     -- JSON array in OpenCV's order (k1, k2, p1, p2[, k3] or fisheye k1..k4)
  rms_px           REAL NOT NULL,     -- RMS reprojection error over every corner
  board            TEXT NOT NULL,     -- JSON: pattern, inner_cols, inner_rows, square_m
  n_frames         INTEGER NOT NULL,  -- frames or images read
  n_views          INTEGER NOT NULL   -- of them, with the whole board found
);

-- One row per view used: its RMS reprojection error and the detected corners
-- (JSON [[x, y], ...] in pixels), for the report's coverage figure.
CREATE TABLE camera_view (
  calibration_id INTEGER NOT NULL REFERENCES camera (calibration_id) ON DELETE CASCADE,
  view           INTEGER NOT NULL,  -- 0-based among the views used
  frame          TEXT NOT NULL,     -- frame index in the video, or the image's file name
  rms_px         REAL NOT NULL,
  corners        TEXT NOT NULL,
  PRIMARY KEY (calibration_id, view)
);
