# bathroom_ensuite: an en-suite bathroom of 3.2 x 3.5 m, ceiling 2.4 m, written by hand (sealed test
# room: experiments/generalisation/rooms-second/README.md). Two stub walls split the east side into
# a walk-in shower (a glass screen leaves an opening of 0.6 m) and an alcove with the toilet; a low
# bathtub of boxes (0.52 m) lies along the west wall; a vanity and mirror, a towel radiator and a
# laundry basket on the south wall, a round stool standing free.
# x: -1.6 (west) .. 1.6 (east), z: -1.75 (north) .. 1.75 (south).
name: bathroom_ensuite
category: bathroom
floor_height: 0.0
start: [0.1, 0.5]
bounds: [-1.6, -1.75, 1.6, 1.75]
light: {direction: [-0.3, -1.0, 0.25], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: sand floor tiles, sage wall tiles on the north and east walls, dusty pink paint
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.85, 0.78, 0.65]}
  - {mesh: floor.obj, position: [0, 2.4, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.96]}
  - {mesh: wall_w.obj, position: [0, 0, -1.75], texture: ../../rooms/textures/tiles.png, color: [0.66, 0.78, 0.7]}
  - {mesh: wall_w.obj, position: [0, 0, 1.75], rotation_deg: [0, 180, 0], color: [0.9, 0.72, 0.66]}
  - {mesh: wall_d.obj, position: [-1.6, 0, 0], rotation_deg: [0, 90, 0], color: [0.9, 0.7, 0.64]}
  - {mesh: wall_d.obj, position: [1.6, 0, 0], rotation_deg: [0, 270, 0], texture: ../../rooms/textures/tiles.png, color: [0.66, 0.78, 0.7]}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [-1.56, 0, 0.95], rotation_deg: [0, 90, 0], collide: false}

  # stub walls: between shower and toilet (z = -0.55) and south of the toilet alcove (z = 0.5)
  - {mesh: ../../rooms/meshes/box.obj, position: [1.15, 0, -0.55], scale: [0.9, 2.4, 0.1], texture: ../../rooms/textures/tiles.png, color: [0.66, 0.78, 0.7]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, 0.5], scale: [0.6, 2.4, 0.1], texture: ../../rooms/textures/tiles.png, color: [0.66, 0.78, 0.7]}

  # the walk-in shower: tray, glass screen on its west side, a head and a niche shelf
  - {mesh: ../../rooms/meshes/box.obj, position: [1.15, 0, -1.15], scale: [0.9, 0.03, 1.2], collide: false, color: [0.95, 0.95, 0.94]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.72, 0, -1.45], scale: [0.03, 2.0, 0.6], color: [0.72, 0.84, 0.88]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.15, 2.05, -1.5], scale: [0.25, 0.03, 0.25], collide: false, color: [0.7, 0.7, 0.72]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.55, 1.2, -1.1], scale: [0.1, 0.03, 0.5], collide: false, color: [0.95, 0.95, 0.94]}

  # the toilet alcove, a roll holder
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [1.26, 0, -0.02], rotation_deg: [0, 270, 0]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.54, 0.65, 0.3], rotation_deg: [90, 0, 0], scale: [0.11, 0.1, 0.11], collide: false, color: [0.98, 0.98, 0.98]}

  # the low bathtub on the west wall: shell, rim, water, taps, a bath mat
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.22, 0, -0.9], scale: [0.76, 0.52, 1.7], color: [0.97, 0.97, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.22, 0.52, -0.9], scale: [0.62, 0.005, 1.56], collide: false, color: [0.6, 0.78, 0.86]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.22, 0.52, -1.68], scale: [0.06, 0.2, 0.06], collide: false, color: [0.7, 0.7, 0.72]}
  - {mesh: ../../../../scenes/bathroom/meshes/bath_mat.obj, align: floor_centre, position: [-0.55, 0, -0.9], rotation_deg: [0, 90, 0], color: [0.35, 0.45, 0.7]}

  # the south wall: vanity and mirror, towel radiator, laundry basket; a round stool standing free
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [-0.55, 0, 1.5], rotation_deg: [0, 180, 0], color: [0.3, 0.3, 0.34]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [-0.55, 0, 1.74], rotation_deg: [0, 180, 0], scale: [1.2, 1, 1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.05, 0.2, 1.69], scale: [0.5, 1.0, 0.08], texture: ../../rooms/textures/stripes.png, color: [0.85, 0.85, 0.87]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [0.35, 0, 1.55], color: [0.75, 0.6, 0.4]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.45, 0, 0.35], scale: [0.34, 0.45, 0.34], texture: ../../rooms/textures/planks.png, color: [0.7, 0.5, 0.3]}

  # a ceiling light and a picture
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.3, 0.2], scale: [0.35, 0.1, 0.35], collide: false, color: [0.98, 0.98, 0.95]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.59, 1.35, -0.9], rotation_deg: [0, 90, 0], scale: [0.5, 0.4, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.35, 0.5, 0.7]}
