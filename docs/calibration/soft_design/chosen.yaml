# The chosen knobs of a designed experiment (sampleline calibrate, law hertz_mindlin; calibration.md beside this file has the design, its analysis and the verification).
# Load it as a scenario (sampleline calibrate chosen.yaml --heap-only ...), or copy the
# dem.contact keys into the defaults to ship them (docs/calibration.md).
name: chosen_knobs
dem:
  contact_law: hertz_mindlin
  contact:
    soft_rolling_scale: 0.44
    soft_friction_scale: 0.7
    soft_restitution_scale: 0.574236
