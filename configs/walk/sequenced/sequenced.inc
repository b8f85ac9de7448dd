# What the sequenced walking optimizations share (included by optimize_<Action>.cfg here).
seed = 1;
simulator = { name = "ode"; beamNoise = 0.01; beamAngleNoise = 2.0; };
algorithm = { name = "cmaes"; sigma0 = 0.5; minChange = -1.0; maxChange = 1.0; minChangeDelta = -0.05; maxChangeDelta = 0.05; };
executor = { name = "threads"; threads = 2; };
budget = { evaluations = 200; };
