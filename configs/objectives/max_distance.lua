-- The farthest straight forward kick: the ball's forward distance less its sideways one, less
-- 0.1 m per second the kick takes (without it the slots after the strike grow to seconds);
-- 0 if the robot fell. (The thesis's eq. 3.3 divides by the duration instead, which trades
-- distance for speed.)
function objective(exp)
  if exp.fell then return 0 end
  local d = exp.ball_displacement_m
  return d.x - math.abs(d.y) - 0.1 * exp.behaviour_duration_s
end
