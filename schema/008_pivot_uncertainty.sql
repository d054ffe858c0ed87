-- windbob store, version 8: the pivot's uncertainty and a moved camera. A fitted
-- pivot carries its covariance in pixels (from the circle fit of the free
-- swing's arc with the radius the ball's apparent size gives); a manifest pivot
-- has none. A wind run whose still start sits off the free swing's circle was
-- filmed after the camera moved: its pivot is the campaign's shifted by the
-- offset measured at its still start (camera_shift_*; NULL when not moved).
-- theta_scale_sigma is the relative 1σ of θ that the pivot's uncertainty along
-- the vertical leaves (θ scales with 1/L in pixels); kinematics stores no per
-- sample σ of θ, so this is where it is kept.

ALTER TABLE reference ADD COLUMN pivot_sigma_x_px REAL;
ALTER TABLE reference ADD COLUMN pivot_sigma_y_px REAL;
ALTER TABLE reference ADD COLUMN pivot_cov_xy_px2 REAL;
ALTER TABLE reference ADD COLUMN camera_shift_x_px REAL;
ALTER TABLE reference ADD COLUMN camera_shift_y_px REAL;
ALTER TABLE reference ADD COLUMN theta_scale_sigma REAL;
