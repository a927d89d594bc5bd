# The study's edge_angle sweep (the DEM study, Minerals 2023, 13, 1460): five levels, one
# parameter at a time, the others at the plant's original settings, in triplicate.
name: edge_angle
description: "Cutter edge angle (alpha fixed at 70 deg)"
base: ../cds_original.yaml
parameter: vezin.edge_angle_deg
values: [1, 20, 35, 50, 70]
replicates: 3
seed: 2023
pass_model: dem
