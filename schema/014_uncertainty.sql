-- windbob store, version 14: each measurement's own uncertainty. The tracker
-- gives each centre a 1σ in pixels from its fit (the pixel noise of the
-- background model carried through the ball's coverage to its centroid), and
-- kinematics turns it into a 1σ of θ with the pivot's uncertainty added. NULL
-- where there is none (no ball, or a centre model that gives none).

ALTER TABLE detection ADD COLUMN sigma_px REAL;
ALTER TABLE kinematics ADD COLUMN sigma_theta_rad REAL;
