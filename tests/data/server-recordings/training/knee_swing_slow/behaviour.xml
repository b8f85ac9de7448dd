<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: the right knee bends -40 -> -80 -> -20 -> -40 deg, 0.6 s a slot, standing. -->
<behavior name="KneeSwingSlow" type="SlotBehavior">
  <slot name="bend" delta="0.6">
    <move id="rlj4" angle="-80"/>
  </slot>
  <slot name="stretch" delta="0.6">
    <move id="rlj4" angle="-20"/>
  </slot>
  <slot name="return" delta="0.6">
    <move id="rlj4" angle="-40"/>
  </slot>
</behavior>
