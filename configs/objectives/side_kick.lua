-- The thesis's side kick objective (eq. 3.1): far to the left (+y), not forward or back, fast.
--   f = bdist_y^3 * bell(bdist_x) / duration
-- A kick after which the robot fell scores 0.
function objective(exp)
  if exp.fell then return 0 end
  local d = exp.ball_displacement_m
  return d.y ^ 3 * bell(d.x, 0.0, 1.0) / exp.behaviour_duration_s
end
