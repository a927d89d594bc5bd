# The virtual segregation experiment's plant, original settings (cds_original.yaml's belts,
# cutter and feed are the built-in defaults). The particle runs' belts carry the pile
# rigidly (no idler vibration, dem/lab/belt_transfer_experiment.h), so the continuum model that
# is fitted to them rides at the schema's least belt shear rate, 0.001 1/s: the rides then
# add a strain of 0.001 x 126 s = 0.13 against the two pours' ~5 (docs/segregation.md,
# "The particle runs").
name: segregation_experiment_original
description: Belt-transfer experiment, original plant (rigid belts)
belts:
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
