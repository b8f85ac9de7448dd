-- The farthest side kick to the left: the ball's distance to the left (+y) less its forward or
-- backward distance, less 0.1 m per second the kick takes (so the slots after the strike do not
-- grow to seconds); 0 if the robot fell. (The thesis's eq. 3.1 divides by the duration instead,
-- which trades distance for speed.)
function objective(exp)
  if exp.fell then return 0 end
  local d = exp.ball_displacement_m
  return d.y - math.abs(d.x) - 0.1 * exp.behaviour_duration_s
end
