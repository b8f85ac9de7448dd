<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise: every gait value free, tuned on the server's twin
     (configs/walk/optimize_RotLeft.cfg with --simulator configs/simulation/ode_beam_noise.cfg). It shuffles (a 0.3 mm
     lift): with lifted feet the server's feet slip and the turn goes the other way. About 30 deg/s on the server; the sequenced re-tuning (configs/walk/sequenced/optimize_RotLeft.cfg) made it fall more and was not taken.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.2171727499189261" stepX="0.37980290401037653" stepY="0" turn="25.683194621272612" stepHeight="0.0030091025375498237" sway="0.38992754625901394" hipHeight="16.385688862072488" lean="3.8407162101875008" doubleSupport="29.66869572801636" footSpread="0.3390400836473273" gain="38.01605270571392" pitchFeedback="0.2727265895324672" rollFeedback="0.2756801346063803"/>
</behavior>
