<?xml version="1.0" encoding="UTF-8"?>
<!-- Side kick (thesis §3.4.1): 6 slots, the first and the last reset the pose and are not
     optimized. The right leg carries the weight; the left leg swings out to the left and
     strikes the ball sideways (+y). Hand-made starting point for the optimizer, written for
     SimSpark's NAO (joint names and conventions); not yet tuned on a simulator. -->
<behavior name="SideKickLeft" type="SlotBehavior">
  <slot name="reset" delta="0.3">
    <move id="llj3" angle="20"/>  <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>  <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>   <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>   <move id="rlj6" angle="0"/>
    <move id="laj1" angle="-90"/> <move id="raj1" angle="-90"/>
  </slot>
  <slot name="shiftWeight" delta="0.4">
    <move id="llj2" angle="8"/>   <move id="rlj2" angle="8"/>
    <move id="llj6" angle="-8"/>  <move id="rlj6" angle="-8"/>
  </slot>
  <slot name="liftLeg" delta="0.4">
    <move id="llj3" angle="35"/>  <move id="llj4" angle="-70"/> <move id="llj5" angle="35"/>
    <move id="raj2" angle="-40"/>
  </slot>
  <slot name="legOut" delta="0.3">
    <move id="llj2" angle="35"/>  <move id="llj6" angle="-25"/>
    <move id="rlj6" angle="-12"/>
  </slot>
  <slot name="strike" delta="0.1">
    <move id="llj2" angle="10"/>  <move id="llj4" angle="-40"/> <move id="llj5" angle="20"/>
  </slot>
  <slot name="resetEnd" delta="0.5">
    <move id="llj3" angle="20"/>  <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>  <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>   <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>   <move id="rlj6" angle="0"/>
    <move id="raj2" angle="-10"/>
  </slot>
</behavior>
