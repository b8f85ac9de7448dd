<?xml version="1.0" encoding="UTF-8"?>
<!-- The forward kick as optimized on the official server's contact by
     configs/thesis/forward_kick_server_contact_cmaes.cfg (CMA-ES, seed 1), its best.xml: 5.1 m
     on average over 50 fresh noisy experiments on that contact, no fall, in 1.74 s. On the
     default contact it is not tuned (docs/results.md, "On the server's contact"). -->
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
  <slot name="shiftWeight" delta="0.06671563090595833">
    <move id="llj2" angle="-8.485391492744782"/>
    <move id="rlj2" angle="-7.507761502594674"/>
    <move id="llj6" angle="13.149591408240799"/>
    <move id="rlj6" angle="15.545334108524653"/>
    <move id="llj3" angle="19.20224889090924"/>
    <move id="llj4" angle="-26.64023783892966"/>
    <move id="llj5" angle="11.717134360619061"/>
  </slot>
  <slot name="balance" delta="0.13683083621997752">
    <move id="laj2" angle="35.88564421095458"/>
    <move id="raj2" angle="-29.47185352814603"/>
  </slot>
  <slot name="liftLeg" delta="0.09064401738474087">
    <move id="rlj3" angle="26.52305761745695"/>
    <move id="rlj4" angle="-71.02294576896759"/>
    <move id="rlj5" angle="40.93852011290333"/>
  </slot>
  <slot name="drawBack" delta="0.1887965897000236">
    <move id="rlj3" angle="-5.257453574890862"/>
    <move id="rlj4" angle="-83.87556518443441"/>
    <move id="rlj5" angle="52.453604050903294"/>
    <move id="laj1" angle="-59.582883868611745"/>
  </slot>
  <slot name="swing" delta="0.08196413818161578">
    <move id="rlj3" angle="60.77101260577906"/>
    <move id="rlj4" angle="-29.255431348242688"/>
    <move id="rlj5" angle="20.134479167453364"/>
    <move id="laj1" angle="-116.88927872078479"/>
  </slot>
  <slot name="followThrough" delta="0.1655021302624764">
    <move id="rlj3" angle="33.52167867205587"/>
    <move id="rlj4" angle="-8.566571696055433"/>
  </slot>
  <slot name="retract" delta="0.1448637560551591">
    <move id="rlj3" angle="36.47985791231468"/>
    <move id="rlj4" angle="-55.367735892907724"/>
    <move id="rlj5" angle="27.949190877293926"/>
    <move id="laj1" angle="-78.3024201269823"/>
  </slot>
  <slot name="lower" delta="0.05550515694338945">
    <move id="rlj3" angle="22.065667322156493"/>
    <move id="rlj4" angle="-40.071721808489684"/>
    <move id="rlj5" angle="18.38429772858708"/>
    <move id="laj2" angle="11.591781166808659"/>
    <move id="raj2" angle="-19.257181117230616"/>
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
