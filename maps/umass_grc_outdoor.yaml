# UMass Graduate Research Center (GRC) surroundings, outdoors: the analogue of Figs. 5, 6 and 36
# (the figures are lost; built from the text's description, digest ch4_planning.md 5.3 and 8.6).
# About 320 x 180 ft (Fig. 36, L1890), five terrain regions: concrete (the sidewalks, the default
# terrain), two separate grass regions, a gravel path between them (leg 3 of Fig. 6 runs along
# it) and a parking lot. Buildings are obstacles: the GRC tower, the GRC low-rise and East
# Engineering (whose door is the goal of the L1066 mission). Lampposts and a fire hydrant are
# small obstacles and landmarks (Fig. 5 key: F fire hydrant, L lamppost). Small things (cones,
# people) are left unmodeled on purpose (Fig. 5) and live in the world files.
# x runs east, y north; feet.
name: umass_grc_outdoor
units: feet
frame_id: map
border: [[0, 0], [320, 0], [320, 180], [150, 180], [150, 172], [0, 172]]
obstacles:
  - {name: grc_tower, height: 160.0, polygon: [[20, 125], [65, 125], [65, 165], [20, 165]]}
  - {name: grc_lowrise, height: 40.0, polygon: [[75, 125], [190, 125], [190, 160], [75, 160]]}
  - {name: east_engineering, height: 45.0, polygon: [[235, 105], [305, 105], [305, 165], [235, 165]]}
  - {name: lamppost_107, height: 12.0, polygon: [[100.5, 112.5], [101.5, 112.5], [101.5, 113.5], [100.5, 113.5]]}
  - {name: lamppost_108, height: 12.0, polygon: [[169.5, 112.5], [170.5, 112.5], [170.5, 113.5], [169.5, 113.5]]}
  - {name: lamppost_109, height: 12.0, polygon: [[224.5, 89.5], [225.5, 89.5], [225.5, 90.5], [224.5, 90.5]]}
  - {name: fire_hydrant_1, height: 2.5, polygon: [[209.25, 112.25], [210.75, 112.25], [210.75, 113.75], [209.25, 113.75]]}
terrain:
  default: concrete
  regions:
    - {name: grass_west, type: grass, polygon: [[15, 20], [110, 20], [110, 100], [15, 100]]}
    - {name: gravel_path, type: gravel, polygon: [[110, 15], [124, 15], [124, 108], [110, 108]]}
    - {name: grass_east, type: grass, polygon: [[124, 20], [200, 20], [200, 100], [124, 100]]}
    - {name: parking_lot, type: parking, polygon: [[215, 10], [310, 10], [310, 70], [215, 70]]}
traversability: {concrete: 1.0, parking: 1.0, gravel: 1.2, grass: 1.5}   # L1890
landmarks:
  # Placed by hand, as AuRA's were (L3278). Class I (L3226): vertical lines cut off by the top of
  # the image, giving a bearing: the concrete lampposts (1 ft posts) and the EE door's frame.
  - {name: LAMPPOST_107, class: lamppost, position: [101, 113], height: 12.0, radius: 0.5}
  - {name: LAMPPOST_108, class: lamppost, position: [170, 113], height: 12.0, radius: 0.5}
  - {name: LAMPPOST_109, class: lamppost, position: [225, 90], height: 12.0, radius: 0.5}
  - {name: FIRE_HYDRANT_1, class: fire_hydrant, position: [210, 113], height: 2.5}
  - {name: EE_DOOR_FRAME, class: vertical_line, position: [270, 105], height: 8.0}
  - {name: TELEPHONE_POLE_1, class: pole, position: [245, 85], height: 30.0, radius: 0.5}
  # Class II (L3240): building corners, points of known 3-D position (the vertex at the roof).
  - {name: GRC_TOWER_SW, class: building_corner, position: [20, 125]}
  - {name: GRC_TOWER_SE, class: building_corner, position: [65, 125]}
  - {name: GRC_LOWRISE_SW, class: building_corner, position: [75, 125]}
  - {name: GRC_LOWRISE_SE, class: building_corner, position: [190, 125]}
  - {name: EE_SW, class: building_corner, position: [235, 105]}
  - {name: EE_SE, class: building_corner, position: [305, 105]}
  # Class III (L3246): long lines on the ground - the sidewalks' and the gravel path's edges
  # against the grass, the parking lot's edges, and the buildings' base lines.
  - {name: GRASS_WEST_N_EDGE, class: path_edge, segment: [[15, 100], [110, 100]]}
  - {name: GRASS_EAST_N_EDGE, class: path_edge, segment: [[124, 100], [200, 100]]}
  - {name: GRASS_EAST_E_EDGE, class: path_edge, segment: [[200, 20], [200, 100]]}
  - {name: GRAVEL_W_EDGE, class: path_edge, segment: [[110, 20], [110, 100]]}
  - {name: GRAVEL_E_EDGE, class: path_edge, segment: [[124, 20], [124, 100]]}
  - {name: PARKING_N_EDGE, class: path_edge, segment: [[215, 70], [310, 70]]}
  - {name: PARKING_W_EDGE, class: path_edge, segment: [[215, 10], [215, 70]]}
  - {name: GRC_TOWER_S_BASE, class: path_edge, segment: [[20, 125], [65, 125]]}
  - {name: GRC_LOWRISE_S_BASE, class: path_edge, segment: [[75, 125], [190, 125]]}
  - {name: EE_S_BASE, class: path_edge, segment: [[235, 105], [305, 105]]}
  - {name: EE_W_BASE, class: path_edge, segment: [[235, 105], [235, 165]]}
places:
  - {name: grc_lowrise_door, position: [130, 118]}
  - {name: grc_tower_door, position: [42, 119]}
  - {name: ee_door, position: [270, 100]}
  - {name: parking_lot, position: [260, 40]}
  - {name: gravel_path_south, position: [117, 8]}
robot: {radius: 1.5, margin: 0.5}   # DRV about 3.0 ft across (L4359)
