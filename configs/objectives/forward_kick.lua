-- The thesis's forward kick objective (eq. 3.3): far forward (+x), straight, fast.
--   f = bdist_x^3 * bell(bdist_y) / duration
function objective(exp)
  if exp.fell then return 0 end
  local d = exp.ball_displacement_m
  return d.x ^ 3 * bell(d.y, 0.0, 1.0) / exp.behaviour_duration_s
end
