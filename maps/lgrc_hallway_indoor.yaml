# An indoor hallway of the GRC: the analogue of Fig. 12 (the environmental model from the GRC's
# second-floor blueprints, L3475; the figure is lost). A 120 x 60 ft floor, tile, with an 8 ft
# hallway running east-west, four rooms to the north and three to the south, each with a 4 ft
# door on the hallway. Walls are 0.5 ft thick obstacles; the room walls touch the hallway walls
# and the outer border (touching is allowed, overlapping is not). A pillar stands in the east
# end of the hall. x east, y north; feet.
name: lgrc_hallway_indoor
units: feet
frame_id: map
border: [[0, 0], [120, 0], [120, 60], [0, 60]]
obstacles:
  # North hallway wall (y 33-33.5) with doors at x 13-17, 43-47, 73-77, 103-107.
  - {name: north_wall_0, height: 9.0, polygon: [[0, 33], [13, 33], [13, 33.5], [0, 33.5]]}
  - {name: north_wall_1, height: 9.0, polygon: [[17, 33], [43, 33], [43, 33.5], [17, 33.5]]}
  - {name: north_wall_2, height: 9.0, polygon: [[47, 33], [73, 33], [73, 33.5], [47, 33.5]]}
  - {name: north_wall_3, height: 9.0, polygon: [[77, 33], [103, 33], [103, 33.5], [77, 33.5]]}
  - {name: north_wall_4, height: 9.0, polygon: [[107, 33], [120, 33], [120, 33.5], [107, 33.5]]}
  # Walls between the north rooms.
  - {name: north_divider_1, height: 9.0, polygon: [[29.75, 33.5], [30.25, 33.5], [30.25, 60], [29.75, 60]]}
  - {name: north_divider_2, height: 9.0, polygon: [[59.75, 33.5], [60.25, 33.5], [60.25, 60], [59.75, 60]]}
  - {name: north_divider_3, height: 9.0, polygon: [[89.75, 33.5], [90.25, 33.5], [90.25, 60], [89.75, 60]]}
  # South hallway wall (y 24.5-25) with doors at x 18-22, 58-62, 98-102.
  - {name: south_wall_0, height: 9.0, polygon: [[0, 24.5], [18, 24.5], [18, 25], [0, 25]]}
  - {name: south_wall_1, height: 9.0, polygon: [[22, 24.5], [58, 24.5], [58, 25], [22, 25]]}
  - {name: south_wall_2, height: 9.0, polygon: [[62, 24.5], [98, 24.5], [98, 25], [62, 25]]}
  - {name: south_wall_3, height: 9.0, polygon: [[102, 24.5], [120, 24.5], [120, 25], [102, 25]]}
  # Walls between the south rooms.
  - {name: south_divider_1, height: 9.0, polygon: [[39.75, 0], [40.25, 0], [40.25, 24.5], [39.75, 24.5]]}
  - {name: south_divider_2, height: 9.0, polygon: [[79.75, 0], [80.25, 0], [80.25, 24.5], [79.75, 24.5]]}
  # A pillar in the hall.
  - {name: hall_pillar, height: 9.0, polygon: [[110, 28], [111.5, 28], [111.5, 29.5], [110, 29.5]]}
terrain:
  default: tile
traversability: {tile: 1.0}
landmarks:
  # Door frames: vertical lines cut off by the top of the image (landmark class I, L3288).
  - {name: DOOR_201_FRAME, class: vertical_line, position: [13, 33.25], height: 7.0}
  - {name: DOOR_203_FRAME, class: vertical_line, position: [43, 33.25], height: 7.0}
  - {name: DOOR_205_FRAME, class: vertical_line, position: [73, 33.25], height: 7.0}
  - {name: DOOR_207_FRAME, class: vertical_line, position: [103, 33.25], height: 7.0}
  - {name: DOOR_202_FRAME, class: vertical_line, position: [18, 24.75], height: 7.0}
  - {name: DOOR_204_FRAME, class: vertical_line, position: [58, 24.75], height: 7.0}
  - {name: DOOR_206_FRAME, class: vertical_line, position: [98, 24.75], height: 7.0}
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
