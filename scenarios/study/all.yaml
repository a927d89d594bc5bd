# The whole study: the four sweeps of the study (5 levels x 4 parameters x 3 replicates =
# 60 runs). Run with: sampleline sweep scenarios/study/all.yaml
name: study
description: The DEM study's four sweeps, run through the twin
include: [aperture.yaml, cutter_speed.yaml, edge_angle.yaml, feed_rate.yaml]
