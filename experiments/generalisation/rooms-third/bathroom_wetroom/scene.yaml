# bathroom_wetroom: an accessible wet room of 2.8 x 3.2 m, ceiling 2.4 m, written by hand (sealed
# test room: experiments/generalisation/rooms-third/README.md). The shower is open to the room in
# the north-west corner behind a single glass panel from the north wall, with a fold-down seat
# (0.45 m) and a darker tiled fall on the floor; a wall-hung basin, a toilet with red grab rails
# (one folds out into the room) on the east wall; a wheeled shower chair parked turned 30° leaves a
# passage of 0.7 m to the toilet; a towel radiator, a low cabinet and a laundry hamper.
# x: -1.4 (west) .. 1.4 (east), z: -1.6 (north) .. 1.6 (south).
name: bathroom_wetroom
category: bathroom
floor_height: 0.0
start: [0.3, 1.0]
bounds: [-1.4, -1.6, 1.4, 1.6]
light: {direction: [-0.3, -1.0, -0.2], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: anthracite floor tiles, warm white tiles in the shower, pale aqua paint
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.3, 0.32, 0.34]}
  - {mesh: floor.obj, position: [0, 2.4, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.98, 0.98, 0.98]}
  - {mesh: wall_w.obj, position: [0, 0, -1.6], texture: ../../rooms/textures/tiles.png, color: [0.93, 0.92, 0.88]}
  - {mesh: wall_w.obj, position: [0, 0, 1.6], rotation_deg: [0, 180, 0], color: [0.72, 0.88, 0.86]}
  - {mesh: wall_d.obj, position: [-1.4, 0, 0], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/tiles.png, color: [0.93, 0.92, 0.88]}
  - {mesh: wall_d.obj, position: [1.4, 0, 0], rotation_deg: [0, 270, 0], color: [0.72, 0.88, 0.86]}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [-0.2, 0, 1.56], rotation_deg: [0, 180, 0], scale: [1.1, 1, 1], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-1.34, 0.1, 0.5], rotation_deg: [0, 90, 0], collide: false}

  # the open shower: a darker fall of tiles, one glass panel, a fold-down seat, the head, rail and valve, a drain
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.85, 0, -1.05], scale: [1.1, 0.01, 1.1], collide: false, texture: ../../rooms/textures/tiles.png, color: [0.18, 0.2, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.3, 0, -1.1], scale: [0.02, 2.0, 1.0], color: [0.75, 0.86, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.3, 0, -1.1], scale: [0.04, 0.04, 1.0], collide: false, color: [0.7, 0.7, 0.72]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0.43, -0.95], scale: [0.4, 0.04, 0.45], color: [0.95, 0.95, 0.95]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.37, 0.3, -0.95], scale: [0.05, 0.17, 0.4], color: [0.7, 0.7, 0.72]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.95, 2.0, -1.4], scale: [0.25, 0.03, 0.25], collide: false, color: [0.75, 0.75, 0.78]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.37, 1.0, -1.35], scale: [0.03, 1.1, 0.03], collide: false, color: [0.75, 0.75, 0.78]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.8, 1.0, -1.58], scale: [0.2, 0.14, 0.04], collide: false, color: [0.75, 0.75, 0.78]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.85, 0.01, -1.05], scale: [0.12, 0.005, 0.12], collide: false, color: [0.6, 0.6, 0.62]}

  # the east wall: a wall-hung basin with its trap and a mirror, the toilet with a rail on the wall and a fold-out rail
  - {mesh: ../../rooms/meshes/box.obj, position: [1.17, 0.66, -1.05], scale: [0.46, 0.2, 0.56], color: [0.97, 0.97, 0.97]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.3, 0.35, -1.05], scale: [0.06, 0.31, 0.06], color: [0.8, 0.8, 0.82]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.32, 0.86, -1.05], scale: [0.04, 0.14, 0.04], collide: false, color: [0.8, 0.8, 0.82]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [1.39, 0, -1.05], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [1.06, 0, 0.25], rotation_deg: [0, 270, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.37, 0.75, 0.65], scale: [0.04, 0.04, 0.5], collide: false, color: [0.85, 0.2, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.06, 0.75, -0.12], scale: [0.68, 0.05, 0.05], color: [0.85, 0.2, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.38, 0.6, -0.12], scale: [0.04, 0.3, 0.12], color: [0.7, 0.7, 0.72]}

  # a wheeled shower chair parked turned 30°: seat, back, four legs on castors
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.3, 0.5, 0.7], rotation_deg: [0, 30, 0], scale: [0.46, 0.05, 0.44], color: [0.92, 0.92, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.2, 0.55, 0.87], rotation_deg: [0, 30, 0], scale: [0.46, 0.42, 0.04], color: [0.92, 0.92, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.03, 0, 0.76], rotation_deg: [0, 30, 0], scale: [0.03, 0.5, 0.03], color: [0.6, 0.6, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.38, 0, 0.96], rotation_deg: [0, 30, 0], scale: [0.03, 0.5, 0.03], color: [0.6, 0.6, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.22, 0, 0.44], rotation_deg: [0, 30, 0], scale: [0.03, 0.5, 0.03], color: [0.6, 0.6, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.57, 0, 0.64], rotation_deg: [0, 30, 0], scale: [0.03, 0.5, 0.03], color: [0.6, 0.6, 0.62]}

  # the south and west walls: a towel radiator, a low cabinet, a laundry hamper
  - {mesh: ../../rooms/meshes/box.obj, position: [0.95, 0.2, 1.55], scale: [0.5, 1.0, 0.08], texture: ../../rooms/textures/stripes.png, color: [0.85, 0.85, 0.87]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.2, 1.0, 1.45], scale: [0.05, 0.02, 0.05], collide: false, color: [0.85, 0.85, 0.87]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0, 0.05], scale: [0.38, 0.55, 0.5], texture: ../../rooms/textures/planks.png, color: [0.6, 0.48, 0.35]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [-1.15, 0, 1.35], color: [0.4, 0.55, 0.6]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [-1.2, 0.55, 0.05], scale: [0.5, 0.5, 0.5], collide: false}

  # lights, a picture
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.85, 2.35, -1.0], scale: [0.25, 0.05, 0.25], collide: false, color: [0.99, 0.99, 0.97]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.4, 2.35, 0.5], scale: [0.3, 0.05, 0.3], collide: false, color: [0.99, 0.99, 0.97]}
  - {mesh: ../../../../scenes/bathroom/meshes/painting_2.obj, position: [0.2, 0, -1.59], collide: false}
