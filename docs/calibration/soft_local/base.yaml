name: soft_local
description: >
  The soft law's local heap design (docs/calibration.md, "The soft law's heap design"): the
  friction scale fixed at the first design's low level, 0.7 (its effect was -0.1 deg), the
  rolling scale varied over 0.1-0.45, where the first design's surface and verification put 29 deg.
dem:
  contact_law: hertz_mindlin
  contact:
    soft_friction_scale: 0.7
