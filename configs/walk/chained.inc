# What the chained walking optimizations share (included by optimize_chained_<Action>.cfg): each
# candidate is entered from standing and from one cycle of every action of domain II in turn
# (experiment k takes over from leadIn[k mod 9]), then walks 4 cycles; a fall ends the
# experiment and scores -4. The step stays as it is. On the server's twin, with beam noise.
seed = 1;
simulator = { name = "ode"; beamNoise = 0.01; beamAngleNoise = 2.0; };
experiment = {
  numExp = 9;
  repeat = 4;
  endOnFall = true;
  beamAgent = [0.0, 0.0, 0.0];
  beamBall = [12.0, 9.0];       # out of the way
  prepare = "../../behaviors/stand.xml";
  waitBefore = 0.5;
  waitAfter = 1.0;
  maxBehaviourTime = 60.0;
  leadIn = ["", "../../behaviors/walk/FrontS.xml", "../../behaviors/walk/Front.xml", "../../behaviors/walk/FrontF.xml",
            "../../behaviors/walk/Back.xml", "../../behaviors/walk/SideWalkLeft.xml", "../../behaviors/walk/SideWalkRight.xml",
            "../../behaviors/walk/RotLeft.xml", "../../behaviors/walk/RotRight.xml"];
};
algorithm = { name = "cmaes"; sigma0 = 0.5; minChange = -1.0; maxChange = 1.0; minChangeDelta = -0.05; maxChangeDelta = 0.05; };
executor = { name = "threads"; threads = 2; };
budget = { evaluations = 500; };   # four minutes on two threads
validation = 18;
