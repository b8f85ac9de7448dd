<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: a ball sent rolling at 4.0 m/s along +x from (0.5, 1.5), the robot standing by. -->
<behavior name="BallRollFast" type="SlotBehavior">
  <slot name="stand" delta="0.1">
    <move id="llj3" angle="20"/> <move id="rlj3" angle="20"/> <move id="llj4" angle="-40"/> <move id="rlj4" angle="-40"/> <move id="llj5" angle="20"/> <move id="rlj5" angle="20"/> <move id="llj2" angle="0"/> <move id="rlj2" angle="0"/> <move id="llj6" angle="0"/> <move id="rlj6" angle="0"/> <move id="laj1" angle="-90"/> <move id="raj1" angle="-90"/> <move id="laj2" angle="10"/> <move id="raj2" angle="-10"/>
  </slot>
</behavior>
