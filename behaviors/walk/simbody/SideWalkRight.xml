<?xml version="1.0" encoding="UTF-8"?>
<!-- SideWalkRight (planning domain II): a side step to the right. One gait cycle (two steps); lengths
     in cm. Its step time, height, double support, foot spread and gain are FrontF's, so that any
     two actions chain without a jolt. configs/walk/optimize_SideWalkRight.cfg with that posture
     found no side step that stayed up in validation; these are the step, lift, sway, lean and
     feedback of SideWalkLeft's own earlier optimum (a gait of its own, 0.21 m/s), with FrontF's
     posture put in (docs/walking.md). -->
<behavior name="SideWalkRight" type="GaitBehavior" cycles="1">
  <gait stepX="0.11" stepY="-9.98" stepHeight="1.108" sway="1.5226" lean="2.836" pitchFeedback="-0.110" rollFeedback="-0.700" stepTime="0.22150760861769794" hipHeight="17.5836394007325" doubleSupport="29.494499640190764" gain="39.47105739668198" footSpread="-0.30013203584389125"/>
</behavior>
