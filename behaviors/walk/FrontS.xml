<?xml version="1.0" encoding="UTF-8"?>
<!-- FrontS (planning domain II): a small forward step, re-tuned on the twin to be entered from every action
     (configs/walk/optimize_chained_FrontS.cfg).
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_FrontS.cfg). Server: 0.05 m/s.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="FrontS" type="GaitBehavior" cycles="1">
  <gait stepTime="0.2664886980928396" stepX="0.6" stepY="0" turn="0" stepHeight="0.6445133435321366" sway="0.547260039971531" hipHeight="17.951772606522965" lean="4.6780146156983875" doubleSupport="30.06737818426931" footSpread="1.65242616417582" gain="39.338596711497296" pitchFeedback="-0.12813216466306043" rollFeedback="2.794960361216844"/>
</behavior>
