# The chosen knobs of a designed experiment (sampleline calibrate, law impulse; calibration.md beside this file has the design, its analysis and the verification).
# Load it as a scenario (sampleline calibrate chosen.yaml --heap-only ...), or copy the
# dem.contact keys into the defaults to ship them (docs/calibration.md).
name: chosen_knobs
dem:
  contact:
    rolling_scale: 0.43
    friction_scale: 1.25
    adhesion_scale: 1.8875
