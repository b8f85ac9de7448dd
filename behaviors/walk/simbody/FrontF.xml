<?xml version="1.0" encoding="UTF-8"?>
<!-- FrontF (planning domain II): the fastest forward walk. One gait cycle (two steps); lengths in cm.
     Tuned by configs/walk/optimize_FrontF.cfg on Simbody (docs/walking.md; for the server, ../FrontF.xml). -->
<behavior name="FrontF" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22150760861769794" stepX="3.5724792974619834" stepY="0" turn="0" stepHeight="0.9935403399420157" sway="1.0074066372382746" hipHeight="17.5836394007325" lean="4.1923680005299495" doubleSupport="29.494499640190764" footSpread="-0.30013203584389125" gain="39.47105739668198" pitchFeedback="0.034684285551670295" rollFeedback="-0.045079495386856745"/>
</behavior>
