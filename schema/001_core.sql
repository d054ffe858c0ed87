-- windbob store, version 1: the campaign, its runs, their frame timelines and
-- the bookkeeping of every stage execution. Later versions add one file each
-- (NNN_name.sql); PRAGMA user_version records the highest applied.

CREATE TABLE campaign (
  campaign_id   INTEGER PRIMARY KEY CHECK (campaign_id = 1),  -- one campaign per store
  name          TEXT NOT NULL,
  manifest_path TEXT NOT NULL,   -- absolute path of the manifest last run
  manifest_json TEXT NOT NULL,   -- its full text, so stages never reread the file
  updated_at    TEXT NOT NULL
);

CREATE TABLE run (
  run_id            TEXT PRIMARY KEY,
  kind              TEXT NOT NULL CHECK (kind IN ('free_swing', 'wind')),
  throttle_pct      REAL,
  video_path        TEXT NOT NULL,  -- absolute
  anemometer_log    TEXT,           -- absolute path, or NULL
  anemometer_m_s    REAL,           -- single reading, or NULL
  video_start_clock TEXT,           -- wall-clock time of the first frame, for clock-time logs
  -- Filled by windbob-decode from the container:
  fps               REAL,
  width             INTEGER,
  height            INTEGER,
  n_frames          INTEGER,
  duration_s        REAL,
  codec             TEXT,
  checksum          TEXT
);

-- The frame timeline from the container's packet timestamps (webcams produce
-- variable frame rates, so t_s is not frame / fps).
CREATE TABLE frame (
  run_id TEXT NOT NULL REFERENCES run (run_id) ON DELETE CASCADE,
  frame  INTEGER NOT NULL,
  pts    INTEGER,
  t_s    REAL NOT NULL,
  PRIMARY KEY (run_id, frame)
) WITHOUT ROWID;

-- One row per stage execution. run_id is NULL for campaign-wide stages.
CREATE TABLE stage_run (
  stage_run_id INTEGER PRIMARY KEY AUTOINCREMENT,
  stage        TEXT NOT NULL,
  run_id       TEXT,
  params_hash  TEXT NOT NULL,
  code_version TEXT NOT NULL,
  started_at   TEXT NOT NULL,
  finished_at  TEXT,
  status       TEXT NOT NULL CHECK (status IN ('running', 'ok', 'failed', 'skipped')),
  message      TEXT,
  frames_per_s REAL
);
CREATE INDEX stage_run_lookup ON stage_run (stage, run_id, status);
