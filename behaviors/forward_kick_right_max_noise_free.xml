<?xml version="1.0" encoding="UTF-8"?>
<!-- The strongest forward kick, first step: the best.xml of
     configs/thesis/forward_kick_max_noise_free_cmaes.cfg (CMA-ES on noise-free experiments,
     seed 1): 4.45 m ahead (0.3 m to the right) without noise, in 5.4 s. Under noise it averages
     3.5 m; forward_kick_max_cmaes.cfg starts from it (docs/results.md). -->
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
  <slot name="shiftWeight" delta="0.726029088339937">
    <move id="llj2" angle="1.9696136469043282"/>
    <move id="rlj2" angle="-9.439530359772483"/>
    <move id="llj6" angle="10.293126716091084"/>
    <move id="rlj6" angle="28.99594913316242"/>
    <move id="llj3" angle="31.86414881687229"/>
    <move id="llj4" angle="-13.119669594769336"/>
    <move id="llj5" angle="8.50907435239656"/>
  </slot>
  <slot name="balance" delta="0.6802752393313172">
    <move id="laj2" angle="8.238291233907688"/>
    <move id="raj2" angle="-31.572753552622945"/>
  </slot>
  <slot name="liftLeg" delta="0.0266174594455751">
    <move id="rlj3" angle="10.434474211976287"/>
    <move id="rlj4" angle="-75.49473214679759"/>
    <move id="rlj5" angle="17.92567867907874"/>
  </slot>
  <slot name="drawBack" delta="0.6300362773621409">
    <move id="rlj3" angle="-5.366936479150299"/>
    <move id="rlj4" angle="-101.42350664371551"/>
    <move id="rlj5" angle="29.276481556394444"/>
    <move id="laj1" angle="-21.512314247630123"/>
  </slot>
  <slot name="swing" delta="0.1343746963135415">
    <move id="rlj3" angle="81.40398413134464"/>
    <move id="rlj4" angle="-24.840962317956546"/>
    <move id="rlj5" angle="7.9878433575841825"/>
    <move id="laj1" angle="-102.85197745093967"/>
  </slot>
  <slot name="followThrough" delta="1.1368742819280588">
    <move id="rlj3" angle="10.513700894953299"/>
    <move id="rlj4" angle="-24.598010250910335"/>
  </slot>
  <slot name="retract" delta="0.5192051205499792">
    <move id="rlj3" angle="30.060869207099117"/>
    <move id="rlj4" angle="-53.85770296927087"/>
    <move id="rlj5" angle="26.323587212925926"/>
    <move id="laj1" angle="-53.98896619698214"/>
  </slot>
  <slot name="lower" delta="0.7184075631382187">
    <move id="rlj3" angle="17.604495951091707"/>
    <move id="rlj4" angle="-18.221456025863425"/>
    <move id="rlj5" angle="42.47211217336387"/>
    <move id="laj2" angle="19.097066239016627"/>
    <move id="raj2" angle="-18.176395002205606"/>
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
