# The lead-ins of an action after Front or FrontF only (FrontF), one experiment each
# (included in its experiment group):
# standing, every action allowed before it, every allowed sequence of two.
numExp = 13;
leadIn = ("",
          "../../../behaviors/walk/Front.xml",
          "../../../behaviors/walk/FrontF.xml",
          ["../../../behaviors/walk/FrontS.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Back.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/SideWalkRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/RotLeft.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/RotRight.xml", "../../../behaviors/walk/Front.xml"],
          ["../../../behaviors/walk/Front.xml", "../../../behaviors/walk/FrontF.xml"],
          ["../../../behaviors/walk/FrontF.xml", "../../../behaviors/walk/FrontF.xml"]);
