# bathroom_family: a bathroom of 3.6 x 3.0 m, ceiling 2.5 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). A bathtub on the north wall, a walk-in shower with a
# glass side in the north-east corner, a toilet on the east wall, a double vanity with two mirrors
# on the south wall; blue floor tiles, white wall tiles. x: -1.8 .. 1.8, z: -1.5 (north) .. 1.5.
name: bathroom_family
category: bathroom
floor_height: 0.0
start: [0.2, 0.2]
bounds: [-1.8, -1.5, 1.8, 1.5]
light: {direction: [0.3, -1.0, 0.4], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: blue floor tiles, white wall tiles on two walls, pale aqua paint on the others
  - {mesh: floor.obj, collide: false, texture: ../textures/tiles.png, color: [0.45, 0.6, 0.85]}
  - {mesh: floor.obj, position: [0, 2.5, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.97]}
  - {mesh: wall_w.obj, position: [0, 0, -1.5], texture: ../textures/tiles.png, color: [0.96, 0.96, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, 1.5], rotation_deg: [0, 180, 0], color: [0.7, 0.85, 0.85]}
  - {mesh: wall_d.obj, position: [-1.8, 0, 0], rotation_deg: [0, 90, 0], color: [0.68, 0.83, 0.84]}
  - {mesh: wall_d.obj, position: [1.8, 0, 0], rotation_deg: [0, 270, 0], texture: ../textures/tiles.png, color: [0.96, 0.96, 0.95]}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [1.0, 0, 1.46], rotation_deg: [0, 180, 0], collide: false}

  # bathtub and mat on the north wall
  - {mesh: ../../../../scenes/bathroom/meshes/bathtub.obj, align: floor_centre, position: [-0.95, 0, -1.1]}
  - {mesh: ../../../../scenes/bathroom/meshes/bath_mat.obj, align: floor_centre, position: [-0.95, 0, -0.42], color: [0.95, 0.75, 0.25]}

  # the shower: tray, glass side, head
  - {mesh: ../meshes/box.obj, position: [1.35, 0, -1.05], scale: [0.9, 0.04, 0.9], collide: false, color: [0.93, 0.93, 0.93]}
  - {mesh: ../meshes/box.obj, position: [0.9, 0, -1.05], scale: [0.03, 2.0, 0.9], color: [0.7, 0.84, 0.9]}
  - {mesh: ../meshes/cylinder.obj, position: [1.35, 2.0, -1.4], scale: [0.22, 0.04, 0.22], collide: false, color: [0.6, 0.6, 0.62]}

  # toilet on the east wall, double vanity and mirrors on the south wall
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [1.46, 0, 0.25], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [-1.1, 0, 1.25], rotation_deg: [0, 180, 0], color: [0.55, 0.35, 0.22]}
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [-0.36, 0, 1.25], rotation_deg: [0, 180, 0], color: [0.55, 0.35, 0.22]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [-1.1, 0, 1.49], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [-0.36, 0, 1.49], rotation_deg: [0, 180, 0]}

  # west wall: towel rack, laundry basket, a small cabinet up high
  - {mesh: ../../../../scenes/bathroom/meshes/towel_rack.obj, position: [-1.76, 0, -0.2], rotation_deg: [0, 90, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [-1.58, 0, 0.55], color: [0.3, 0.55, 0.4]}
  - {mesh: ../meshes/box.obj, position: [-1.65, 1.5, 0.55], scale: [0.3, 0.6, 0.5], color: [0.95, 0.95, 0.95]}
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.38, 0], scale: [0.35, 0.12, 0.35], collide: false, color: [0.98, 0.98, 0.95]}
