<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise. One gait cycle (two steps); lengths in cm.
     Its step time, height, double support, foot spread and gain are FrontF's, so that any two
     actions chain without a jolt. Tuned by configs/walk/optimize_RotRight.cfg on Simbody (docs/walking.md; for the server, ../RotRight.xml). -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22150760861769794" stepX="1.6058482515425776" stepY="0" turn="-26.774803375884556" stepHeight="0.9855774330832775" sway="1.401409876976339" hipHeight="17.5836394007325" lean="4.917472153379281" doubleSupport="29.494499640190764" footSpread="-0.30013203584389125" gain="39.47105739668198" pitchFeedback="0.034684285551670295" rollFeedback="-0.045079495386856745"/>
</behavior>
