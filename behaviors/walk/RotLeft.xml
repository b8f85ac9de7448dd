<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise, with lifted feet. Made after the hip yaw-pitch
     axis was corrected (the joint turns a toe outward, not inward; docs/walking.md), on the server's twin with beam
     noise: Front's gait with a 30 deg turn and a 1 cm lift optimized (configs/walk/optimize_RotLeft.cfg --simulator
     configs/simulation/ode_beam_noise.cfg, 1,200 evaluations, 7 min: 45 deg/s), its turn set to 45 and optimized
     again (69 deg/s, but 8 of 20 twin runs of 20 cycles fell), then the turn set back to 41 by hand: 0 of 20 fall on
     the twin at 60 deg/s; on the server 61 deg/s without noise, 56-61 with. One gait cycle (two steps); cm. -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.33021281423431165" stepX="-0.5008495652248472" stepY="0" turn="41" stepHeight="1.4149379121800778" sway="1.2187982597115656" hipHeight="19.999322564049976" lean="2.311057091403482" doubleSupport="28.23040611149676" footSpread="-0.82814050552862" gain="39.372106999297" pitchFeedback="0.26071996548455023" rollFeedback="-0.38000017494742333"/>
</behavior>
