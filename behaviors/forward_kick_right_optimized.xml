<?xml version="1.0" encoding="UTF-8"?>
<!-- The forward kick as optimized by configs/thesis/forward_kick_cmaes.cfg (CMA-ES, seed 1;
     docs/results.md), its best.xml: 2.8-3.2 m on average over fresh experiments with beam and
     sensor noise and 0-4% falls, against 2.7 m and 30% falls for the hand-made one. The start
     of the distance kicks, as in the thesis (§3.4.3). -->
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
  <slot name="shiftWeight" delta="0.5395770092373373">
    <move id="llj2" angle="-11.694134724820366"/>
    <move id="rlj2" angle="-15.860468330507338"/>
    <move id="llj6" angle="15.62367681760212"/>
    <move id="rlj6" angle="16.803460203929532"/>
    <move id="llj3" angle="20.991094886617592"/>
    <move id="llj4" angle="-28.656940969091412"/>
    <move id="llj5" angle="14.584957718573822"/>
  </slot>
  <slot name="balance" delta="0.02060649574977136">
    <move id="laj2" angle="33.81149869670885"/>
    <move id="raj2" angle="-32.31494356433447"/>
  </slot>
  <slot name="liftLeg" delta="0.09321371909736606">
    <move id="rlj3" angle="30.473243329400525"/>
    <move id="rlj4" angle="-68.0824074959794"/>
    <move id="rlj5" angle="39.910586442177724"/>
  </slot>
  <slot name="drawBack" delta="0.2948726611733794">
    <move id="rlj3" angle="-5.82871351050579"/>
    <move id="rlj4" angle="-87.04722872257679"/>
    <move id="rlj5" angle="50.94622557099767"/>
    <move id="laj1" angle="-58.777249416808175"/>
  </slot>
  <slot name="swing" delta="0.16380881752136162">
    <move id="rlj3" angle="61.10471034130991"/>
    <move id="rlj4" angle="-34.53544306789489"/>
    <move id="rlj5" angle="8.527829122174825"/>
    <move id="laj1" angle="-113.38298462792088"/>
  </slot>
  <slot name="followThrough" delta="0.05346971532077802">
    <move id="rlj3" angle="33.053403992519236"/>
    <move id="rlj4" angle="-9.566844975668834"/>
  </slot>
  <slot name="retract" delta="0.11710807500082482">
    <move id="rlj3" angle="27.932182904189617"/>
    <move id="rlj4" angle="-62.3404653051175"/>
    <move id="rlj5" angle="32.96441508620399"/>
    <move id="laj1" angle="-90.08486854870807"/>
  </slot>
  <slot name="lower" delta="0.2426248164536054">
    <move id="rlj3" angle="17.51898799525636"/>
    <move id="rlj4" angle="-38.583705180063625"/>
    <move id="rlj5" angle="24.454747329278643"/>
    <move id="laj2" angle="10.9494844435484"/>
    <move id="raj2" angle="-4.322106216598174"/>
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
