-- windbob store, version 10: the uncertainty budget of each summary's mean
-- (GUM, JCGM 100): per source the standard uncertainty of its input, the
-- sensitivity of the wind to it and its part in m/s. The summary's u_m_s is
-- these parts in quadrature. Rows go with their summary.

CREATE TABLE summary_budget (
  run_id      TEXT NOT NULL,
  model       TEXT NOT NULL,
  method      TEXT NOT NULL,
  source      TEXT NOT NULL CHECK (source IN ('turbulence', 'tracking', 'pivot',
                                              'drag_coefficient', 'fitted_other',
                                              'string_length', 'frame_rate', 'model_choice')),
  input_sigma REAL,           -- standard uncertainty of the input, in input_unit; NULL: none
  input_unit  TEXT NOT NULL,  -- m/s, rad, px, m, 1 (a ratio), '' without an input
  sensitivity REAL,           -- |∂W/∂input|, m/s per input_unit; NULL: not one input
  u_m_s       REAL,           -- the source's part; NULL: unknown (e.g. no fit)
  PRIMARY KEY (run_id, model, method, source),
  FOREIGN KEY (run_id, model, method) REFERENCES summary (run_id, model, method) ON DELETE CASCADE
);
