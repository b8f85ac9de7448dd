<?xml version="1.0" encoding="UTF-8"?>
<!-- FrontS (planning domain II): the shortest forward step, for the last centimetres. One gait cycle (two steps); lengths in cm.
     Its step time, height, double support, foot spread and gain are FrontF's, so that any two
     actions chain without a jolt. Tuned by configs/walk/optimize_FrontS.cfg on Simbody (docs/walking.md; for the server, ../FrontS.xml). -->
<behavior name="FrontS" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22150760861769794" stepX="0.6" stepY="0" turn="0" stepHeight="1.003198202746331" sway="0.48894147955064815" hipHeight="17.5836394007325" lean="3.928611969613222" doubleSupport="29.494499640190764" footSpread="-0.30013203584389125" gain="39.47105739668198" pitchFeedback="0.034684285551670295" rollFeedback="-0.045079495386856745"/>
</behavior>
