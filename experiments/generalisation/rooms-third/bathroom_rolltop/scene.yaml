# bathroom_rolltop: a bathroom of 3.6 x 3.4 m, ceiling 2.7 m, written by hand (sealed test room:
# experiments/generalisation/rooms-third/README.md). A copper roll-top bath on four feet stands free
# in the north-west half, turned 10°, with a floor-standing tap at its east end: 0.78 m behind it
# to the north wall, 0.58 m to the west wall and 0.7 m from the tap to the double vanity on the east
# wall. A glass shower cubicle in the north-east corner, the toilet on the south wall, a towel
# ladder leaning on the west wall, a round stool standing free, a laundry basket and a plant.
# x: -1.8 (west) .. 1.8 (east), z: -1.7 (north) .. 1.7 (south).
name: bathroom_rolltop
category: bathroom
floor_height: 0.0
start: [0.4, 0.6]
bounds: [-1.8, -1.7, 1.8, 1.7]
light: {direction: [0.3, -1.0, 0.25], ambient: 0.43}
cull_back_faces: false
objects:
  # shell: sand tiles, dark blue paint north and west, pale pink plaster east and south
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.82, 0.74, 0.62]}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.96, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, -1.7], color: [0.16, 0.26, 0.32]}
  - {mesh: wall_w.obj, position: [0, 0, 1.7], rotation_deg: [0, 180, 0], color: [0.9, 0.8, 0.76]}
  - {mesh: wall_d.obj, position: [-1.8, 0, 0], rotation_deg: [0, 90, 0], color: [0.17, 0.27, 0.33]}
  - {mesh: wall_d.obj, position: [1.8, 0, 0], rotation_deg: [0, 270, 0], color: [0.9, 0.8, 0.76]}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [0.5, 0, 1.66], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-0.35, 0.2, -1.64], collide: false}

  # the roll-top bath turned 10°: a copper body with rounded ends, white enamel, water, four feet, the tap
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.35, 0.12, -0.45], rotation_deg: [0, 10, 0], scale: [1.0, 0.52, 0.75], color: [0.7, 0.45, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.14, 0.12, -0.54], scale: [0.75, 0.52, 0.75], color: [0.7, 0.45, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.84, 0.12, -0.36], scale: [0.75, 0.52, 0.75], color: [0.7, 0.45, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.35, 0.64, -0.45], rotation_deg: [0, 10, 0], scale: [1.5, 0.005, 0.66], collide: false, color: [0.97, 0.97, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.35, 0.645, -0.45], rotation_deg: [0, 10, 0], scale: [1.36, 0.005, 0.56], collide: false, color: [0.62, 0.8, 0.84]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.14, -0.01, -0.25], scale: [0.08, 0.14, 0.08], color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.74, -0.01, -0.1], scale: [0.08, 0.14, 0.08], color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.04, -0.01, -0.8], scale: [0.08, 0.14, 0.08], color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.84, -0.01, -0.65], scale: [0.08, 0.14, 0.08], color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.59, 0, -0.61], scale: [0.06, 0.95, 0.06], color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.48, 0.92, -0.59], rotation_deg: [0, 10, 0], scale: [0.22, 0.03, 0.03], color: [0.8, 0.6, 0.28]}

  # the shower cubicle in the north-east corner: tray, two glass sides with an opening of 0.55 m, the head
  - {mesh: ../../rooms/meshes/box.obj, position: [1.35, 0, -1.25], scale: [0.9, 0.04, 0.9], collide: false, color: [0.95, 0.95, 0.95]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.9, 0, -1.25], scale: [0.02, 2.0, 0.9], color: [0.75, 0.85, 0.86]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.625, 0, -0.8], scale: [0.35, 2.0, 0.02], color: [0.75, 0.85, 0.86]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.5, 2.05, -1.45], scale: [0.22, 0.03, 0.22], collide: false, color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.35, 0, -1.69], scale: [0.9, 2.1, 1], collide: false, texture: ../../rooms/textures/tiles.png, color: [0.92, 0.9, 0.86]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.79, 0, -1.25], rotation_deg: [0, 270, 0], scale: [0.9, 2.1, 1], collide: false, texture: ../../rooms/textures/tiles.png, color: [0.92, 0.9, 0.86]}

  # the east wall: a double vanity in oak with two mirrors and a wall light
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [1.55, 0, 0.0], rotation_deg: [0, 270, 0], color: [0.72, 0.56, 0.37]}
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [1.55, 0, 0.76], rotation_deg: [0, 270, 0], color: [0.72, 0.56, 0.37]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [1.79, 0, 0.0], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [1.79, 0, 0.76], rotation_deg: [0, 270, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.77, 1.9, 0.38], scale: [0.05, 0.08, 0.5], collide: false, color: [0.8, 0.6, 0.28]}

  # the south wall: the toilet, a laundry basket; the west wall: a towel ladder leaning; a round stool; a plant
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [-1.1, 0, 1.36], rotation_deg: [0, 180, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.1, 0.9, 1.62], scale: [0.3, 0.03, 0.14], collide: false, color: [0.72, 0.56, 0.37]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [1.5, 0, 1.45], color: [0.55, 0.45, 0.35]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0, 0.45], rotation_deg: [0, 0, 12], scale: [0.04, 1.6, 0.04], color: [0.6, 0.45, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0, 0.9], rotation_deg: [0, 0, 12], scale: [0.04, 1.6, 0.04], color: [0.6, 0.45, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.556, 0.5, 0.675], rotation_deg: [0, 0, 12], scale: [0.03, 0.03, 0.45], color: [0.6, 0.45, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.641, 0.9, 0.675], rotation_deg: [0, 0, 12], scale: [0.03, 0.03, 0.45], color: [0.6, 0.45, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.54, 0.55, 0.675], rotation_deg: [0, 0, 12], scale: [0.05, 0.5, 0.4], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.95, 0.92, 0.85]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.3, 0, 0.55], scale: [0.34, 0.45, 0.34], texture: ../../rooms/textures/planks.png, color: [0.6, 0.45, 0.3]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [-1.5, 0, -1.4]}

  # lights, pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.3, 2.2, -0.45], scale: [0.4, 0.3, 0.4], collide: false, color: [0.8, 0.6, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.6, 2.6, 0.8], scale: [0.3, 0.08, 0.3], collide: false, color: [0.99, 0.99, 0.96]}
  - {mesh: ../../../../scenes/bathroom/meshes/painting_1.obj, position: [-1.79, 0, -0.45], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/painting_3.obj, position: [-0.2, 0, 1.69], rotation_deg: [0, 180, 0], collide: false}
