<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: the weight over the right leg, the left foot lifted and held 2 s, then put down. -->
<behavior name="OneLegStand" type="SlotBehavior">
  <slot name="shiftWeight" delta="0.4">
    <move id="llj2" angle="-14"/> <move id="rlj2" angle="10"/> <move id="llj6" angle="7"/> <move id="rlj6" angle="-8"/>
  </slot>
  <slot name="liftLeg" delta="0.4">
    <move id="llj3" angle="41"/> <move id="llj4" angle="-71"/> <move id="llj5" angle="56"/>
  </slot>
  <slot name="hold" delta="2.0">
    <move id="llj3" angle="41"/>
  </slot>
  <slot name="lower" delta="0.4">
    <move id="llj3" angle="20"/> <move id="llj4" angle="-40"/> <move id="llj5" angle="20"/>
  </slot>
  <slot name="back" delta="0.4">
    <move id="llj2" angle="0"/> <move id="rlj2" angle="0"/> <move id="llj6" angle="0"/> <move id="rlj6" angle="0"/>
  </slot>
</behavior>
