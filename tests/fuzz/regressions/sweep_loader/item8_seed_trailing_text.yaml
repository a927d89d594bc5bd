# Issue 17 item 8: in sweep files seed 12abc was taken (as 2^64-1, 12 or 0)
name: s
base: ../cds_original.yaml
parameter: vezin.aperture_mm
values: [30, 60]
seed: 12abc
