<?xml version="1.0" encoding="UTF-8"?>
<!-- Side kick (thesis §3.4.1): 6 slots, the first and the last reset the pose and are not
     optimized. The right leg carries the weight; the left leg lifts, swings out to the left and
     strikes the ball sideways (+y). Hand-made starting point for the optimizer, written for
     SimSpark's NAO and tuned by hand on the Simbody NAO: the ball goes about 1.4 m in the fast
     mode and 1.3 m in the compliant one. -->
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
    <move id="llj2" angle="-14"/>   <move id="rlj2" angle="10"/>
    <move id="llj6" angle="7"/>  <move id="rlj6" angle="-8"/>
  </slot>
  <slot name="liftLeg" delta="0.4">
    <move id="llj3" angle="41"/>  <move id="llj4" angle="-71"/> <move id="llj5" angle="56"/>
    <move id="raj2" angle="-40"/>
  </slot>
  <slot name="legOut" delta="0.25">
    <move id="llj2" angle="44"/>  <move id="llj6" angle="-30"/>
    <move id="rlj6" angle="-25"/>
  </slot>
  <slot name="strike" delta="0.08">
    <move id="llj2" angle="11"/>  <move id="llj4" angle="-34"/> <move id="llj5" angle="20"/>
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
