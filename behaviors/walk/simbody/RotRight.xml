<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise, for Simbody. One gait cycle (two steps); lengths in cm.
     Re-tuned after the hip yaw-pitch axis was corrected (the joint turns a toe outward; docs/walking.md): from the turn
     tuned before it, by configs/walk/optimize_RotRight.cfg's objective on Simbody with FrontF's step time, lift, double
     support, foot spread and gain fixed (1,200 evaluations, about a minute), then re-tuned to be entered from any two
     actions a plan makes before it (configs/walk/sequenced/optimize_RotRight.cfg on the Simbody set and simulator, 200
     evaluations), then its turn scaled by 0.65 by hand: the optimum's 35 deg per cycle left the agent too coarse a
     heading to line up with the ball for FrontF (plans took 1-4 s longer); 23 deg per cycle, about 52 deg/s.
     For the server, ../RotRight.xml. -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22936817833483442" stepX="1.055115791716148" stepY="0" turn="-17.746859289215564" stepHeight="1.7498055081784463" sway="0.9790574642064466" hipHeight="18.353712089777048" lean="4.458496072781719" doubleSupport="29.559488884572716" footSpread="-0.8091440859075257" gain="40.00791241481527" pitchFeedback="-0.31448248721065897" rollFeedback="-0.14991108646652207"/>
</behavior>
