<?xml version="1.0" encoding="UTF-8"?>
<!-- Front (planning domain II): a medium forward walk: FrontF's first server gait with a 2.5 cm step, re-tuned on the twin
     to be entered from every action (configs/walk/optimize_chained_Front.cfg), then from any two actions a plan makes
     before it (configs/walk/sequenced/optimize_Front.cfg), then for the states plans really bring it in: 24 lead-ins
     drawn from executed plans (configs/walk/sequenced/optimize_Front_in_plans.cfg, 200 evaluations, 2.5 min; falls in
     them 4 of 24 -> 2). Server: 0.17 m/s over 20 cycles (0.15 before).
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="Front" type="GaitBehavior" cycles="1">
  <gait stepTime="0.31907062296307886" stepX="2.5" stepY="0" turn="0" stepHeight="1.5555921556570649" sway="0.762199039818304" hipHeight="18.142135363783588" lean="5.733813502709678" doubleSupport="27.120819507467818" footSpread="1.2105778715205684" gain="40.91012334099877" pitchFeedback="0.33771264079435936" rollFeedback="-0.20672898507408838"/>
</behavior>
