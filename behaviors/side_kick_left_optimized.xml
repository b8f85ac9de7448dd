<?xml version="1.0" encoding="UTF-8"?>
<!-- The optimized side kick, for the official server (docs/results.md). Three stages, seed 1:
     configs/thesis/side_kick_cmaes.cfg on Simbody (the README's main job), then on the server's
     twin (configs/simulation/ode.cfg) configs/thesis/side_kick_max_noise_free_cmaes.cfg with the
     strike's slots given the support leg's roll and the kicking leg's pitch and ankle roll as
     more moves, then configs/thesis/side_kick_max_cmaes.cfg under beam noise. On rcssserver3d
     0.7.3: 5.39 m to the left without noise, 4.64 m on average over 20 fresh experiments with
     beam noise (1 cm, 2 deg), no fall. The support leg's hip rolls the body away as the
     kicking hip rolls out, both at the joints' speed limit, so the foot meets the ball at about
     3.5 m/s. Simbody does not reproduce the strike (0.4 m). -->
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
  <slot name="shiftWeight" delta="1.8959836874312632">
    <move id="llj2" angle="-23.245042979178134"/>
    <move id="rlj2" angle="9.65220962975247"/>
    <move id="llj6" angle="-9.820308982911184"/>
    <move id="rlj6" angle="-20.02456593191083"/>
  </slot>
  <slot name="liftLeg" delta="0.4470850679554138">
    <move id="llj3" angle="22.2210089265356"/>
    <move id="llj4" angle="-78.87581156532048"/>
    <move id="llj5" angle="50.5270045171911"/>
    <move id="raj2" angle="-24.14264941807864"/>
  </slot>
  <slot name="legOut" delta="0.7270171269874999">
    <move id="llj2" angle="25.423956524953336"/>
    <move id="llj6" angle="3.8632004770629145"/>
    <move id="rlj6" angle="-3.8969737421607293"/>
    <move id="llj3" angle="9.97787274598931"/>
    <move id="llj4" angle="-36.82943782735086"/>
    <move id="llj5" angle="22.005807780362467"/>
    <move id="rlj2" angle="-23.108463995752736"/>
  </slot>
  <slot name="strike" delta="1.1820857808182965">
    <move id="llj2" angle="36.710225510905005"/>
    <move id="llj4" angle="-37.80428842479971"/>
    <move id="llj5" angle="43.056434829244644"/>
    <move id="llj3" angle="-5.188382041138086"/>
    <move id="llj6" angle="-14.09900059967737"/>
    <move id="rlj2" angle="-27.912454985437215"/>
    <move id="rlj6" angle="8.513667560519572"/>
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
