<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: the ankles pitch forward and the hips bend until the robot tips over forward and falls. -->
<behavior name="LeanFall" type="SlotBehavior">
  <slot name="lean" delta="0.6">
    <move id="llj5" angle="-30"/> <move id="rlj5" angle="-30"/> <move id="llj3" angle="60"/> <move id="rlj3" angle="60"/>
  </slot>
  <slot name="hold" delta="2.0">
    <move id="llj5" angle="-30"/>
  </slot>
</behavior>
