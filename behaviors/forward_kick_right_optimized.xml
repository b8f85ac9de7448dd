<?xml version="1.0" encoding="UTF-8"?>
<!-- The forward kick as optimized by configs/thesis/forward_kick_cmaes.cfg (CMA-ES, seed 1;
     docs/results.md), its best.xml: 3.7 m on average over 50 fresh experiments with beam and
     sensor noise and no fall, against 2.7 m and 30% falls for the hand-made one. The start of
     the distance kicks, as in the thesis (§3.4.3). -->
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
  <slot name="shiftWeight" delta="0.4249588236021205">
    <move id="llj2" angle="-4.498066904753469"/>
    <move id="rlj2" angle="1.070649874445424"/>
    <move id="llj6" angle="10.375457631170404"/>
    <move id="rlj6" angle="13.847145242545476"/>
    <move id="llj3" angle="15.851428257431973"/>
    <move id="llj4" angle="-29.012588998467045"/>
    <move id="llj5" angle="8.22521832776774"/>
  </slot>
  <slot name="balance" delta="0.20976996286278238">
    <move id="laj2" angle="26.373988660781528"/>
    <move id="raj2" angle="-29.144811248257376"/>
  </slot>
  <slot name="liftLeg" delta="0.20485460906229758">
    <move id="rlj3" angle="19.261698906390137"/>
    <move id="rlj4" angle="-54.78998262682915"/>
    <move id="rlj5" angle="44.584434445132594"/>
  </slot>
  <slot name="drawBack" delta="0.43222302924510236">
    <move id="rlj3" angle="-8.915655314450564"/>
    <move id="rlj4" angle="-80.97115545044085"/>
    <move id="rlj5" angle="54.24107929351376"/>
    <move id="laj1" angle="-62.84958526245722"/>
  </slot>
  <slot name="swing" delta="0.09649404128441931">
    <move id="rlj3" angle="69.9552982574784"/>
    <move id="rlj4" angle="-34.45945715323472"/>
    <move id="rlj5" angle="18.606784981956284"/>
    <move id="laj1" angle="-117.40476466888961"/>
  </slot>
  <slot name="followThrough" delta="0.12938423539496693">
    <move id="rlj3" angle="42.27586656942573"/>
    <move id="rlj4" angle="-9.77574670515167"/>
  </slot>
  <slot name="retract" delta="0.16492424505493566">
    <move id="rlj3" angle="29.669847893522725"/>
    <move id="rlj4" angle="-71.35708915831141"/>
    <move id="rlj5" angle="25.79637097167053"/>
    <move id="laj1" angle="-91.47102832495091"/>
  </slot>
  <slot name="lower" delta="0.23079961107022512">
    <move id="rlj3" angle="25.758197054462748"/>
    <move id="rlj4" angle="-35.62688916411626"/>
    <move id="rlj5" angle="14.216248862962422"/>
    <move id="laj2" angle="15.228306312862255"/>
    <move id="raj2" angle="-0.2898112120742091"/>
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
