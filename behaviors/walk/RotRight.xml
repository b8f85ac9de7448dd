<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise: RotLeft mirrored (turn negated; the gait mirrors the
     legs, and the feedback's signs hold for the mirrored motion).
     One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.3708619213382867" stepX="0.3324731848417556" stepY="0" turn="-29.85295937496399" stepHeight="1.2124894019258812" sway="1.4002959146547678" hipHeight="19.495164680376636" lean="2.395241275217913" doubleSupport="28.69843762871399" footSpread="0.15293122974679108" gain="39.77574341198167" pitchFeedback="-0.15662634127638175" rollFeedback="0.26849737029835563"/>
</behavior>
