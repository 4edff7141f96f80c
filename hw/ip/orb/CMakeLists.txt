# The ORB IPs: orb_level_accel (streaming level pass: FAST + NMS corners, 7x7 blur, linear-exact resize) and
# orb_patch_accel (Harris / moments + angle + steered BRIEF on keypoint patches). Register blocks generated from
# data/*.regs.json, RTL in rtl/ (lint waivers in lint/).
covis_regtool(orb_level ${CMAKE_CURRENT_SOURCE_DIR}/data/orb_level.regs.json)

# orb_patch_accel (engineer D): register block, RTL sources (top last), and the rotated-test ROM generator.
covis_regtool(orb_patch ${CMAKE_CURRENT_SOURCE_DIR}/data/orb_patch.regs.json)
