# What the optimizations of the server's distance kicks share (optimize_distance_kick_<D>m*.cfg): the
# thesis's keys of configs/thesis/distance_kick_4m_point_cmaes.cfg, with the ball where the server's
# forward kicks have it (forward_kick_server.inc). Run them on the server's twin with beam noise:
#   skillforge optimize CONFIG --simulator configs/simulation/ode_beam_noise.cfg --behaviour START.xml
seed = 1;
behavior = "../../behaviors/forward_kick_right_optimized.xml";   # --behaviour replaces it (a stage's start)
type = "SlotBehavior";
slots = ["shiftWeight", "balance", "liftLeg", "drawBack", "swing", "followThrough", "retract", "lower"];
algorithm = "cmaes";
numThread = 2;
validation = 50;               # then the start and the best again, on 50 fresh experiments each
minChange = -5.0;
maxChange = 5.0;
minChangeDelta = -0.3;
maxChangeDelta = 0.3;
useGyroStabilization = true;
waitAfter = 4.0;
beamBall = [0.16, -0.055];     # in front of the right foot
simulator = { name = "simbody"; mode = "fast"; beamNoise = 0.005; beamAngleNoise = 1.0; jointNoise = 0.1; gyroNoise = 1.0; };
experiment = { prepare = "../../behaviors/stand.xml"; };
