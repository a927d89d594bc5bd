# Issue 17 item 5 through a sweep: a point that never finishes
name: s
base: ../cds_original.yaml
parameter: primary.first_cut_s
values: [10, 1000000000]
