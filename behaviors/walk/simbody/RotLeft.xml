<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise. One gait cycle (two steps); lengths in cm.
     Its step time, height, double support, foot spread and gain are FrontF's, so that any two
     actions chain without a jolt. Tuned by configs/walk/optimize_RotLeft.cfg on Simbody (docs/walking.md; for the server, ../RotLeft.xml). -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22150760861769794" stepX="1.7607306047618076" stepY="0" turn="25.728965669125692" stepHeight="1.095932873807324" sway="1.4004086122364119" hipHeight="17.5836394007325" lean="4.250836663372433" doubleSupport="29.494499640190764" footSpread="-0.30013203584389125" gain="39.47105739668198" pitchFeedback="0.034684285551670295" rollFeedback="-0.045079495386856745"/>
</behavior>
