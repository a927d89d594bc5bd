# Issue 17 item 7: a sweep name that is a path
name: ../../x
base: ../cds_original.yaml
parameter: vezin.aperture_mm
values: [30]
