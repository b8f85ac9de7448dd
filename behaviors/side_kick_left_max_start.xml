<?xml version="1.0" encoding="UTF-8"?>
<!-- The start of the strongest side kick's search (docs/results.md): the side kick of the
     README's main job (configs/thesis/side_kick_cmaes.cfg on Simbody, seed 1), tuned on the
     server's twin by the same config (--simulator configs/simulation/ode_beam_noise.cfg) and by
     configs/thesis/side_kick_max_noise_free_cmaes.cfg (--simulator configs/simulation/ode.cfg),
     2.44 m on the server; then given more moves by hand, each at the angle its joint already
     had, so the kick is the same: legOut moves the kicking leg's hip pitch, knee and ankle pitch
     and the support leg's hip roll, strike the kicking leg's hip pitch and ankle roll and the
     support leg's hip and ankle roll. -->
<behavior name="SideKickLeft" type="SlotBehavior">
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
  <slot name="shiftWeight" delta="0.11403816811735894">
    <move id="llj2" angle="-13.96341360242345"/>
    <move id="rlj2" angle="4.689708008509032"/>
    <move id="llj6" angle="3.127595915813094"/>
    <move id="rlj6" angle="1.1691586440875836"/>
  </slot>
  <slot name="liftLeg" delta="0.10342988656886687">
    <move id="llj3" angle="29.27251070868826"/>
    <move id="llj4" angle="-65.58034253315792"/>
    <move id="llj5" angle="41.675004031364004"/>
    <move id="raj2" angle="-42.03284423452656"/>
  </slot>
  <slot name="legOut" delta="0.071927348649558">
    <move id="llj2" angle="32.41537754143832"/>
    <move id="llj6" angle="-30.994871687944062"/>
    <move id="rlj6" angle="-21.24511732170177"/>
    <move id="llj3" angle="29.27251070868826"/>
    <move id="llj4" angle="-65.58034253315792"/>
    <move id="llj5" angle="41.675004031364004"/>
    <move id="rlj2" angle="4.689708008509032"/>
  </slot>
  <slot name="strike" delta="0.08508029721221316">
    <move id="llj2" angle="18.718561460317765"/>
    <move id="llj4" angle="-31.882269783993404"/>
    <move id="llj5" angle="25.337696466914878"/>
    <move id="llj3" angle="29.27251070868826"/>
    <move id="llj6" angle="-30.994871687944062"/>
    <move id="rlj2" angle="4.689708008509032"/>
    <move id="rlj6" angle="-21.24511732170177"/>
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
    <move id="raj2" angle="-10"/>
  </slot>
</behavior>
