# The map of Fig. 18 / Table 6 (L4293-4310), the analogue: the figure is lost, the text gives a
# 400 x 400 ft indoor map (Fig. 26) whose border has 28 vertices (Fig. 16, L4269, after an example
# in Giralt) and 7 obstacles (L4273: "7 obstacles"), pillars and wall stubs. Built so that its
# decompositions fall in the text's 29-38 meadow range (digest ch4_planning.md 8.2, scenario 1).
# Start lower left, goal upper right as in Fig. 26. x east, y north; feet; tile floor.
name: table6_indoor
units: feet
frame_id: map
border: [[0, 0], [160, 0], [160, 20], [240, 20], [240, 0], [400, 0], [400, 120], [380, 120],
         [380, 200], [400, 200], [400, 400], [300, 400], [300, 370], [220, 370], [220, 400],
         [100, 400], [100, 380], [40, 380], [40, 400], [0, 400], [0, 300], [25, 300], [25, 240],
         [0, 240], [0, 150], [30, 150], [30, 100], [0, 100]]
obstacles:
  - {name: pillar_1, height: 12.0, polygon: [[90, 90], [102, 90], [102, 102], [90, 102]]}
  - {name: pillar_2, height: 12.0, polygon: [[190, 110], [202, 110], [202, 122], [190, 122]]}
  - {name: pillar_3, height: 12.0, polygon: [[290, 80], [310, 80], [300, 97]]}
  - {name: wall_stub_1, height: 12.0, polygon: [[150, 200], [250, 200], [250, 206], [150, 206]]}
  - {name: wall_stub_2, height: 12.0, polygon: [[60, 250], [66, 250], [66, 340], [60, 340]]}
  - {name: wall_stub_3, height: 12.0, polygon: [[230, 260], [236, 260], [236, 330], [230, 330]]}
  - {name: l_wall, height: 12.0, polygon: [[320, 300], [360, 300], [360, 306], [326, 306], [326, 340], [320, 340]]}
terrain:
  default: tile
