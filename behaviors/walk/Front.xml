<?xml version="1.0" encoding="UTF-8"?>
<!-- Front (planning domain II): a medium forward walk: FrontF's first server gait with a 2.5 cm step, re-tuned on the twin
     to be entered from every action (configs/walk/optimize_chained_Front.cfg).
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_Front.cfg). Server: 0.16 m/s.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="Front" type="GaitBehavior" cycles="1">
  <gait stepTime="0.3419318541727987" stepX="2.5" stepY="0" turn="0" stepHeight="1.855783101753658" sway="1.607714135205731" hipHeight="19.674956732843118" lean="3.3886248781373838" doubleSupport="28.81317743830254" footSpread="2.1390047579449636" gain="39.708104499349545" pitchFeedback="-0.3639441016880498" rollFeedback="0.196959354209226"/>
</behavior>
