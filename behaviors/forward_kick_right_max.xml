<?xml version="1.0" encoding="UTF-8"?>
<!-- The strongest forward kick: the best.xml of configs/thesis/forward_kick_max_cmaes.cfg
     (CMA-ES under beam and sensor noise, seed 1, from forward_kick_right_max_noise_free.xml):
     4.2 m straight ahead on average over 50 fresh noisy experiments, no fall, in 5.3 s. The
     start of the distance kicks (docs/results.md). -->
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
  <slot name="shiftWeight" delta="1.0813396461765357">
    <move id="llj2" angle="-0.4681819208303395"/>
    <move id="rlj2" angle="-7.461056182954702"/>
    <move id="llj6" angle="14.66272209213357"/>
    <move id="rlj6" angle="24.935124411581842"/>
    <move id="llj3" angle="30.92473408163116"/>
    <move id="llj4" angle="-15.65018813753006"/>
    <move id="llj5" angle="16.88658421142128"/>
  </slot>
  <slot name="balance" delta="0.19284463173705013">
    <move id="laj2" angle="13.755081557389591"/>
    <move id="raj2" angle="-31.970683766998796"/>
  </slot>
  <slot name="liftLeg" delta="0.5348624506786852">
    <move id="rlj3" angle="16.526212895292275"/>
    <move id="rlj4" angle="-71.38453809577899"/>
    <move id="rlj5" angle="17.03780423703349"/>
  </slot>
  <slot name="drawBack" delta="0.5212395538253054">
    <move id="rlj3" angle="5.884472426063477"/>
    <move id="rlj4" angle="-106.68353346913946"/>
    <move id="rlj5" angle="32.79504342079092"/>
    <move id="laj1" angle="-25.40594633254615"/>
  </slot>
  <slot name="swing" delta="0.13826020876013517">
    <move id="rlj3" angle="83.14534832718373"/>
    <move id="rlj4" angle="-24.20339235634191"/>
    <move id="rlj5" angle="5.402368339986669"/>
    <move id="laj1" angle="-100.68385039032273"/>
  </slot>
  <slot name="followThrough" delta="0.8277886949635046">
    <move id="rlj3" angle="16.65745110012567"/>
    <move id="rlj4" angle="-17.444814508598867"/>
  </slot>
  <slot name="retract" delta="0.5641910534642597">
    <move id="rlj3" angle="34.092553236657636"/>
    <move id="rlj4" angle="-58.48002275532748"/>
    <move id="rlj5" angle="22.73427774364808"/>
    <move id="laj1" angle="-64.13334768948465"/>
  </slot>
  <slot name="lower" delta="0.6365633821164552">
    <move id="rlj3" angle="26.032350520629535"/>
    <move id="rlj4" angle="-26.279582685086787"/>
    <move id="rlj5" angle="46.79516076428048"/>
    <move id="laj2" angle="15.158686001615"/>
    <move id="raj2" angle="-10.83597523056443"/>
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
