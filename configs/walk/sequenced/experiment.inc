# What the sequenced walking optimizations' experiments share (included in their experiment group).
endOnFall = true;
beamAgent = [0.0, 0.0, 0.0];
beamBall = [12.0, 9.0];       # out of the way
prepare = "../../../behaviors/stand.xml";
waitBefore = 0.5;
waitAfter = 1.0;
maxBehaviourTime = 60.0;
