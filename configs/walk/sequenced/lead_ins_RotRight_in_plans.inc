# Lead-ins of RotRight drawn from 40 executed plans by scripts/lead_ins_from_plans.py,
# up to 4 behaviours each: the 8 contexts that preceded a fall in RotRight, then the
# others by how often they came (523 executions of RotRight); included in the experiment group.
# The runs: plan_exp1-5_simspark.cfg executed on the twin (configs/simulation/ode_beam_noise.cfg), seeds 1-8, 2026-12-24, before RotRight's re-tune.
numExp = 24;
leadIn = (["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/SideWalkRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/SideWalkRight.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"]);
