<?xml version="1.0" encoding="UTF-8"?>
<!-- Back (planning domain II): a backward walk, re-tuned on the twin to be entered from every action
     (configs/walk/optimize_chained_Back.cfg; of its best candidates the one that walked 20 cycles on
     the server).
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_Back.cfg). Server: 0.24 m/s.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="Back" type="GaitBehavior" cycles="1">
  <gait stepTime="0.2538999943629216" stepX="-1.5" stepY="0" turn="0" stepHeight="1.6438108605906492" sway="1.1139533565215327" hipHeight="17.203639667249867" lean="2.4665551752007056" doubleSupport="32.15495572128215" footSpread="1.95820370264215" gain="39.51358006114767" pitchFeedback="-1.385518912367107" rollFeedback="0.360908143735882"/>
</behavior>
