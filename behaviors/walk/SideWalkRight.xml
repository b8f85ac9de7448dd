<?xml version="1.0" encoding="UTF-8"?>
<!-- SideWalkRight (planning domain II): a side step to the right: a free optimization like SideWalkLeft's, re-tuned on the twin
     to be entered from every action (configs/walk/optimize_chained_SideWalkRight.cfg).
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_SideWalkRight.cfg).
     Server: 0.14 m/s right as calibrated.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="SideWalkRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.3225990277151871" stepX="-0.35324840256210327" stepY="-9.353115429239002" turn="0" stepHeight="0.7891080620085055" sway="2.846718408770455" hipHeight="15.167743621629857" lean="5.1649776213374015" doubleSupport="27.613993372901845" footSpread="0.7005682986013302" gain="35.46178032468675" pitchFeedback="0.5497699645371934" rollFeedback="-0.8923589305507378"/>
</behavior>
