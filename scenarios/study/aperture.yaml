# The study's aperture sweep (the DEM study, Minerals 2023, 13, 1460): five levels, one
# parameter at a time, the others at the plant's original settings, in triplicate.
name: aperture
description: "Cutter aperture: 1, 1.5, 2, 3 and 4 top sizes (D = 15 mm)"
base: ../cds_original.yaml
parameter: vezin.aperture_mm
values: [15, 22.5, 30, 45, 60]
replicates: 3
seed: 2023
pass_model: dem
