<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeft (planning domain II): a turn on the spot, counter-clockwise, for Simbody. One gait cycle (two steps); lengths in cm.
     Re-tuned after the hip yaw-pitch axis was corrected (the joint turns a toe outward; docs/walking.md), from the
     server's RotLeft, by configs/walk/optimize_RotLeft.cfg on Simbody (1,200 evaluations, 68 s): about 150-165 deg/s on
     Simbody with 5 cm lifts, a turn Simbody's floor allows and the server's twin does not (it falls there; for the
     server, ../RotLeft.xml). -->
<behavior name="RotLeft" type="GaitBehavior" cycles="1">
  <gait stepTime="0.160371742269726" stepX="1.1640495315908175" stepY="0" turn="33.54120482547749" stepHeight="5.313308825586709" sway="1.7661225507935183" hipHeight="18.662211841904412" lean="-0.6965445271813939" doubleSupport="28.99252512140705" footSpread="0.4366553132835665" gain="39.38817404560026" pitchFeedback="1.7300693107634684" rollFeedback="-1.4227504554091253"/>
</behavior>
