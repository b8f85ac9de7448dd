# Lead-ins of Front drawn from 35 executed plans (experiments 1-5 of configs/plan_exp<N>_simspark.cfg, on the twin
# with beam noise, seeds 1-6, and on the server; 2026-12-18, before this re-tune), up to 4 actions each: every context
# that preceded a fall at Front, then others sampled by how often they came; 24 experiments (included in its experiment group).
numExp = 24;
leadIn = (["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/SideWalkLeft.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Back.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/FrontF.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Back.xml", "../../../behaviors/walk/SideWalkRight.xml", "../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Back.xml"],
          ["../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Back.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/FrontF.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/SideWalkLeft.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"]);
