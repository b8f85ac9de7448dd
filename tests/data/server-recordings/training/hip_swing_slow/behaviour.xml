<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: the right hip pitch swings 20 -> 50 -> 0 -> 20 deg, 0.6 s a slot, standing. -->
<behavior name="HipSwingSlow" type="SlotBehavior">
  <slot name="forward" delta="0.6">
    <move id="rlj3" angle="50"/>
  </slot>
  <slot name="back" delta="0.6">
    <move id="rlj3" angle="0"/>
  </slot>
  <slot name="return" delta="0.6">
    <move id="rlj3" angle="20"/>
  </slot>
</behavior>
