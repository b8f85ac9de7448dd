<?xml version="1.0" encoding="UTF-8"?>
<!-- The forward kick as optimized by configs/thesis/forward_kick_cmaes.cfg (CMA-ES, seed 1;
     docs/results.md), its best.xml: 3.3 m on average over 50 fresh experiments with beam and
     sensor noise and no fall, against 2.4 m and 40% falls for the hand-made one. The start of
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
  <slot name="shiftWeight" delta="0.4279801731320057">
    <move id="llj2" angle="-10.204635858566967"/>
    <move id="rlj2" angle="-5.423322027590126"/>
    <move id="llj6" angle="14.887139997246067"/>
    <move id="rlj6" angle="9.750131248216611"/>
    <move id="llj3" angle="16.450150083481653"/>
    <move id="llj4" angle="-25.792095700381118"/>
    <move id="llj5" angle="6.696183500459954"/>
  </slot>
  <slot name="balance" delta="0.03138472745135268">
    <move id="laj2" angle="28.536500777975792"/>
    <move id="raj2" angle="-27.787840867807176"/>
  </slot>
  <slot name="liftLeg" delta="0.10373452171935152">
    <move id="rlj3" angle="28.818795972339426"/>
    <move id="rlj4" angle="-64.07985167349474"/>
    <move id="rlj5" angle="38.50701240239362"/>
  </slot>
  <slot name="drawBack" delta="0.295272657001841">
    <move id="rlj3" angle="-2.5635224235776453"/>
    <move id="rlj4" angle="-82.26482939541238"/>
    <move id="rlj5" angle="51.387195342299805"/>
    <move id="laj1" angle="-57.36559868831922"/>
  </slot>
  <slot name="swing" delta="0.05237458854854318">
    <move id="rlj3" angle="64.37606632327281"/>
    <move id="rlj4" angle="-30.71174021838831"/>
    <move id="rlj5" angle="13.93490847863728"/>
    <move id="laj1" angle="-114.30407164334459"/>
  </slot>
  <slot name="followThrough" delta="0.21156895499535217">
    <move id="rlj3" angle="34.504107223851925"/>
    <move id="rlj4" angle="-12.00241063914813"/>
  </slot>
  <slot name="retract" delta="0.08668613745029002">
    <move id="rlj3" angle="35.575782909201514"/>
    <move id="rlj4" angle="-54.36410018414564"/>
    <move id="rlj5" angle="27.290520017198872"/>
    <move id="laj1" angle="-82.90659350585273"/>
  </slot>
  <slot name="lower" delta="0.030421222915885948">
    <move id="rlj3" angle="16.55763760800976"/>
    <move id="rlj4" angle="-37.74916504739441"/>
    <move id="rlj5" angle="17.367005586189578"/>
    <move id="laj2" angle="11.42331696701975"/>
    <move id="raj2" angle="-16.871107603288433"/>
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
