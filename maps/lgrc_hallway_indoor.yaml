# An indoor hallway of the GRC: the analogue of Fig. 12 (the environmental model from the GRC's
# second-floor blueprints, L3475; the figure is lost). A 120 x 60 ft floor, tile, with an 8 ft
# hallway running east-west, four rooms to the north and three to the south, each with a 6 ft
# doorway on the hallway (room for the 3 ft DRV: the text's door entry had 4.8 ft of effective
# width, L3611). Walls are 0.5 ft thick obstacles; the room walls touch the hallway walls
# and the outer border (touching is allowed, overlapping is not). A pillar stands in the east
# end of the hall. x east, y north; feet.
name: lgrc_hallway_indoor
units: feet
frame_id: map
border: [[0, 0], [120, 0], [120, 60], [0, 60]]
obstacles:
  # North hallway wall (y 33-33.5) with doors at x 12-18, 42-48, 72-78, 102-108.
  - {name: north_wall_0, height: 9.0, polygon: [[0, 33], [12, 33], [12, 33.5], [0, 33.5]]}
  - {name: north_wall_1, height: 9.0, polygon: [[18, 33], [42, 33], [42, 33.5], [18, 33.5]]}
  - {name: north_wall_2, height: 9.0, polygon: [[48, 33], [72, 33], [72, 33.5], [48, 33.5]]}
  - {name: north_wall_3, height: 9.0, polygon: [[78, 33], [102, 33], [102, 33.5], [78, 33.5]]}
  - {name: north_wall_4, height: 9.0, polygon: [[108, 33], [120, 33], [120, 33.5], [108, 33.5]]}
  # Walls between the north rooms.
  - {name: north_divider_1, height: 9.0, polygon: [[29.75, 33.5], [30.25, 33.5], [30.25, 60], [29.75, 60]]}
  - {name: north_divider_2, height: 9.0, polygon: [[59.75, 33.5], [60.25, 33.5], [60.25, 60], [59.75, 60]]}
  - {name: north_divider_3, height: 9.0, polygon: [[89.75, 33.5], [90.25, 33.5], [90.25, 60], [89.75, 60]]}
  # South hallway wall (y 24.5-25) with doors at x 17-23, 57-63, 97-103.
  - {name: south_wall_0, height: 9.0, polygon: [[0, 24.5], [17, 24.5], [17, 25], [0, 25]]}
  - {name: south_wall_1, height: 9.0, polygon: [[23, 24.5], [57, 24.5], [57, 25], [23, 25]]}
  - {name: south_wall_2, height: 9.0, polygon: [[63, 24.5], [97, 24.5], [97, 25], [63, 25]]}
  - {name: south_wall_3, height: 9.0, polygon: [[103, 24.5], [120, 24.5], [120, 25], [103, 25]]}
  # Walls between the south rooms.
  - {name: south_divider_1, height: 9.0, polygon: [[39.75, 0], [40.25, 0], [40.25, 24.5], [39.75, 24.5]]}
  - {name: south_divider_2, height: 9.0, polygon: [[79.75, 0], [80.25, 0], [80.25, 24.5], [79.75, 24.5]]}
  # A pillar in the hall.
  - {name: hall_pillar, height: 9.0, polygon: [[110, 28], [111.5, 28], [111.5, 29.5], [110, 29.5]]}
terrain:
  default: tile
