<?xml version="1.0" encoding="UTF-8"?>
<!-- The optimized forward kick, for the official server (docs/results.md). Seed 1, in stages:
     configs/thesis/forward_kick_cmaes.cfg (CMA-ES, eq. 3.3) and forward_kick_max_cmaes.cfg on
     Simbody (behaviors/forward_kick_right_max.xml); on the server's twin
     (configs/simulation/ode.cfg) configs/thesis/forward_kick_max_noise_free_cmaes.cfg from it
     (5.00 m), the support leg given moves in the draw-back and the swing
     (behaviors/forward_kick_right_max_start.xml), and the same config again from there. On rcssserver3d 0.7.3: 5.41 m straight ahead without noise, 6.2 s. With beam
     noise (1 cm, 2 deg) it misses when the ball stands 2.5 cm farther than meant, so
     configs/kicks/forward_kick_right_optimized.cfg puts the ball 1 cm nearer (0.16 m). Two more
     stages under noise on the twin (5 and 20 experiments per candidate) validated shorter than
     this start and were not taken. Simbody: 3.7 m, no fall. -->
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
  <slot name="shiftWeight" delta="1.2872084184877173">
    <move id="llj2" angle="8.699809173902027"/>
    <move id="rlj2" angle="-0.13690357188538904"/>
    <move id="llj6" angle="15.712083996897789"/>
    <move id="rlj6" angle="32.12864651326784"/>
    <move id="llj3" angle="43.37136012117712"/>
    <move id="llj4" angle="-18.572389724301395"/>
    <move id="llj5" angle="10.84354939140105"/>
  </slot>
  <slot name="balance" delta="0.5642931504623638">
    <move id="laj2" angle="25.864213518693646"/>
    <move id="raj2" angle="-16.734540486314714"/>
  </slot>
  <slot name="liftLeg" delta="0.39056050919037677">
    <move id="rlj3" angle="38.074594729109144"/>
    <move id="rlj4" angle="-56.57367531127083"/>
    <move id="rlj5" angle="8.661356053468603"/>
  </slot>
  <slot name="drawBack" delta="0.4485369271704851">
    <move id="rlj3" angle="2.175381683570113"/>
    <move id="rlj4" angle="-88.83685994204734"/>
    <move id="rlj5" angle="31.27003314152802"/>
    <move id="laj1" angle="-33.5301908301442"/>
    <move id="llj3" angle="15.995498599824817"/>
    <move id="llj4" angle="-15.447040533724065"/>
    <move id="llj5" angle="16.8617313470237"/>
  </slot>
  <slot name="swing" delta="0.13528464822941774">
    <move id="rlj3" angle="69.43176409685958"/>
    <move id="rlj4" angle="-13.486847732104117"/>
    <move id="rlj5" angle="-11.870784847276855"/>
    <move id="laj1" angle="-93.05239972386363"/>
    <move id="llj3" angle="35.32357030138424"/>
    <move id="llj4" angle="-9.431546752016867"/>
    <move id="llj5" angle="7.214699319976152"/>
  </slot>
  <slot name="followThrough" delta="0.7817041495597266">
    <move id="rlj3" angle="0.7798475061739341"/>
    <move id="rlj4" angle="-7.721583986396918"/>
  </slot>
  <slot name="retract" delta="1.1988461544555087">
    <move id="rlj3" angle="28.172476185973398"/>
    <move id="rlj4" angle="-56.047787943189114"/>
    <move id="rlj5" angle="-11.301695111902506"/>
    <move id="laj1" angle="-34.31784359008888"/>
  </slot>
  <slot name="lower" delta="0.5344544463848422">
    <move id="rlj3" angle="-10.936443106723644"/>
    <move id="rlj4" angle="-27.323147482260254"/>
    <move id="rlj5" angle="53.498236311635196"/>
    <move id="laj2" angle="6.835574694576292"/>
    <move id="raj2" angle="-14.102891277673121"/>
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
