# bedroom_loft: an attic bedroom of 5.2 x 4.0 m, written by hand (sealed test room:
# experiments/generalisation/rooms-second/README.md). The ceiling is flat at 2.8 m over the north
# part and slopes down over the south part to a knee wall of 1.1 m, with rafters and a skylight in
# the slope. A low platform bed (0.4 m) lies under the slope with its head on the knee wall; a brick
# chimney stands free in the middle; the stairwell in the north-east corner is closed by a glass
# balustrade; a desk stands turned 205° with its chair, a clothes rail on the north wall, a low
# chest and floor cushions under the slope, a low bookcase on the west gable.
# x: -2.6 (west) .. 2.6 (east), z: -2.0 (north) .. 2.0 (south).
name: bedroom_loft
category: bedroom
floor_height: 0.0
start: [-0.2, -1.0]
bounds: [-2.6, -2.0, 2.6, 2.0]
light: {direction: [0.3, -1.0, -0.3], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: warm pine planks, white ceiling and slope, pale blue-grey walls
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/planks.png, color: [0.88, 0.66, 0.42]}
  - {mesh: floor.obj, position: [0, 2.8, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.96, 0.94]}
  - {mesh: wall_w.obj, position: [0, 0, -2.0], color: [0.72, 0.78, 0.85]}
  - {mesh: wall_w.obj, position: [0, 0, 2.0], rotation_deg: [0, 180, 0], color: [0.95, 0.94, 0.92]}
  - {mesh: wall_d.obj, position: [-2.6, 0, 0], rotation_deg: [0, 90, 0], color: [0.74, 0.8, 0.86]}
  - {mesh: wall_d.obj, position: [2.6, 0, 0], rotation_deg: [0, 270, 0], color: [0.7, 0.76, 0.83]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [2.54, 0, -0.3], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-2.54, 0, -0.9], rotation_deg: [0, 90, 0], collide: false}

  # the roof: knee wall, the slope from 1.1 m at z = 1.7 up to 2.8 m at z = 0.3, rafters, a ridge beam, a skylight
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, 1.85], scale: [5.2, 1.1, 0.3], color: [0.95, 0.94, 0.92]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0, 1.1, 1.7], rotation_deg: [-39.5, 0, 0], scale: [5.2, 2.2, 1], collide: false, color: [0.96, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 1.1, 1.7], rotation_deg: [-39.5, 0, 0], scale: [0.1, 2.2, 0.12], collide: false, texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.0, 1.1, 1.7], rotation_deg: [-39.5, 0, 0], scale: [0.1, 2.2, 0.12], collide: false, texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.8, 1.1, 1.7], rotation_deg: [-39.5, 0, 0], scale: [0.1, 2.2, 0.12], collide: false, texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 2.62, 0.3], scale: [5.2, 0.18, 0.18], collide: false, texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.9, 1.72, 1.18], rotation_deg: [-39.5, 0, 0], scale: [0.8, 0.9, 1], collide: false, color: [0.55, 0.75, 0.95]}

  # the platform bed under the slope: base, mattress, rust duvet, two pillows at the knee wall
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.4, 0, 0.7], scale: [1.6, 0.22, 2.0], texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.4, 0.22, 0.72], scale: [1.5, 0.16, 1.9], color: [0.96, 0.96, 0.95]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.4, 0.38, 0.4], scale: [1.54, 0.04, 1.3], texture: ../../rooms/textures/carpet.png, color: [0.75, 0.38, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.75, 0.38, 1.42], scale: [0.6, 0.1, 0.35], color: [0.98, 0.98, 0.98]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.05, 0.38, 1.42], scale: [0.6, 0.1, 0.35], color: [0.98, 0.98, 0.98]}

  # the chimney standing free
  - {mesh: ../../rooms/meshes/box.obj, position: [0.3, 0, -0.3], scale: [0.55, 2.8, 0.55], texture: ../../rooms/textures/tiles.png, color: [0.65, 0.32, 0.25]}

  # the stairwell in the north-east corner: its dark opening, a glass balustrade with handrails and a newel post
  - {mesh: ../../rooms/meshes/box.obj, position: [1.95, 0, -1.45], scale: [1.3, 0.004, 1.1], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.22, 0.17, 0.13]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.95, 0, -0.9], scale: [1.3, 0.9, 0.03], color: [0.75, 0.85, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, -1.45], scale: [0.03, 0.9, 1.1], color: [0.75, 0.85, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.95, 0.9, -0.9], scale: [1.34, 0.05, 0.07], color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0.9, -1.45], scale: [0.07, 0.05, 1.1], color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, -0.9], scale: [0.09, 1.0, 0.09], color: [0.6, 0.42, 0.26]}

  # the desk turned 205° with its chair; a clothes rail on the north wall; a low bookcase on the west gable
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [1.75, 0, 0.35], rotation_deg: [0, 205, 0], color: [0.95, 0.95, 0.93]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [1.52, 0, -0.15], rotation_deg: [0, 25, 0], color: [0.2, 0.45, 0.55]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [2.0, 0.2, 0.45]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.9, 0, -1.75], scale: [0.04, 1.6, 0.04], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.5, 0, -1.75], scale: [0.04, 1.6, 0.04], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 1.55, -1.75], scale: [1.44, 0.03, 0.03], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0.75, -1.75], scale: [1.3, 0.8, 0.45], texture: ../../rooms/textures/stripes.png, color: [0.45, 0.55, 0.7]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0, -1.75], scale: [1.3, 0.3, 0.35], texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.26]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.45, 0, -0.9], scale: [0.3, 0.75, 1.1], texture: ../../rooms/textures/planks.png, color: [0.9, 0.88, 0.82]}

  # under the slope: a low chest with a lamp, two floor cushions; a rug
  - {mesh: ../../rooms/meshes/box.obj, position: [0.4, 0, 1.45], scale: [1.0, 0.55, 0.45], color: [0.9, 0.88, 0.82]}
  - {mesh: ../../../../scenes/living_room/meshes/table_lamp.obj, position: [0.2, -0.03, 1.45], collide: false}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.4, 0, 1.3], rotation_deg: [0, 10, 0], scale: [0.55, 0.14, 0.55], texture: ../../rooms/textures/carpet.png, color: [0.95, 0.75, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.05, 0, 1.35], rotation_deg: [0, -15, 0], scale: [0.55, 0.14, 0.55], texture: ../../rooms/textures/carpet.png, color: [0.3, 0.55, 0.5]}
  - {mesh: ../../../../scenes/bedroom/meshes/rug.obj, align: floor_centre, position: [0.1, 0, 0.75], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.85, 0.82, 0.75]}

  # a pendant lamp and a picture
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.6, 2.4, -0.9], scale: [0.4, 0.25, 0.4], collide: false, color: [0.95, 0.92, 0.85]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.6, 1.3, -1.99], scale: [0.7, 0.5, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.8, 0.45, 0.3]}
