<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise: RotLeft mirrored (turn negated); its own optimization
     fell in 2 of 4 validation experiments, and the sequenced re-tuning made it fall more. About 27 deg/s on the server.
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.2171727499189261" stepX="0.37980290401037653" stepY="0" turn="-25.683194621272612" stepHeight="0.0030091025375498237" sway="0.38992754625901394" hipHeight="16.385688862072488" lean="3.8407162101875008" doubleSupport="29.66869572801636" footSpread="0.3390400836473273" gain="38.01605270571392" pitchFeedback="0.2727265895324672" rollFeedback="0.2756801346063803"/>
</behavior>
