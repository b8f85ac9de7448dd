<?xml version="1.0" encoding="UTF-8"?>
<!-- Back (planning domain II): a backward walk, re-tuned on the twin to be entered from every action
     (configs/walk/optimize_chained_Back.cfg; of its best candidates the one that walked 20 cycles on
     the server); re-tuned to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_Back.cfg).
     Then re-tuned on the twin for 20 cycles after every action of domain II with a steady heading
     (configs/walk/sequenced/optimize_Back_long.cfg, 300 evaluations). rcssserver3d 0.7.3: 0.26 m/s
     back, stands in 24 of 24 runs beamed off (before: 18), turns -2 +- 5 deg in 20 cycles (before:
     47 +- 25); a cycle -0.113 m with a spread of 1.87 deg (before: 11.3 deg; docs/walking.md).
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="Back" type="GaitBehavior" cycles="1">
  <gait stepTime="0.22692473808267236" stepX="-1.5" stepY="0" turn="0" stepHeight="1.7885360332343274" sway="0.9217629831035036" hipHeight="16.24948011853978" lean="6.453431544579111" doubleSupport="35.35383892189614" footSpread="2.1361595899752737" gain="20.619061971772055" pitchFeedback="-0.6897919968310713" rollFeedback="-0.6377052296354213"/>
</behavior>
