# bedroom_twin: a children's twin bedroom of 4.4 x 3.8 m, ceiling 2.5 m, written by hand (sealed test
# room: experiments/generalisation/rooms-second/README.md). Two single beds built from boxes (0.5 m
# high) stand with their heads on the north wall and a nightstand between them, leaving a passage of
# 0.7 m; a low toy chest stands at the foot of the east bed. A wardrobe on the east wall, a desk and
# chair under the south window, a dresser, a round beanbag and a laundry basket.
# x: -2.2 (west) .. 2.2 (east), z: -1.9 (north) .. 1.9 (south).
name: bedroom_twin
category: bedroom
floor_height: 0.0
start: [1.0, 0.6]
bounds: [-2.2, -1.9, 2.2, 1.9]
light: {direction: [-0.25, -1.0, 0.35], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: pale ash planks, pink striped north wall, pale yellow-green walls
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/planks.png, color: [0.9, 0.82, 0.68]}
  - {mesh: floor.obj, position: [0, 2.5, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.97]}
  - {mesh: wall_w.obj, position: [0, 0, -1.9], texture: ../../rooms/textures/stripes.png, color: [0.92, 0.72, 0.76]}
  - {mesh: wall_w.obj, position: [0, 0, 1.9], rotation_deg: [0, 180, 0], color: [0.82, 0.86, 0.66]}
  - {mesh: wall_d.obj, position: [-2.2, 0, 0], rotation_deg: [0, 90, 0], color: [0.83, 0.87, 0.67]}
  - {mesh: wall_d.obj, position: [2.2, 0, 0], rotation_deg: [0, 270, 0], color: [0.81, 0.85, 0.65]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-1.1, 0, 1.84], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [2.16, 0, 1.15], rotation_deg: [0, 270, 0], collide: false}

  # the west bed: frame, mattress, coral duvet, pillow, headboard
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0, -0.9], scale: [0.9, 0.3, 2.0], texture: ../../rooms/textures/planks.png, color: [0.95, 0.95, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0.3, -0.88], scale: [0.86, 0.16, 1.94], color: [0.96, 0.96, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0.46, -0.6], scale: [0.88, 0.05, 1.4], texture: ../../rooms/textures/checker.png, color: [0.9, 0.5, 0.45]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0.46, -1.6], scale: [0.6, 0.1, 0.35], color: [0.98, 0.98, 0.98]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0, -1.87], scale: [0.9, 0.9, 0.05], color: [0.95, 0.95, 0.92]}

  # the east bed: the same with a sea green duvet
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0, -0.9], scale: [0.9, 0.3, 2.0], texture: ../../rooms/textures/planks.png, color: [0.95, 0.95, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0.3, -0.88], scale: [0.86, 0.16, 1.94], color: [0.96, 0.96, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0.46, -0.6], scale: [0.88, 0.05, 1.4], texture: ../../rooms/textures/stripes.png, color: [0.4, 0.7, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0.46, -1.6], scale: [0.6, 0.1, 0.35], color: [0.98, 0.98, 0.98]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0, -1.87], scale: [0.9, 0.9, 0.05], color: [0.95, 0.95, 0.92]}

  # between the beds: a nightstand and lamp; at the foot of the east bed a low toy chest
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [-0.65, 0, -1.68], scale: [0.9, 1, 1], color: [0.95, 0.8, 0.3]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [-0.65, 0, -1.7]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.15, 0, 0.36], scale: [0.8, 0.42, 0.42], texture: ../../rooms/textures/planks.png, color: [0.3, 0.45, 0.75]}
  - {mesh: ../../../../scenes/bedroom/meshes/rug.obj, align: floor_centre, position: [-0.7, 0, 0.55], collide: false, texture: ../../rooms/textures/checker.png, color: [0.55, 0.75, 0.9]}

  # the east wall: a wardrobe; the south wall: a desk and chair, a dresser
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [1.9, 0, -0.95], rotation_deg: [0, 270, 0], color: [0.95, 0.95, 0.92]}
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [-1.2, 0, 1.6], rotation_deg: [0, 180, 0], color: [0.9, 0.85, 0.75]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [-1.05, 0, 1.0], rotation_deg: [0, 340, 0], color: [0.9, 0.5, 0.45]}
  - {mesh: ../../../../scenes/bedroom/meshes/dresser.obj, align: floor_centre, position: [0.7, 0, 1.66], rotation_deg: [0, 180, 0], color: [0.4, 0.7, 0.6]}
  - {mesh: ../../../../scenes/bedroom/meshes/mirror.obj, position: [0.7, 0, 1.89], rotation_deg: [0, 180, 0]}

  # a beanbag, a laundry basket, a plant
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.85, 0, 0.6], scale: [0.6, 0.4, 0.6], texture: ../../rooms/textures/carpet.png, color: [0.95, 0.7, 0.25]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [1.3, 0, 1.68], color: [0.85, 0.85, 0.8]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [-1.95, 0, 1.65]}

  # lamp and pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.3, 2.35, 0.0], scale: [0.5, 0.15, 0.5], collide: false, color: [0.98, 0.9, 0.6]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.45, 1.2, -1.89], scale: [0.5, 0.4, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.3, 0.55, 0.8]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.15, 1.2, -1.89], scale: [0.5, 0.4, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.9, 0.6, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.19, 1.3, -0.6], rotation_deg: [0, 90, 0], scale: [0.7, 0.5, 1], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.5, 0.4, 0.75]}
