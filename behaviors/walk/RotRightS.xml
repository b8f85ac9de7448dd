<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRightS (planning domains I and II on the server): a small turn on the spot, clockwise: RotRight.xml with its
     turn set from -41 to -15 deg a cycle, nothing else changed. Plans need headings finer than RotRight's steps
     (FrontF wants the ball within 10 deg, the goal 15 deg): with the large turns alone an exact plan reaches
     them by combinations (six left and five right, say), and each turn's spread makes them miss, so the plans
     turned back and forth, and the turns were where most plans fell. Measured: -13.7 deg a cycle over 20 cycles
     on the server without noise (-274 deg; the twin -272), -13.6 deg with a spread of 1.42 deg over 200
     calibrated cycles with beam noise (RotRight: -40.9 deg, spread 4.8). One gait cycle (two steps); lengths in
     cm (docs/walking.md). -->
<behavior name="RotRightS" type="GaitBehavior" cycles="1">
  <gait stepTime="0.33380606753064873" stepX="-0.8071386275009206" stepY="0" turn="-15" stepHeight="1.5712180113824075" sway="1.6119633574982895" hipHeight="19.17463562795742" lean="2.4802250589894372" doubleSupport="28.94641009050952" footSpread="1.126372759194299" gain="37.61661369999601" pitchFeedback="-0.3263831651604481" rollFeedback="-0.14767689011831311"/>
</behavior>
