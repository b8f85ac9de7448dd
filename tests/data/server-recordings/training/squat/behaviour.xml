<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: a squat, hips 50, knees -100, ankles 50 deg in 1 s, held 0.5 s, and back up in 1 s. -->
<behavior name="Squat" type="SlotBehavior">
  <slot name="down" delta="1.0">
    <move id="llj3" angle="50"/> <move id="rlj3" angle="50"/> <move id="llj4" angle="-100"/> <move id="rlj4" angle="-100"/> <move id="llj5" angle="50"/> <move id="rlj5" angle="50"/>
  </slot>
  <slot name="hold" delta="0.5">
    <move id="llj3" angle="50"/>
  </slot>
  <slot name="up" delta="1.0">
    <move id="llj3" angle="20"/> <move id="rlj3" angle="20"/> <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/> <move id="llj5" angle="20"/> <move id="rlj5" angle="20"/>
  </slot>
</behavior>
