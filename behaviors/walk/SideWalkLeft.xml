<?xml version="1.0" encoding="UTF-8"?>
<!-- SideWalkLeft (planning domain II): a side step to the left: every gait value but the turn free, tuned on the server's twin
     (configs/walk/optimize_SideWalkLeft.cfg with --simulator configs/simulation/ode_beam_noise.cfg).
     Then re-tuned on the twin to be entered from any two actions a plan makes before it
     (configs/walk/sequenced/optimize_SideWalkLeft.cfg).
     Server: 0.16 m/s left as calibrated, curving forward.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="SideWalkLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.30094394535514124" stepX="0.061961919311176394" stepY="8.922565749283079" turn="0" stepHeight="1.7298076908506632" sway="2.1484948154847583" hipHeight="15.757097748910805" lean="5.556545577788427" doubleSupport="27.51017189637277" footSpread="0.871930616694303" gain="38.16730956087374" pitchFeedback="0.40962621109518227" rollFeedback="0.09978243785983273"/>
</behavior>
