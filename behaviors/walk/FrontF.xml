<?xml version="1.0" encoding="UTF-8"?>
<!-- FrontF (planning domain II): the fastest forward walk. Tuned for the official server on its twin: two stages of
     configs/walk/optimize_FrontF.cfg with --simulator configs/simulation/ode_beam_noise.cfg, each from
     the last best.
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_FrontF.cfg). rcssserver3d 0.7.3: 0.37 m/s over 10 s, stands.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="FrontF" type="GaitBehavior" cycles="1">
  <gait stepTime="0.20312501603723965" stepX="4.28309474308846" stepY="0" turn="0" stepHeight="3.6872896968385622" sway="0.21816976167282207" hipHeight="18.385635728992757" lean="4.3236862104333005" doubleSupport="27.925776674810077" footSpread="-0.06642013845586592" gain="39.09683404756742" pitchFeedback="0.23556450259431982" rollFeedback="0.12221577972880585"/>
</behavior>