traversability: {tile: 1.0}
landmarks:
  # Placed by hand (L3278). Class I (L3288): the door frames, dark vertical strips at the west
  # jamb of each door on the hall side, cut off by the top of the image.
  - {name: DOOR_201_FRAME, class: vertical_line, position: [12, 33], height: 7.0}
  - {name: DOOR_203_FRAME, class: vertical_line, position: [42, 33], height: 7.0}
  - {name: DOOR_205_FRAME, class: vertical_line, position: [72, 33], height: 7.0}
  - {name: DOOR_207_FRAME, class: vertical_line, position: [102, 33], height: 7.0}
  - {name: DOOR_202_FRAME, class: vertical_line, position: [17, 25], height: 7.0}
  - {name: DOOR_204_FRAME, class: vertical_line, position: [57, 25], height: 7.0}
  - {name: DOOR_206_FRAME, class: vertical_line, position: [97, 25], height: 7.0}
  # Class II (L3240): the east jambs, corners of the hall walls at the doors, and the pillar.
  - {name: DOOR_201_EAST_JAMB, class: building_corner, position: [18, 33]}
  - {name: DOOR_203_EAST_JAMB, class: building_corner, position: [48, 33]}
  - {name: DOOR_205_EAST_JAMB, class: building_corner, position: [78, 33]}
  - {name: DOOR_207_EAST_JAMB, class: building_corner, position: [108, 33]}
  - {name: DOOR_202_EAST_JAMB, class: building_corner, position: [23, 25]}
  - {name: DOOR_204_EAST_JAMB, class: building_corner, position: [63, 25]}
  - {name: DOOR_206_EAST_JAMB, class: building_corner, position: [103, 25]}
  - {name: PILLAR_SW, class: building_corner, position: [110, 28]}
  - {name: PILLAR_NW, class: building_corner, position: [110, 29.5]}
  # ... and the far corners of the north rooms, where their dividers meet the outer wall.
  - {name: ROOM_201_NE, class: building_corner, position: [29.75, 60]}
  - {name: ROOM_203_NW, class: building_corner, position: [30.25, 60]}
  - {name: ROOM_203_NE, class: building_corner, position: [59.75, 60]}
  - {name: ROOM_205_NW, class: building_corner, position: [60.25, 60]}
  - {name: ROOM_205_NE, class: building_corner, position: [89.75, 60]}
  - {name: ROOM_207_NW, class: building_corner, position: [90.25, 60]}
  # Class III (L3246): the base lines of the hall's walls, floor against wall.
  - {name: HALL_N_BASE_0, class: path_edge, segment: [[0, 33], [12, 33]]}
  - {name: HALL_N_BASE_1, class: path_edge, segment: [[18, 33], [42, 33]]}
  - {name: HALL_N_BASE_2, class: path_edge, segment: [[48, 33], [72, 33]]}
  - {name: HALL_N_BASE_3, class: path_edge, segment: [[78, 33], [102, 33]]}
  - {name: HALL_N_BASE_4, class: path_edge, segment: [[108, 33], [120, 33]]}
  - {name: HALL_S_BASE_0, class: path_edge, segment: [[0, 25], [17, 25]]}
  - {name: HALL_S_BASE_1, class: path_edge, segment: [[23, 25], [57, 25]]}
  - {name: HALL_S_BASE_2, class: path_edge, segment: [[63, 25], [97, 25]]}
  - {name: HALL_S_BASE_3, class: path_edge, segment: [[103, 25], [120, 25]]}
  # ... and of the north rooms' far wall, what a robot in a room sees ahead of it.
  - {name: ROOM_201_N_BASE, class: path_edge, segment: [[0, 60], [29.75, 60]]}
  - {name: ROOM_203_N_BASE, class: path_edge, segment: [[30.25, 60], [59.75, 60]]}
  - {name: ROOM_205_N_BASE, class: path_edge, segment: [[60.25, 60], [89.75, 60]]}
  - {name: ROOM_207_N_BASE, class: path_edge, segment: [[90.25, 60], [120, 60]]}
places:
  - {name: hall_west, position: [4, 29]}
  - {name: hall_east, position: [116, 29]}
  - {name: room_201, position: [15, 47]}
  - {name: room_203, position: [45, 47]}
  - {name: room_205, position: [75, 47]}
  - {name: room_207, position: [105, 47]}
  - {name: room_202, position: [20, 12]}
  - {name: room_204, position: [60, 12]}
  - {name: room_206, position: [100, 12]}
robot: {radius: 1.5, margin: 0.25}
