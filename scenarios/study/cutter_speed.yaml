# The study's cutter_speed sweep (the DEM study, Minerals 2023, 13, 1460): five levels, one
# parameter at a time, the others at the plant's original settings, in triplicate.
name: cutter_speed
description: "Cutter velocity"
base: ../cds_original.yaml
parameter: vezin.cutter_speed_cm_per_s
values: [45, 60, 75, 90, 105]
replicates: 3
seed: 2023
pass_model: dem
