# Issue 17 item 8: sweep values had no line:col
name: s
base: ../cds_original.yaml
parameter: vezin.aperture_mm
values: [30, abc]
