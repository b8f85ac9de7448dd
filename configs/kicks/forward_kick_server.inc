# What the forward kicks tuned for the server share (included by forward_kick_right_optimized.cfg and
# distance_kick_4m_optimized.cfg): the ball where their optimizations had it, no noise (add it with
# --simulator configs/simulation/simspark_beam_noise.cfg), wait until the ball stops.
seed = 1;
simulator = { name = "simbody"; mode = "fast"; };
experiment = {
  numExp = 1;
  beamAgent = [0.0, 0.0, 0.0];          # x, y (m), heading (deg)
  beamBall = [0.16, -0.055];            # in front of the right foot, 1 cm nearer than tuned: it
                                        # misses a ball 2.5 cm too far, not one 1 cm too near
  prepare = "../../behaviors/stand.xml";
  useGyroStabilization = true;
  waitAfter = 6.0;                      # until the ball stops (endWhenStill)
};
