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
  segregation: {belt_shear_rate_1_per_s: 0.001}
