<?xml version="1.0" encoding="UTF-8"?>
<!-- Probe: the right ankle pitch swings 20 -> 40 -> 5 -> 20 deg, 0.15 s a slot, standing. -->
<behavior name="AnkleSwingFast" type="SlotBehavior">
  <slot name="up" delta="0.15">
    <move id="rlj5" angle="40"/>
  </slot>
  <slot name="down" delta="0.15">
    <move id="rlj5" angle="5"/>
  </slot>
  <slot name="return" delta="0.15">
    <move id="rlj5" angle="20"/>
  </slot>
</behavior>
