# Ch. VIII §4 (L3882-3961): the localization run on the sidewalk near the GRC and East
# Engineering. The robot's start is known to +-1 ft (L3886); it takes an image at the start and
# after 10, 20 and 40 ft along its heading (cumulative, digest G13), and its uncertainty map is
# reduced by one landmark in each (Fig. 103): the concrete lamppost, the telephone pole, the
# lamppost again, the corner of East Engineering, all used as Class I (L3947). Run by
# `aura_localization_experiment` (its test, test/test_localization_experiment.py); as a
# scenario the robot drives the same 40 ft, past a cone left on the sidewalk.
map: ../../../maps/umass_grc_outdoor.yaml
border: open
units: feet
robot_start: {x: 175.0, y: 104.0, yaw_deg: -5.0}
goal: {x: 214.85, y: 100.51}
unmodeled_obstacles:
  - {name: cone_1, shape: circle, center: [195.0, 108.0], radius: 0.6, height: 3.0}
