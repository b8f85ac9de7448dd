<?xml version="1.0" encoding="UTF-8"?>
<!-- The strongest side kick without noise: the best.xml of
     configs/thesis/side_kick_max_noise_free_cmaes.cfg on the server's twin (seed 1,
     --simulator configs/simulation/ode.cfg), from side_kick_left_max_start.xml: 5.45 m to the
     left on the twin and on rcssserver3d 0.7.3, no fall, in 4.5 s. The start of
     configs/thesis/side_kick_max_cmaes.cfg (docs/results.md). -->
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
  <slot name="shiftWeight" delta="1.230658759633488">
    <move id="llj2" angle="-22.024557614730604"/>
    <move id="rlj2" angle="9.540117442596745"/>
    <move id="llj6" angle="-10.78016279360313"/>
    <move id="rlj6" angle="-18.41575922086309"/>
  </slot>
  <slot name="liftLeg" delta="0.4351845046806169">
    <move id="llj3" angle="19.965184395798424"/>
    <move id="llj4" angle="-77.64973212140724"/>
    <move id="llj5" angle="58.85697517130594"/>
    <move id="raj2" angle="-34.487724917726425"/>
  </slot>
  <slot name="legOut" delta="0.9366404084077904">
    <move id="llj2" angle="23.46417219287158"/>
    <move id="llj6" angle="0.7417372595401979"/>
    <move id="rlj6" angle="-3.1355296844421296"/>
    <move id="llj3" angle="7.147895948479693"/>
    <move id="llj4" angle="-41.70352269164616"/>
    <move id="llj5" angle="30.853825867047505"/>
    <move id="rlj2" angle="-24.67907269490711"/>
  </slot>
  <slot name="strike" delta="1.0713929858885176">
    <move id="llj2" angle="34.2130797929826"/>
    <move id="llj4" angle="-32.935277301320326"/>
    <move id="llj5" angle="31.201747294952472"/>
    <move id="llj3" angle="-10.707454206554196"/>
    <move id="llj6" angle="-15.838830654105855"/>
    <move id="rlj2" angle="-25.122630953967555"/>
    <move id="rlj6" angle="10.076905569732087"/>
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
