# The lead-ins of an action after Front or a turn only (RotLeft, RotRight), one experiment each
# (included in its experiment group):
# standing, every action allowed before it, every allowed sequence of two.
numExp = 18;
leadIn = ("",
          "../../../behaviors/walk/Front.xml",
          "../../../behaviors/walk/RotLeft.xml",
          "../../../behaviors/walk/RotRight.xml",
          ["../../../behaviors/walk/FrontS.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotLeft.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/RotRight.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/RotRight.xml"]);
