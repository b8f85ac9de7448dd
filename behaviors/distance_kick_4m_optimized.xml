<?xml version="1.0" encoding="UTF-8"?>
<!-- A 4 m forward kick for the official server (thesis section 3.4.3, table 3.8; docs/results.md). From
     behaviors/forward_kick_right_optimized.xml, on the server's twin with beam noise, seed 1, two stages scored by
     the kick_to_point objective (minus the miss of the point 4 m straight ahead):
     configs/kicks/optimize_distance_kick_4m.cfg (5 experiments a candidate, 500 candidates, 3.5 min) and
     optimize_distance_kick_4m_refine.cfg from its best (10 experiments, 300 candidates, 5 min). On rcssserver3d
     0.7.3: 4.09 m without noise; with beam noise 3.86 m on average over 120 experiments (median 4.04), 84% of them
     within 0.3 m of 4 m, no fall (a kick in 40 misses the ball or half-strikes it). Simbody: 2.81 m, no fall. -->
<behavior name="ForwardKickRight" type="SlotBehavior">
  <slot name="reset" delta="0.3">
    <move id="llj3" angle="20"/>
    <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/>
    <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>
    <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>
    <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>
    <move id="rlj6" angle="0"/>
    <move id="laj1" angle="-90"/>
    <move id="raj1" angle="-90"/>
  </slot>
  <slot name="shiftWeight" delta="1.4404914046219066">
    <move id="llj2" angle="12.151678876847935"/>
    <move id="rlj2" angle="0.5930024688345747"/>
    <move id="llj6" angle="13.518975983126516"/>
    <move id="rlj6" angle="32.36872019052059"/>
    <move id="llj3" angle="45.08089414710582"/>
    <move id="llj4" angle="-13.469507764855146"/>
    <move id="llj5" angle="7.1342053755610495"/>
  </slot>
  <slot name="balance" delta="0.6585432997113911">
    <move id="laj2" angle="24.56048983722906"/>
    <move id="raj2" angle="-14.438149784141867"/>
  </slot>
  <slot name="liftLeg" delta="0.2286073092801136">
    <move id="rlj3" angle="39.05890172192347"/>
    <move id="rlj4" angle="-52.14845386536629"/>
    <move id="rlj5" angle="12.423988669626397"/>
  </slot>
  <slot name="drawBack" delta="0.6466198058392956">
    <move id="rlj3" angle="6.096265510582831"/>
    <move id="rlj4" angle="-87.80943917795358"/>
    <move id="rlj5" angle="28.763918816542333"/>
    <move id="laj1" angle="-32.81721572701487"/>
    <move id="llj3" angle="16.81789433188692"/>
    <move id="llj4" angle="-10.890697111704588"/>
    <move id="llj5" angle="21.954578449200515"/>
  </slot>
  <slot name="swing" delta="0.0857560164579288">
    <move id="rlj3" angle="72.2200968109992"/>
    <move id="rlj4" angle="-12.032776950423072"/>
    <move id="rlj5" angle="-13.159465799915626"/>
    <move id="laj1" angle="-89.86888885487366"/>
    <move id="llj3" angle="34.2134532638725"/>
    <move id="llj4" angle="-11.87798848365036"/>
    <move id="llj5" angle="6.744670246586483"/>
  </slot>
  <slot name="followThrough" delta="0.9330918585430492">
    <move id="rlj3" angle="1.761916083798884"/>
    <move id="rlj4" angle="-2.9498668621757353"/>
  </slot>
  <slot name="retract" delta="1.257229302744848">
    <move id="rlj3" angle="28.085628374962198"/>
    <move id="rlj4" angle="-58.472419357114774"/>
    <move id="rlj5" angle="-10.404367458256928"/>
    <move id="laj1" angle="-42.5628532242759"/>
  </slot>
  <slot name="lower" delta="0.8382834382451206">
    <move id="rlj3" angle="-9.756516320448771"/>
    <move id="rlj4" angle="-24.51768740180462"/>
    <move id="rlj5" angle="56.50179010257913"/>
    <move id="laj2" angle="8.569410191559484"/>
    <move id="raj2" angle="-13.179013839809143"/>
  </slot>
  <slot name="resetEnd" delta="0.5">
    <move id="llj3" angle="20"/>
    <move id="rlj3" angle="20"/>
    <move id="llj4" angle="-40"/>
    <move id="rlj4" angle="-40"/>
    <move id="llj5" angle="20"/>
    <move id="rlj5" angle="20"/>
    <move id="llj2" angle="0"/>
    <move id="rlj2" angle="0"/>
    <move id="llj6" angle="0"/>
    <move id="rlj6" angle="0"/>
  </slot>
</behavior>
