# The pilot's rule base (Ch. IV §6.2, L2053; the leg-3 example of L1066-1145; digest ch5
# §1.2-1.4). Every rule whose `if` holds fires, in order; a later SI replaces an earlier one of
# the same id; `remove` drops ids. Facts: terrain, kind, leg_width, leg_length, leg_heading,
# crosses_transition_zone, first_leg, last_leg, obstacles_seen, leg_index, local_detour, stalled (the
# rules are chosen again, and what is new added, when move-robot reports a stall), landmarks_near (LTM
# landmarks within sight of the leg), goal_kind (door | place | point: what the route ends at). SI units (m, rad).
# leg_width is the width of the way the leg runs along, walls to walls within the leg's terrain
# (the navigator's Leg.width); a way wider than 15 ft is open ground whatever its surface.
terrain_kinds:
  tile: hall          # indoors: walls on both sides (Ch. VIII §2.3)
  concrete: sidewalk  # the GRC sidewalks
  gravel: path        # the gravel path of leg 3 (L1098)
  parking: open
  grass: open
rules:
  # find_landmark is a perceptual schema: the pilot makes one SI of it per landmark in the landmark
  # lists of the leg's meadows (L3299), hibernating until the robot is within the landmark's
  # activation criteria (L3284), for the landmark finder; params: min_range, max_range (m) override
  # the landmark's own.
  - name: "watch for the landmarks the leg's meadows can see, to keep track of where the robot is (L3299-3307)"
    if: {}
    add:
      - {id: landmark, schema: find_landmark, certainty_threshold: 0.7}
  - name: "avoid obstacles, always (digest §1.2: avoid-static-obstacle is always generated; sonar, L2842)"
    if: {}
    add:
      - {id: avoid, schema: avoid_static_obstacle, params: {sphere_of_influence: 0.9144, gain: 1.0}}
  # Out of doors, the sidewalk leg of Fig. 51. Tracks slower than 1 ft/s are not taken for
  # moving: a wall's track slides along with the robot driving past it at 0.4 ft/s (the GRC
  # pedestrian walks at 2 ft/s). Not in halls: there the tracks of the walls at a hall's mouth
  # jump from beam to beam as the robot turns into it, read as fast movers and stalled the
  # robot at the mouth (measured on the blocked-hall mission).
  - name: "dynamic obstacles - evasive action within 5 ft of any moving obstacle, 40% (Fig. 51, L2287-2288)"
    if: {kind: [sidewalk, path, open, road]}
    add:
      - {id: avoid_moving, schema: avoid_moving_obstacle, perceptual_schema: find_obstacle, certainty_threshold: 0.4,
         params: {sphere_of_influence: 1.524, gain: 1.0, horizon: 5.0, min_speed: 0.3}}
  - name: "head for the leg's end by dead reckoning (encoder move-to-goal, Ch. VIII §2.4)"
    if: {}
    add:
      - {id: to_goal, schema: move_to_goal, params: {gain: 1.0, arrive: 0.3048}}
  - name: "open terrain - a little noise against stalls (Fig. 50)"
    if: {kind: [open, road]}
    add:
      - {id: noise, schema: noise, params: {gain: 0.2, persistence: 25}}
  - name: "a way wider than 15 ft is open ground - no stay-on-path, a little noise (Fig. 50)"
    if: {leg_width_above: 4.572}
    add:
      - {id: noise, schema: noise, params: {gain: 0.2, persistence: 25}}
  - name: "sidewalk or path - stay on it and yield when blocked (Fig. 49, L2225-2229; leg 3 A)"
    if: {kind: [sidewalk, path], crosses_transition_zone: false, leg_width_above: 0.9144, leg_width_below: 4.572}
    add:
      - {id: path, schema: stay_on_path, params: {width: $leg_width, gain: 1.0, off_path_gain: 2.0, yield: 1}}
      - {id: noise, schema: noise, params: {gain: 0.2, persistence: 25}}
  - name: "hall - stay in it, never yield, report the blockage (L2200-2210); the hall-following avoid, sphere 2.5 ft (Ch. VIII 2.3)"
    if: {kind: [hall], crosses_transition_zone: false, leg_width_above: 0.9144, leg_width_below: 4.572}
    add:
      - {id: path, schema: stay_on_path, params: {width: $leg_width, gain: 1.0, off_path_gain: 2.0, yield: 0}}
      - {id: avoid, schema: avoid_static_obstacle, params: {sphere_of_influence: 0.762, gain: 1.0}}
  - name: "narrow way or doorway - the door-entry avoid (sphere 2.5 ft, gain 0.7, L3611)"
    if: {leg_width_below: 1.6}     # a 5 ft door for the 3 ft DRV, and narrower (the text's 4.8 ft effective width)
    add:
      - {id: avoid, schema: avoid_static_obstacle, params: {sphere_of_influence: 0.762, gain: 0.7}}
  - name: "transition-zone crossing - straight across, no stay-on-path (A20, Fig. 34)"
    if: {crosses_transition_zone: true}
    remove: [path]
  - name: "obstacles already seen on the leg - bind avoid to the tracked obstacles too (Fig. 51, 70%)"
    if: {obstacles_seen_above: 0}
    add:
      - {id: avoid_tracked, schema: avoid_static_obstacle, perceptual_schema: find_obstacle, certainty_threshold: 0.7,
         params: {sphere_of_influence: 0.9144, gain: 1.0}}
  - name: "local detour round a blockage (L2057-2063) - leaves the way on purpose: no stay-on-path, tracked obstacles avoided"
    if: {local_detour: true}
    remove: [path]
    add:
      - {id: avoid_tracked, schema: avoid_static_obstacle, perceptual_schema: find_obstacle, certainty_threshold: 0.7,
         params: {sphere_of_influence: 0.9144, gain: 1.0}}
  - name: "goal approach to a door - the door-entry avoid, sphere 2.5 ft, gain 0.7 (L3611)"
    if: {last_leg: true, goal_kind: [door]}
    add:
      - {id: avoid, schema: avoid_static_obstacle, params: {sphere_of_influence: 0.762, gain: 0.7}}
  - name: "goal approach - arrive within 0.5 ft, no noise"
    if: {last_leg: true}
    add:
      - {id: to_goal, schema: move_to_goal, params: {gain: 1.0, arrive: 0.1524}}
    remove: [noise]
  - name: "stalled on a plateau - a noise SI pushes the robot off it (Fig. 50, L2265-2272)"
    if: {stalled: true}
    add:
      - {id: noise, schema: noise, params: {gain: 0.2, persistence: 25}}