traversability: {tile: 1.0}
landmarks:
  # Placed by hand (L3278). Class II (L3240): the corners of the pillars and wall stubs, seen across
  # the hall from up to 200 ft (the activation distance, L3284).
  - {name: PILLAR_1_SW, class: building_corner, position: [90, 90], max_range: 200}
  - {name: PILLAR_1_SE, class: building_corner, position: [102, 90], max_range: 200}
  - {name: PILLAR_1_NE, class: building_corner, position: [102, 102], max_range: 200}
  - {name: PILLAR_1_NW, class: building_corner, position: [90, 102], max_range: 200}
  - {name: PILLAR_2_SW, class: building_corner, position: [190, 110], max_range: 200}
  - {name: PILLAR_2_SE, class: building_corner, position: [202, 110], max_range: 200}
  - {name: PILLAR_2_NE, class: building_corner, position: [202, 122], max_range: 200}
  - {name: PILLAR_2_NW, class: building_corner, position: [190, 122], max_range: 200}
  - {name: PILLAR_3_W, class: building_corner, position: [290, 80], max_range: 200}
  - {name: PILLAR_3_E, class: building_corner, position: [310, 80], max_range: 200}
  - {name: PILLAR_3_TOP, class: building_corner, position: [300, 97], max_range: 200}
  - {name: WALL_STUB_1_SW, class: building_corner, position: [150, 200], max_range: 200}
  - {name: WALL_STUB_1_SE, class: building_corner, position: [250, 200], max_range: 200}
  - {name: WALL_STUB_1_NE, class: building_corner, position: [250, 206], max_range: 200}
  - {name: WALL_STUB_1_NW, class: building_corner, position: [150, 206], max_range: 200}
  - {name: WALL_STUB_2_SW, class: building_corner, position: [60, 250], max_range: 200}
  - {name: WALL_STUB_2_SE, class: building_corner, position: [66, 250], max_range: 200}
  - {name: WALL_STUB_2_NE, class: building_corner, position: [66, 340], max_range: 200}
  - {name: WALL_STUB_2_NW, class: building_corner, position: [60, 340], max_range: 200}
  - {name: WALL_STUB_3_SW, class: building_corner, position: [230, 260], max_range: 200}
  - {name: WALL_STUB_3_SE, class: building_corner, position: [236, 260], max_range: 200}
  - {name: WALL_STUB_3_NE, class: building_corner, position: [236, 330], max_range: 200}
  - {name: WALL_STUB_3_NW, class: building_corner, position: [230, 330], max_range: 200}
  - {name: L_WALL_SW, class: building_corner, position: [320, 300], max_range: 200}
  - {name: L_WALL_SE, class: building_corner, position: [360, 300], max_range: 200}
  - {name: L_WALL_E, class: building_corner, position: [360, 306], max_range: 200}
  - {name: L_WALL_IN, class: building_corner, position: [326, 306], max_range: 200}
  - {name: L_WALL_N, class: building_corner, position: [326, 340], max_range: 200}
  - {name: L_WALL_NW, class: building_corner, position: [320, 340], max_range: 200}
  # Class III (L3246): the base lines of the stubs' long faces.
  - {name: WALL_STUB_1_S_BASE, class: path_edge, segment: [[150, 200], [250, 200]]}
  - {name: WALL_STUB_2_E_BASE, class: path_edge, segment: [[66, 250], [66, 340]]}
  - {name: WALL_STUB_3_W_BASE, class: path_edge, segment: [[230, 260], [230, 330]]}
  # The hall's outer walls, 12 ft high like its pillars: each corner (Class II) and each wall's base
  # line (Class III).
  - {name: WALL_CORNER_00, class: building_corner, position: [0, 0], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_01, class: building_corner, position: [160, 0], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_02, class: building_corner, position: [160, 20], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_03, class: building_corner, position: [240, 20], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_04, class: building_corner, position: [240, 0], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_05, class: building_corner, position: [400, 0], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_06, class: building_corner, position: [400, 120], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_07, class: building_corner, position: [380, 120], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_08, class: building_corner, position: [380, 200], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_09, class: building_corner, position: [400, 200], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_10, class: building_corner, position: [400, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_11, class: building_corner, position: [300, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_12, class: building_corner, position: [300, 370], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_13, class: building_corner, position: [220, 370], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_14, class: building_corner, position: [220, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_15, class: building_corner, position: [100, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_16, class: building_corner, position: [100, 380], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_17, class: building_corner, position: [40, 380], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_18, class: building_corner, position: [40, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_19, class: building_corner, position: [0, 400], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_20, class: building_corner, position: [0, 300], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_21, class: building_corner, position: [25, 300], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_22, class: building_corner, position: [25, 240], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_23, class: building_corner, position: [0, 240], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_24, class: building_corner, position: [0, 150], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_25, class: building_corner, position: [30, 150], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_26, class: building_corner, position: [30, 100], height: 12.0, max_range: 200}
  - {name: WALL_CORNER_27, class: building_corner, position: [0, 100], height: 12.0, max_range: 200}
  - {name: WALL_BASE_00, class: path_edge, segment: [[0, 0], [160, 0]]}
  - {name: WALL_BASE_01, class: path_edge, segment: [[160, 0], [160, 20]]}
  - {name: WALL_BASE_02, class: path_edge, segment: [[160, 20], [240, 20]]}
  - {name: WALL_BASE_03, class: path_edge, segment: [[240, 20], [240, 0]]}
  - {name: WALL_BASE_04, class: path_edge, segment: [[240, 0], [400, 0]]}
  - {name: WALL_BASE_05, class: path_edge, segment: [[400, 0], [400, 120]]}
  - {name: WALL_BASE_06, class: path_edge, segment: [[400, 120], [380, 120]]}
  - {name: WALL_BASE_07, class: path_edge, segment: [[380, 120], [380, 200]]}
  - {name: WALL_BASE_08, class: path_edge, segment: [[380, 200], [400, 200]]}
  - {name: WALL_BASE_09, class: path_edge, segment: [[400, 200], [400, 400]]}
  - {name: WALL_BASE_10, class: path_edge, segment: [[400, 400], [300, 400]]}
  - {name: WALL_BASE_11, class: path_edge, segment: [[300, 400], [300, 370]]}
  - {name: WALL_BASE_12, class: path_edge, segment: [[300, 370], [220, 370]]}
  - {name: WALL_BASE_13, class: path_edge, segment: [[220, 370], [220, 400]]}
  - {name: WALL_BASE_14, class: path_edge, segment: [[220, 400], [100, 400]]}
  - {name: WALL_BASE_15, class: path_edge, segment: [[100, 400], [100, 380]]}
  - {name: WALL_BASE_16, class: path_edge, segment: [[100, 380], [40, 380]]}
  - {name: WALL_BASE_17, class: path_edge, segment: [[40, 380], [40, 400]]}
  - {name: WALL_BASE_18, class: path_edge, segment: [[40, 400], [0, 400]]}
  - {name: WALL_BASE_19, class: path_edge, segment: [[0, 400], [0, 300]]}
  - {name: WALL_BASE_20, class: path_edge, segment: [[0, 300], [25, 300]]}
  - {name: WALL_BASE_21, class: path_edge, segment: [[25, 300], [25, 240]]}
  - {name: WALL_BASE_22, class: path_edge, segment: [[25, 240], [0, 240]]}
  - {name: WALL_BASE_23, class: path_edge, segment: [[0, 240], [0, 150]]}
  - {name: WALL_BASE_24, class: path_edge, segment: [[0, 150], [30, 150]]}
  - {name: WALL_BASE_25, class: path_edge, segment: [[30, 150], [30, 100]]}
  - {name: WALL_BASE_26, class: path_edge, segment: [[30, 100], [0, 100]]}
  - {name: WALL_BASE_27, class: path_edge, segment: [[0, 100], [0, 0]]}
places:
  - {name: lower_left, position: [20, 20]}
  - {name: upper_right, position: [380, 380]}
  - {name: centre, position: [200, 240]}
robot: {radius: 1.5, margin: 1.0}   # Fig. 26: margin 1 ft
