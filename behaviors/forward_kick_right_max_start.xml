<?xml version="1.0" encoding="UTF-8"?>
<!-- The start of the server's forward kick (behaviors/forward_kick_right_optimized.xml):
     the best of configs/thesis/forward_kick_max_noise_free_cmaes.cfg on the twin from
     behaviors/forward_kick_right_max.xml (5.00 m), with the support leg's hip, knee and ankle pitch
     given moves in the draw-back and the swing, so that an optimizer can use the support leg in
     the strike (as the side kick's does). -->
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
  <slot name="shiftWeight" delta="1.0583412846750309">
    <move id="llj2" angle="1.7559502866058199"/>
    <move id="rlj2" angle="5.884025564352087"/>
    <move id="llj6" angle="12.68129738018791"/>
    <move id="rlj6" angle="15.126740251963898"/>
    <move id="llj3" angle="15.607870348197352"/>
    <move id="llj4" angle="-2.0420521530038833"/>
    <move id="llj5" angle="9.807923217912222"/>
  </slot>
  <slot name="balance" delta="0.3367335728990325">
    <move id="laj2" angle="17.358160939002644"/>
    <move id="raj2" angle="-32.166687437515684"/>
  </slot>
  <slot name="liftLeg" delta="0.897801492262302">
    <move id="rlj3" angle="25.04532808467522"/>
    <move id="rlj4" angle="-72.30837628440369"/>
    <move id="rlj5" angle="8.65827474889083"/>
  </slot>
  <slot name="drawBack" delta="1.490930394346215">
    <move id="rlj3" angle="9.047725902077302"/>
    <move id="rlj4" angle="-116.40134537191422"/>
    <move id="rlj5" angle="41.481056672938905"/>
    <move id="laj1" angle="-48.29371199233991"/>
    <move id="llj3" angle="15.607870348197352"/>
    <move id="llj4" angle="-2.0420521530038833"/>
    <move id="llj5" angle="9.807923217912222"/>
  </slot>
  <slot name="swing" delta="0.13944278434681773">
    <move id="rlj3" angle="90.68844267061341"/>
    <move id="rlj4" angle="-18.649964255880903"/>
    <move id="rlj5" angle="14.866321079837924"/>
    <move id="laj1" angle="-109.22861524188107"/>
    <move id="llj3" angle="15.607870348197352"/>
    <move id="llj4" angle="-2.0420521530038833"/>
    <move id="llj5" angle="9.807923217912222"/>
  </slot>
  <slot name="followThrough" delta="1.1992316804219674">
    <move id="rlj3" angle="7.465655633116182"/>
    <move id="rlj4" angle="-14.777668300286695"/>
  </slot>
  <slot name="retract" delta="0.9214056038620801">
    <move id="rlj3" angle="27.48303083878887"/>
    <move id="rlj4" angle="-50.629590335795406"/>
    <move id="rlj5" angle="12.849275615379335"/>
    <move id="laj1" angle="-62.27990011320664"/>
  </slot>
  <slot name="lower" delta="0.7811961609962115">
    <move id="rlj3" angle="14.329585778708289"/>
    <move id="rlj4" angle="-29.333714669893467"/>
    <move id="rlj5" angle="61.727738119292574"/>
    <move id="laj2" angle="5.021801646100073"/>
    <move id="raj2" angle="-11.249532953889709"/>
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
