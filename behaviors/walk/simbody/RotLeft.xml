<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise, for Simbody. One gait cycle (two steps); lengths in cm.
     Re-tuned after the hip yaw-pitch axis was corrected (the joint turns a toe outward; docs/walking.md): from the turn
     tuned before it, by configs/walk/optimize_RotLeft.cfg's objective on Simbody with FrontF's step time, lift, double
     support, foot spread and gain fixed (1,200 evaluations, about a minute), then re-tuned to be entered from any two
     actions a plan makes before it (configs/walk/sequenced/optimize_RotLeft.cfg on the Simbody set and simulator, 200
     evaluations), then its turn scaled by 0.65 by hand: the optimum's 35 deg per cycle left the agent too coarse a
     heading to line up with the ball for FrontF (plans took 1-4 s longer); 23 deg per cycle, about 49 deg/s.
     For the server, ../RotLeft.xml. -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.23965916216403524" stepX="1.1755177431538124" stepY="0" turn="16.482184147448557" stepHeight="1.6031333629854025" sway="1.3353918071343953" hipHeight="16.76549407578534" lean="1.5742943369353812" doubleSupport="29.237030101263244" footSpread="-0.11348928149483412" gain="38.250749421565104" pitchFeedback="0.5690871028718538" rollFeedback="1.8587740523633043"/>
</behavior>
