<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise, for Simbody. One gait cycle (two steps); lengths in cm.
     Re-tuned after the hip yaw-pitch axis was corrected (docs/walking.md), from the server's RotRight, by
     configs/walk/optimize_RotRight.cfg on Simbody (1,200 evaluations, about a minute); RotLeft.xml here mirrored
     fell in 8 of 10 runs. For the server, ../RotRight.xml. -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.192867742157167" stepX="0.6409293711678435" stepY="0" turn="-30.687535364632698" stepHeight="1.007064762896603" sway="1.1945443989212616" hipHeight="18.838181471312957" lean="4.5038446022373115" doubleSupport="30.142301139988113" footSpread="1.5877374540560867" gain="40.65630087278705" pitchFeedback="-1.3986174146629546" rollFeedback="-0.8629075750937724"/>
</behavior>
