<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise, with lifted feet. Made after the hip yaw-pitch
     axis was corrected (the joint turns a toe outward, not inward; docs/walking.md), on the server's twin with beam
     noise: Front's gait with a 30 deg turn and a 1 cm lift optimized (configs/walk/optimize_RotLeft.cfg), its turn set
     to 41 by hand (61 deg/s on the server), then re-tuned for the states plans bring it in: 24 lead-ins drawn from
     executed plans, 8 cycles after each (configs/walk/sequenced/optimize_RotLeft_in_plans.cfg, 200 evaluations,
     6 min; falls in them 5 of 24 -> 2). Server: 64 deg/s over 20 cycles without noise, 55-70 with.
     One gait cycle (two steps); cm. -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.3277367672010744" stepX="-0.5008495652248472" stepY="0" turn="41" stepHeight="1.5097255744579443" sway="1.1051549349714576" hipHeight="18.3389488647905" lean="2.945267481513918" doubleSupport="30.252645669305615" footSpread="-0.7429170346593605" gain="39.116273475673324" pitchFeedback="0.5327853382696152" rollFeedback="1.0544088869786952"/>
</behavior>
