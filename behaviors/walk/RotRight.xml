<?xml version="1.0" encoding="UTF-8"?>
<!-- RotRight (planning domain II): a turn on the spot, clockwise, with lifted feet. RotLeft.xml's second optimum
     mirrored with its turn at -41 deg, optimized with the turn fixed (configs/walk/optimize_RotRight.cfg on the
     server's twin with beam noise, 1,200 evaluations, 7 min; 66 deg/s on the server), then re-tuned for the states
     plans bring it in, a near fall costing too: 24 lead-ins drawn from 40 plans executed on the twin, 8 cycles after
     each, the torso's lean beyond 8 deg costing 3 deg/s a degree (configs/walk/sequenced/optimize_RotRight_in_plans.cfg,
     400 evaluations, 10 min; validated 33.3 -> 45.6). In plans on the twin its falls went from 15 in 60 runs to 3,
     its turn's spread from 12.5 to 4.7 deg a cycle. One gait cycle (two steps); lengths in cm (docs/walking.md). -->
<behavior name="RotRight" type="GaitBehavior" cycles="1">
  <gait stepTime="0.33380606753064873" stepX="-0.8071386275009206" stepY="0" turn="-41" stepHeight="1.5712180113824075" sway="1.6119633574982895" hipHeight="19.17463562795742" lean="2.4802250589894372" doubleSupport="28.94641009050952" footSpread="1.126372759194299" gain="37.61661369999601" pitchFeedback="-0.3263831651604481" rollFeedback="-0.14767689011831311"/>
</behavior>
