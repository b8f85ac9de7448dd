<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise, with lifted feet. RotLeft.xml's second optimum
     mirrored with its turn at -41 deg (8 of 20 twin runs of 20 cycles fell mirrored: the robot is not quite
     symmetric), then optimized with the turn fixed (configs/walk/optimize_RotRight.cfg on the server's twin with beam
     noise, 1,200 evaluations, 7 min): 0 of 20 fall on the twin at 62 deg/s; on the server 66 deg/s without noise,
     66-70 with. One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.30407786533497405" stepX="-0.8071386275009206" stepY="0" turn="-41" stepHeight="0.8479388825010632" sway="1.021529318073058" hipHeight="20.21221096310571" lean="2.602405066906639" doubleSupport="27.934896334873866" footSpread="0.06488428115852563" gain="39.08591467229074" pitchFeedback="-0.6405188178197425" rollFeedback="-0.10352065769874286"/>
</behavior>
