# bedroom_small: a small bedroom of 3.0 x 4.0 m, ceiling 2.5 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). The bed is pushed into the north-west corner, a
# wardrobe on the east wall leaves a passage of 0.75 m beside it, a desk stands under the window.
# x: -1.5 (west) .. 1.5 (east), z: -2.0 (north) .. 2.0 (south).
name: bedroom_small
category: bedroom
floor_height: 0.0
start: [0.6, -0.5]
bounds: [-1.5, -2.0, 1.5, 2.0]
light: {direction: [0.2, -1.0, -0.5], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: beige carpet, lilac walls, a striped wall behind the bed
  - {mesh: floor.obj, collide: false, texture: ../textures/carpet.png, color: [0.85, 0.78, 0.65]}
  - {mesh: floor.obj, position: [0, 2.5, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.97]}
  - {mesh: wall_w.obj, position: [0, 0, -2.0], texture: ../textures/stripes.png, color: [0.75, 0.62, 0.82]}
  - {mesh: wall_w.obj, position: [0, 0, 2.0], rotation_deg: [0, 180, 0], color: [0.72, 0.62, 0.8]}
  - {mesh: wall_d.obj, position: [-1.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.7, 0.6, 0.78]}
  - {mesh: wall_d.obj, position: [1.5, 0, 0], rotation_deg: [0, 270, 0], color: [0.74, 0.64, 0.82]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-0.8, 0, 1.94], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [1.46, 0, -1.2], rotation_deg: [0, 270, 0], collide: false}

  # the bed in its corner, a nightstand and lamp, a rug beside it
  - {mesh: ../../../../scenes/bedroom/meshes/bed.obj, align: floor_centre, position: [-0.66, 0, -0.94]}
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [0.44, 0, -1.78], color: [0.95, 0.95, 0.92]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [0.44, 0, -1.78]}
  - {mesh: ../meshes/box.obj, position: [0.55, 0, -0.45], scale: [0.7, 0.01, 1.5], collide: false, texture: ../textures/checker.png, color: [0.6, 0.75, 0.95]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [-1.28, 0, 0.42]}

  # the wardrobe on the east wall
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [1.2, 0, 0.98], rotation_deg: [0, 270, 0], color: [0.93, 0.9, 0.82]}

  # desk and chair under the window, a shelf above
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [-0.8, 0, 1.71], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [-0.75, 0, 1.12], color: [0.15, 0.15, 0.15]}
  - {mesh: ../meshes/box.obj, position: [-1.35, 0.8, 1.71], scale: [0.22, 0.3, 0.22], color: [0.2, 0.55, 0.3]}

  # pictures and the ceiling light
  - {mesh: ../meshes/plane.obj, position: [-0.66, 1.35, -1.99], scale: [0.9, 0.55, 1], collide: false, texture: ../textures/parquet.png, color: [0.95, 0.6, 0.3]}
  - {mesh: ../meshes/plane.obj, position: [-1.49, 1.3, -0.1], rotation_deg: [0, 90, 0], scale: [0.4, 0.5, 1], collide: false, color: [0.2, 0.3, 0.55]}
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.38, 0], scale: [0.45, 0.12, 0.45], collide: false, color: [0.98, 0.96, 0.9]}
