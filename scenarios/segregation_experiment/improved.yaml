# The virtual segregation experiment's plant, improved settings (cds_improved.yaml's three
# changes); belts rigid as in original.yaml.
name: segregation_experiment_improved
description: Belt-transfer experiment, improved plant (rigid belts)
feed:
  feed_rate_t_per_h: 60
primary:
  cutter_speed_cm_per_s: 34
belts:
  belt_1: {speed_cm_per_s: 1.5}
  # The transfer's landing kernel as the particle runs measured it (docs/segregation.md,
  # "The transfer's landing spread": 0.05 of the increment, seeds 1-3 of both plants, 7929
  # grains; `calibrate segregation --landings`). Not yet the plant's default (see there).
  segregation:
    belt_shear_rate_1_per_s: 0.001
    landing_laplace: true
    landing_asymmetry: 1.34
    landing_spread_mm: 125.2
    landing_spread_exponent: -0.248
    landing_shift_mm: -39.4
    landing_shift_per_ln_d_mm: 5.36
