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
places:
  - {name: lower_left, position: [20, 20]}
  - {name: upper_right, position: [380, 380]}
  - {name: centre, position: [200, 240]}
robot: {radius: 1.5, margin: 1.0}   # Fig. 26: margin 1 ft
