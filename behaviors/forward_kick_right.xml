<?xml version="1.0" encoding="UTF-8"?>
<!-- Forward kick (thesis §3.4.2): 10 slots, the first and the last reset the pose and are not
     optimized. The weight moves onto the left leg (straighter, for foot clearance), the right
     leg lifts, draws back with the knee bent and swings through the ball (+x) snapping the knee
     straight, then returns. Hand-made starting point for the optimizer, written for SimSpark's
     NAO and tried by hand on the Simbody NAO (fast mode): the ball goes about 4 m without noise;
     with the optimization configs' beam and sensor noise the robot falls in about 30% of the
     experiments (2.7 m on average). forward_kick_right_optimized.xml does better. -->
<behavior name="ForwardKickRight" type="SlotBehavior">
  <slot name="reset" delta="0.3">
    <move id="llj3" angle="20"/>  <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>  <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>   <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>   <move id="rlj6" angle="0"/>
    <move id="laj1" angle="-90"/> <move id="raj1" angle="-90"/>
  </slot>
  <slot name="shiftWeight" delta="0.4">
    <move id="llj2" angle="-10"/> <move id="rlj2" angle="-10"/>
    <move id="llj6" angle="10"/>  <move id="rlj6" angle="10"/>
    <move id="llj3" angle="15"/>  <move id="llj4" angle="-30"/> <move id="llj5" angle="15"/>
  </slot>
  <slot name="balance" delta="0.2">
    <move id="laj2" angle="30"/>  <move id="raj2" angle="-30"/>
  </slot>
  <slot name="liftLeg" delta="0.3">
    <move id="rlj3" angle="26"/>  <move id="rlj4" angle="-63"/> <move id="rlj5" angle="38"/>
  </slot>
  <slot name="drawBack" delta="0.3">
    <move id="rlj3" angle="-6"/>  <move id="rlj4" angle="-81"/> <move id="rlj5" angle="51"/>
    <move id="laj1" angle="-60"/>
  </slot>
  <slot name="swing" delta="0.16">
    <move id="rlj3" angle="62"/>  <move id="rlj4" angle="-39"/> <move id="rlj5" angle="11"/>
    <move id="laj1" angle="-120"/>
  </slot>
  <slot name="followThrough" delta="0.1">
    <move id="rlj3" angle="35"/>  <move id="rlj4" angle="-9"/>
  </slot>
  <slot name="retract" delta="0.3">
    <move id="rlj3" angle="30"/>  <move id="rlj4" angle="-60"/> <move id="rlj5" angle="30"/>
    <move id="laj1" angle="-90"/>
  </slot>
  <slot name="lower" delta="0.3">
    <move id="rlj3" angle="20"/>  <move id="rlj4" angle="-40"/> <move id="rlj5" angle="20"/>
    <move id="laj2" angle="10"/>  <move id="raj2" angle="-10"/>
  </slot>
  <slot name="resetEnd" delta="0.5">
    <move id="llj3" angle="20"/>  <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>  <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>   <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>   <move id="rlj6" angle="0"/>
  </slot>
</behavior>
