# bedroom_bunk: a child's bedroom of 3.8 x 3.4 m, ceiling 2.5 m, written by hand (sealed test room:
# experiments/generalisation/rooms-third/README.md). A pine bunk bed of boxes stands on the west
# wall with its ladder at the foot; a low play table turned 20° with two stools stands beyond it;
# a rocking horse turned 35° stands free in the middle; a desk on the north wall with its chair
# pulled out leaves a passage of 0.65 m to the wardrobe on the east wall; a low toy chest, a low
# bookcase under the south window and a round rug.
# x: -1.9 (west) .. 1.9 (east), z: -1.7 (north) .. 1.7 (south).
name: bedroom_bunk
category: bedroom
floor_height: 0.0
start: [0.2, -0.1]
bounds: [-1.9, -1.7, 1.9, 1.7]
light: {direction: [-0.2, -1.0, 0.45], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: white-washed boards, a yellow striped north wall, sky blue walls
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/planks.png, color: [0.86, 0.86, 0.84]}
  - {mesh: floor.obj, position: [0, 2.5, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.98]}
  - {mesh: wall_w.obj, position: [0, 0, -1.7], texture: ../../rooms/textures/stripes.png, color: [0.95, 0.85, 0.45]}
  - {mesh: wall_w.obj, position: [0, 0, 1.7], rotation_deg: [0, 180, 0], color: [0.62, 0.78, 0.9]}
  - {mesh: wall_d.obj, position: [-1.9, 0, 0], rotation_deg: [0, 90, 0], color: [0.61, 0.77, 0.89]}
  - {mesh: wall_d.obj, position: [1.9, 0, 0], rotation_deg: [0, 270, 0], color: [0.63, 0.79, 0.91]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [0.6, 0, 1.64], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [1.86, 0, 1.15], rotation_deg: [0, 270, 0], collide: false}

  # the bunk bed: four posts, the lower bunk (base, mattress, red duvet, pillow), the upper bunk and its rail
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.87, 0, -1.67], scale: [0.06, 1.75, 0.06], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.97, 0, -1.67], scale: [0.06, 1.75, 0.06], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.87, 0, 0.32], scale: [0.06, 1.75, 0.06], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.97, 0, 0.32], scale: [0.06, 1.75, 0.06], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 0, -0.68], scale: [0.9, 0.3, 1.95], texture: ../../rooms/textures/planks.png, color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 0.3, -0.68], scale: [0.86, 0.15, 1.9], color: [0.96, 0.96, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 0.45, -0.45], scale: [0.88, 0.05, 1.4], texture: ../../rooms/textures/checker.png, color: [0.8, 0.25, 0.25]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 0.45, -1.42], scale: [0.55, 0.1, 0.32], color: [0.98, 0.98, 0.98]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 1.25, -0.68], scale: [0.9, 0.12, 1.95], texture: ../../rooms/textures/planks.png, color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 1.37, -0.68], scale: [0.86, 0.14, 1.9], color: [0.96, 0.96, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.42, 1.51, -0.5], scale: [0.88, 0.05, 1.4], texture: ../../rooms/textures/stripes.png, color: [0.3, 0.45, 0.8]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.97, 1.45, -0.85], scale: [0.04, 0.08, 1.6], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.97, 1.7, -0.85], scale: [0.04, 0.05, 1.6], color: [0.85, 0.7, 0.5]}

  # the ladder at the foot of the bunk, on its room side
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 0, 0.03], scale: [0.04, 1.5, 0.04], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 0, 0.32], scale: [0.04, 1.5, 0.04], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 0.3, 0.175], scale: [0.03, 0.03, 0.28], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 0.6, 0.175], scale: [0.03, 0.03, 0.28], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 0.9, 0.175], scale: [0.03, 0.03, 0.28], color: [0.85, 0.7, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.91, 1.2, 0.175], scale: [0.03, 0.03, 0.28], color: [0.85, 0.7, 0.5]}

  # beyond the bunk: a low play table turned 20° and two small stools
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0.42, 1.05], rotation_deg: [0, 20, 0], scale: [0.65, 0.04, 0.55], color: [0.95, 0.75, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0, 1.05], rotation_deg: [0, 20, 0], scale: [0.5, 0.42, 0.4], color: [0.3, 0.65, 0.45]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.7, 0, 0.97], scale: [0.28, 0.28, 0.28], color: [0.85, 0.3, 0.45]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.46, 0, 0.61], scale: [0.28, 0.28, 0.28], color: [0.3, 0.5, 0.85]}

  # a rocking horse turned 35°: rockers, legs, body, neck and head, a red saddle
  - {mesh: ../../rooms/meshes/box.obj, position: [0.73, 0, 0.66], rotation_deg: [0, 35, 0], scale: [0.04, 0.07, 0.85], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.47, 0, 0.84], rotation_deg: [0, 35, 0], scale: [0.04, 0.07, 0.85], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.86, 0.07, 0.84], rotation_deg: [0, 35, 0], scale: [0.04, 0.3, 0.04], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0.07, 1.02], rotation_deg: [0, 35, 0], scale: [0.04, 0.3, 0.04], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0.07, 0.48], rotation_deg: [0, 35, 0], scale: [0.04, 0.3, 0.04], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.34, 0.07, 0.66], rotation_deg: [0, 35, 0], scale: [0.04, 0.3, 0.04], color: [0.55, 0.35, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0.37, 0.75], rotation_deg: [0, 35, 0], scale: [0.24, 0.22, 0.6], color: [0.88, 0.88, 0.86]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.77, 0.55, 1.0], rotation_deg: [0, 35, 0], scale: [0.12, 0.32, 0.16], color: [0.88, 0.88, 0.86]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0.59, 0.72], rotation_deg: [0, 35, 0], scale: [0.26, 0.04, 0.22], color: [0.75, 0.15, 0.15]}

  # the north wall: a desk and its chair pulled out; the east wall: a wardrobe, a low toy chest
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [0.3, 0, -1.41], color: [0.95, 0.95, 0.95]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [0.35, 0, -0.88], rotation_deg: [0, 160, 0], color: [0.3, 0.45, 0.8]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [0.7, 0.2, -1.5], color: [0.95, 0.75, 0.2]}
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [1.6, 0, -0.9], rotation_deg: [0, 270, 0], scale: [0.7, 1, 1], color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.7, 0, 0.4], scale: [0.4, 0.4, 0.6], texture: ../../rooms/textures/planks.png, color: [0.3, 0.65, 0.45]}

  # the south wall: a low bookcase under the window with a doll's house on it; a round rug
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0, 1.53], scale: [1.1, 0.7, 0.34], color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.6, 0.05, 1.48], scale: [1.0, 0.28, 0.26], texture: ../../rooms/textures/stripes.png, color: [0.7, 0.4, 0.55]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.35, 0.7, 1.52], scale: [0.45, 0.35, 0.28], collide: false, color: [0.95, 0.85, 0.75]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.35, 1.05, 1.52], scale: [0.5, 0.06, 0.32], collide: false, color: [0.7, 0.25, 0.2]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.3, 0, 0.3], scale: [1.5, 0.01, 1.5], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.95, 0.7, 0.4]}

  # pictures, the ceiling lamp
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.3, 1.3, -1.69], scale: [0.45, 0.55, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.4, 0.7, 0.4]}
  - {mesh: ../../../../scenes/bedroom/meshes/painting_4.obj, position: [1.89, 0, 0.4], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.2, 2.3, 0.0], scale: [0.5, 0.2, 0.5], collide: false, color: [0.98, 0.85, 0.5]}
