# The plant after the study (its "improved" configuration): the three changes, all
# else as built. Aim: a longer, flatter pile under the vezin, more increments per cycle.
name: cds_improved
description: Plant after the study (primary 34 cm/s, belt 1 at 1.5 cm/s, feed <= 60 t/h)
seed: 1
cycles: 1
replicates: 3
pass_model: dem                  # the particle stage; --pass-model geometric for long horizons

feed:
  feed_rate_t_per_h: 60          # limited to at most 60 t/h

primary:
  cutter_speed_cm_per_s: 34      # 45 -> 34: 25 % slower, heavier primary increment

belts:
  belt_1: {speed_cm_per_s: 1.5}  # 3 -> 1.5: half speed, longer pile on belt 2
