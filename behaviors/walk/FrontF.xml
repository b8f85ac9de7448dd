<?xml version="1.0" encoding="UTF-8"?>
<!-- FrontF (planning domain II): the fastest forward walk. Tuned for the official server on its twin: two stages of
     configs/walk/optimize_FrontF.cfg with --simulator configs/simulation/ode_beam_noise.cfg, each from
     the last best; re-tuned to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_FrontF.cfg).
     Then re-tuned on the twin for 20 cycles after each of those lead-ins with a steady heading, its
     step and step time kept (configs/walk/sequenced/optimize_FrontF_long.cfg, 300 evaluations).
     rcssserver3d 0.7.3: 0.38 m/s over 20 cycles, stands in 24 of 24 runs beamed off; a cycle
     0.1636 m with a spread of 0.61 deg (before: 5.83 deg; docs/walking.md).
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="FrontF" type="GaitBehavior" cycles="1">
  <gait stepTime="0.20312501603723965" stepX="4.28309474308846" stepY="0" turn="0" stepHeight="4.113675212430974" sway="0.9054455401434095" hipHeight="17.97291147992909" lean="13.875405302480523" doubleSupport="0.39254052353842533" footSpread="0.7625978337930344" gain="18.21630094724529" pitchFeedback="-1.889827496524423" rollFeedback="-0.25076611905664814"/>
</behavior>
