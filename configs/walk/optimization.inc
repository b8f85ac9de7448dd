# What every walking optimization shares (included by optimize_<Action>.cfg): CMA-ES, with
# SimSpark-like noise, the mean over 5 experiments of 12 chained cycles, a fall ending the
# experiment and scoring -4 (the walk objective plugin's fallScore).
seed = 1;
simulator = { name = "simbody"; mode = "fast"; beamNoise = 0.005; beamAngleNoise = 1.0; jointNoise = 0.1; gyroNoise = 1.0; };
experiment = {
  numExp = 5;
  repeat = 12;                  # 12 cycles, about 6 s
  endOnFall = true;
  beamAgent = [0.0, 0.0, 0.0];
  beamBall = [12.0, 9.0];       # out of the way
  prepare = "../../behaviors/stand.xml";
  waitBefore = 0.5;
  waitAfter = 1.0;              # a walk that falls as it stops is no walk
  maxBehaviourTime = 60.0;
};
# Steps of 1 cm, 1 deg, 1 % and 0.05 s (the gait's units, docs/behaviors.md).
algorithm = { name = "cmaes"; sigma0 = 0.3; minChange = -1.0; maxChange = 1.0; minChangeDelta = -0.05; maxChangeDelta = 0.05; };
executor = { name = "threads"; threads = 2; };
validation = 20;
