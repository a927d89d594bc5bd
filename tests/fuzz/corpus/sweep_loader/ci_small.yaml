# A small version of the study for CI: two levels of the aperture sweep (one that breaks
# the 3 D rule, one that keeps it), two replicates, the particle stage.
name: ci_small
description: Small study for CI
base: ../cds_original.yaml
parameter: vezin.aperture_mm
values: [30, 60]
replicates: 2
seed: 2023
pass_model: dem
