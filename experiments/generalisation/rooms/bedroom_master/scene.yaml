# bedroom_master: a bedroom of 5.6 x 4.6 m, ceiling 2.9 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). A king-size bed built from boxes (teal duvet, grey
# headboard) stands out from the north wall with a bench at its foot; two wardrobes line the west
# wall and turn into an L with a dresser and mirror; an armchair sits turned into the south-east
# corner. x: -2.8 (west) .. 2.8 (east), z: -2.3 (north) .. 2.3 (south).
name: bedroom_master
category: bedroom
floor_height: 0.0
start: [1.2, 0.6]
bounds: [-2.8, -2.3, 2.8, 2.3]
light: {direction: [-0.35, -1.0, 0.3], ambient: 0.37}
cull_back_faces: false
objects:
  # shell: grey planks, rose wallpaper behind the bed, grey-teal walls
  - {mesh: floor.obj, collide: false, texture: ../textures/planks.png, color: [0.72, 0.71, 0.68]}
  - {mesh: floor.obj, position: [0, 2.9, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.96, 0.94]}
  - {mesh: wall_w.obj, position: [0, 0, -2.3], texture: ../textures/stripes.png, color: [0.85, 0.62, 0.62]}
  - {mesh: wall_w.obj, position: [0, 0, 2.3], rotation_deg: [0, 180, 0], color: [0.5, 0.62, 0.62]}
  - {mesh: wall_d.obj, position: [-2.8, 0, 0], rotation_deg: [0, 90, 0], color: [0.48, 0.6, 0.6]}
  - {mesh: wall_d.obj, position: [2.8, 0, 0], rotation_deg: [0, 270, 0], color: [0.52, 0.64, 0.64]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [0.5, 0, 2.24], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [2.74, 0, 0.9], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [2.76, 0, -0.75], rotation_deg: [0, 270, 0], collide: false}

  # the bed: base, mattress, duvet, pillows, headboard; a rug under it and a bench at its foot
  - {mesh: ../meshes/box.obj, position: [0, 0, -1.2], scale: [1.9, 0.35, 2.1], color: [0.3, 0.2, 0.14]}
  - {mesh: ../meshes/box.obj, position: [0, 0.35, -1.2], scale: [1.8, 0.22, 2.0], color: [0.93, 0.92, 0.88]}
  - {mesh: ../meshes/box.obj, position: [0, 0.57, -0.85], scale: [1.84, 0.06, 1.36], texture: ../textures/carpet.png, color: [0.15, 0.45, 0.5]}
  - {mesh: ../meshes/box.obj, position: [-0.45, 0.57, -1.95], scale: [0.62, 0.13, 0.36], color: [0.97, 0.97, 0.97]}
  - {mesh: ../meshes/box.obj, position: [0.45, 0.57, -1.95], scale: [0.62, 0.13, 0.36], color: [0.97, 0.97, 0.97]}
  - {mesh: ../meshes/box.obj, position: [0, 0, -2.25], scale: [2.0, 1.15, 0.09], texture: ../textures/carpet.png, color: [0.5, 0.5, 0.56]}
  - {mesh: ../meshes/box.obj, position: [0, 0, -0.9], scale: [2.8, 0.01, 3.0], collide: false, texture: ../textures/carpet.png, color: [0.9, 0.86, 0.78]}
  - {mesh: ../meshes/box.obj, position: [0, 0, 0.12], scale: [1.4, 0.45, 0.42], color: [0.85, 0.62, 0.18]}
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [-1.32, 0, -2.06]}
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [1.32, 0, -2.06]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [-1.32, 0, -2.06]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [1.32, 0, -2.06]}

  # wardrobes along the west wall, turning into an L with the dresser and its mirror
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [-2.5, 0, -1.42], rotation_deg: [0, 90, 0], color: [0.25, 0.27, 0.3]}
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [-2.5, 0, 0.34], rotation_deg: [0, 90, 0], color: [0.25, 0.27, 0.3]}
  - {mesh: ../../../../scenes/bedroom/meshes/dresser.obj, align: floor_centre, position: [-1.9, 0, 2.07], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/bedroom/meshes/mirror.obj, position: [-1.9, 0, 2.29], rotation_deg: [0, 180, 0]}

  # reading corner: an armchair turned into the room, a floor lamp, a little round table
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [2.1, 0, 1.6], rotation_deg: [0, 225, 0], color: [0.55, 0.2, 0.25]}
  - {mesh: ../../../../scenes/bedroom/meshes/floor_lamp.obj, align: floor_centre, position: [2.52, 0, 2.02]}
  - {mesh: ../meshes/cylinder.obj, position: [1.35, 0, 1.95], scale: [0.45, 0.55, 0.45], color: [0.9, 0.9, 0.88]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [2.5, 0, -2.02]}

  # pictures and the ceiling light
  - {mesh: ../meshes/plane.obj, position: [-2.79, 1.4, 1.5], rotation_deg: [0, 90, 0], scale: [0.8, 0.6, 1], collide: false, texture: ../textures/checker.png, color: [0.3, 0.5, 0.8]}
  - {mesh: ../meshes/plane.obj, position: [1.3, 1.5, 2.29], rotation_deg: [0, 180, 0], scale: [0.7, 0.5, 1], collide: false, texture: ../textures/parquet.png, color: [0.9, 0.8, 0.4]}
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.7, -0.6], scale: [0.6, 0.2, 0.6], collide: false, color: [0.98, 0.95, 0.85]}
