# The L1066 mission world (the demo's default): from outside the GRC low-rise to the East
# Engineering door. The map is long-term memory; what follows is what only the world holds:
# traffic cones, each with a ball on top so the sonar sees it (L3579), on the gravel path and the
# sidewalk (unmodeled, Fig. 5: small objects are left
# to the planner) and a pedestrian walking the sidewalk in front of the buildings, who stops
# a foot short of the robot rather than walk through it.
map: ../../../maps/umass_grc_outdoor.yaml
# Outdoors the border is the limit of the mapped area, not a wall (L1410).
border: open
units: feet
robot_start: {x: 130.0, y: 118.0, yaw_deg: 0.0}
goal: {x: 270.0, y: 100.0}
unmodeled_obstacles:
  - {name: cone_gravel_1, shape: circle, center: [117.0, 60.0], radius: 0.6, height: 3.0}
  - {name: cone_gravel_2, shape: circle, center: [114.0, 80.0], radius: 0.6, height: 3.0}
  - {name: cone_gravel_3, shape: circle, center: [120.0, 95.0], radius: 0.6, height: 3.0}
  - {name: cone_sidewalk_1, shape: circle, center: [150.0, 116.0], radius: 0.6, height: 3.0}
  - {name: cone_sidewalk_2, shape: circle, center: [195.0, 112.0], radius: 0.6, height: 3.0}
  # A bench with its backrest, 3 ft: a bench's 1.5 ft seat alone would sit below the sonar ring
  # (2.5 ft) and, like a cone without its ball, be invisible to the robot.
  - {name: bench_1, shape: polygon, polygon: [[228, 96], [233, 96], [233, 98], [228, 98]], height: 3.0}
moving_obstacles:
  - {name: pedestrian_1, shape: circle, radius: 0.8, waypoints: [[20, 115], [230, 115]], speed: 2.0, loop: true, yield_distance: 1.0}
