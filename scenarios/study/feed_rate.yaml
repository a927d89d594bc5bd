# The study's feed_rate sweep (the DEM study, Minerals 2023, 13, 1460): five levels, one
# parameter at a time, the others at the plant's original settings, in triplicate.
name: feed_rate
description: "Solid feed rate"
base: ../cds_original.yaml
parameter: feed.feed_rate_t_per_h
values: [60, 73, 90, 105, 120]
replicates: 3
seed: 2023
pass_model: dem
