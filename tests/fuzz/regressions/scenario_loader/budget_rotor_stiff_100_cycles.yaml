# Run budget (issue 17 item 2): in range, rotor time constant 1e-4 s over 100 cycles: refused on --max-ode-work
# (7.3e6 estimated, cap 3e6). Was 10 cycles, refused under the cap of 1e5 before b2adec0;
# with the 3e6 cap that commit set, 10 cycles (7.3e5) passed validate and ran (issue 33).
name: cds_original
description: Plant as built (original settings of the DEM study)
seed: 1
cycles: 100
replicates: 3
pass_model: geometric

material:
  particle_density_g_per_cm3: 2.83
  bulk_density_g_per_cm3: 1.70
  internal_friction_angle_deg: 59
  repose_angle_deg: 29
  top_size_mm: 15
  classes:
    - {size_mm: 2.5, mass_fraction_pct: 25}
    - {size_mm: 6.3, mass_fraction_pct: 25}
    - {size_mm: 10.0, mass_fraction_pct: 30}
    - {size_mm: 13.3, mass_fraction_pct: 15}
    - {size_mm: 15.0, mass_fraction_pct: 5}

feed:
  feed_rate_t_per_h: 73          # nominal; studied range 60-120
  feeders:                       # face each other: one cut crosses both streams
    - {name: feeder_1, share_pct: 50}
    - {name: feeder_2, share_pct: 50}
  stream_width_mm: 300           # assumed

primary:
  aperture_mm: 50                # assumed
  cutter_speed_cm_per_s: 45
  cut_interval_s: 600            # assumed (10 min)

belts:
  belt_1: {speed_cm_per_s: 3}    # the "primary conveyor belt"
  belt_2: {speed_cm_per_s: 10}   # assumed; lengths derived (see docs/plant_model.md)

vezin:
  aperture_mm: 60
  edge_angle_deg: 70
  cutter_speed_cm_per_s: 45
  delay_s: 120                   # started 2 min after each primary cut
  run_s: 120
  rotor: {drag_n_m_s: 100, inertia_kg_m2: 0.01}
