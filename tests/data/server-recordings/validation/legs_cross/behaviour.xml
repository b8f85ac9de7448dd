<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: both hips roll inward until the feet and shanks pass through each other (the robot's
     parts do not collide on the server): its rule on self-collisions freezes both legs for 1 s. -->
<behavior name="LegsCross" type="SlotBehavior">
  <slot name="crossIn" delta="0.4">
    <move id="llj2" angle="-25"/> <move id="rlj2" angle="25"/> <move id="llj6" angle="25"/> <move id="rlj6" angle="-25"/>
  </slot>
  <slot name="hold" delta="1.0">
    <move id="llj2" angle="-25"/>
  </slot>
  <slot name="uncross" delta="0.4">
    <move id="llj2" angle="0"/> <move id="rlj2" angle="0"/> <move id="llj6" angle="0"/> <move id="rlj6" angle="0"/>
  </slot>
</behavior>
