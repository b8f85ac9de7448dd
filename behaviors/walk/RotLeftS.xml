<?xml version="1.0" encoding="UTF-8"?>
<!-- RotLeftS (planning domains I and II on the server): a small turn on the spot, counter-clockwise: RotLeft.xml
     with its turn set from 41 to 15 deg a cycle, nothing else changed. Plans need headings finer than RotLeft's
     steps (FrontF wants the ball within 10 deg, the goal 15 deg): with the large turns alone an exact plan
     reaches them by combinations (six left and five right, say), and each turn's spread makes them miss, so the
     plans turned back and forth, and the turns were where most plans fell. Measured: 14.3 deg a cycle over 20
     cycles on the server without noise (286 deg; the twin 290), 14.8 deg with a spread of 1.15 deg over 200
     calibrated cycles with beam noise (RotLeft: 34.5 deg, spread 12.7). One gait cycle (two steps); lengths in
     cm (docs/walking.md). -->
<behavior name="RotLeftS" type="GaitBehavior" cycles="1">
  <gait stepTime="0.3277367672010744" stepX="-0.5008495652248472" stepY="0" turn="15" stepHeight="1.5097255744579443" sway="1.1051549349714576" hipHeight="18.3389488647905" lean="2.945267481513918" doubleSupport="30.252645669305615" footSpread="-0.7429170346593605" gain="39.116273475673324" pitchFeedback="0.5327853382696152" rollFeedback="1.0544088869786952"/>
</behavior>
