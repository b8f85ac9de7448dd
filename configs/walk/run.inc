# What every walking run config shares (included by <Action>.cfg): the behaviour chained 20
# times, as a plan chains it, from the standing pose, with SimSpark-like noise.
seed = 1;
simulator = { name = "simbody"; mode = "fast"; beamNoise = 0.005; beamAngleNoise = 1.0; jointNoise = 0.1; gyroNoise = 1.0; };
experiment = {
  numExp = 1;
  repeat = 20;
  beamAgent = [0.0, 0.0, 0.0];
  beamBall = [12.0, 9.0];       # out of the way
  prepare = "../../behaviors/stand.xml";
  waitBefore = 0.5;
  waitAfter = 1.0;
  maxBehaviourTime = 60.0;
};
