# living_reading: a small reading room of 4.6 x 3.6 m, ceiling 2.6 m, written by hand (sealed test
# room: experiments/generalisation/rooms-second/README.md). A chimney breast juts out of the east
# wall with a hearth in front of it and an alcove either side (a bookcase in one, a low record
# cabinet and a plant in the other); the west wall is lined with bookcases. Two armchairs turned
# 60° and 120° face the fire, a round low table behind the gap between them; a low daybed lies under the south window, a
# footstool stands turned 25° in the middle.
# x: -2.3 (west) .. 2.3 (east), z: -1.8 (north) .. 1.8 (south).
name: living_reading
category: living_room
floor_height: 0.0
start: [-0.6, -0.3]
bounds: [-2.3, -1.8, 2.3, 1.8]
light: {direction: [0.3, -1.0, -0.2], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: a red-brown carpet, bottle green walls, a cream chimney breast
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/carpet.png, color: [0.55, 0.25, 0.22]}
  - {mesh: floor.obj, position: [0, 2.6, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.94, 0.92, 0.86]}
  - {mesh: wall_w.obj, position: [0, 0, -1.8], color: [0.25, 0.38, 0.3]}
  - {mesh: wall_w.obj, position: [0, 0, 1.8], rotation_deg: [0, 180, 0], color: [0.27, 0.4, 0.32]}
  - {mesh: wall_d.obj, position: [-2.3, 0, 0], rotation_deg: [0, 90, 0], color: [0.26, 0.39, 0.31]}
  - {mesh: wall_d.obj, position: [2.3, 0, 0], rotation_deg: [0, 270, 0], texture: ../../rooms/textures/stripes.png, color: [0.3, 0.44, 0.35]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [-0.6, 0, 1.74], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [-1.1, 0, -1.76], collide: false}

  # the chimney breast, its fire opening, mantel and hearth
  - {mesh: ../../rooms/meshes/box.obj, position: [2.07, 0, 0], scale: [0.46, 2.6, 1.4], color: [0.9, 0.87, 0.8]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.83, 0.06, 0], rotation_deg: [0, 270, 0], scale: [0.7, 0.65, 1], collide: false, color: [0.08, 0.07, 0.07]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.78, 1.1, 0], scale: [0.14, 0.06, 1.5], texture: ../../rooms/textures/planks.png, color: [0.4, 0.27, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.6, 0, 0], scale: [0.5, 0.06, 1.5], texture: ../../rooms/textures/tiles.png, color: [0.35, 0.35, 0.38]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.83, 1.45, 0], rotation_deg: [0, 270, 0], scale: [0.8, 0.6, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.8, 0.65, 0.3]}

  # the alcoves: a bookcase north of the chimney, a record cabinet and a plant south of it
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [2.14, 0, -1.22], rotation_deg: [0, 270, 0], color: [0.45, 0.3, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.08, 0, 1.1], scale: [0.42, 0.62, 0.9], texture: ../../rooms/textures/planks.png, color: [0.5, 0.33, 0.22]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.05, 0.62, 1.0], scale: [0.32, 0.02, 0.32], collide: false, color: [0.05, 0.05, 0.05]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [2.05, 0, 1.58]}

  # the west wall of books
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [-2.16, 0, -1.05], rotation_deg: [0, 90, 0], color: [0.45, 0.3, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [-2.16, 0, 0.0], rotation_deg: [0, 90, 0], color: [0.45, 0.3, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [-2.16, 0, 1.05], rotation_deg: [0, 90, 0], color: [0.45, 0.3, 0.2]}

  # two armchairs facing the fire, a round low table behind them, a floor lamp
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [0.75, 0, -1.08], rotation_deg: [0, 60, 0], color: [0.6, 0.38, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [0.8, 0, 1.12], rotation_deg: [0, 120, 0], color: [0.5, 0.5, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.2, 0, 0.05], scale: [0.5, 0.45, 0.5], texture: ../../rooms/textures/planks.png, color: [0.4, 0.27, 0.18]}
  - {mesh: ../../../../scenes/bedroom/meshes/floor_lamp.obj, align: floor_centre, position: [0.0, 0, -1.5], color: [0.85, 0.75, 0.45]}

  # the daybed under the window and its bolster, a footstool turned 25°
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 0, 1.36], scale: [1.7, 0.42, 0.8], color: [0.35, 0.3, 0.45]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.62, 0.42, 1.36], rotation_deg: [0, 0, 90], scale: [0.22, 0.7, 0.22], collide: false, color: [0.85, 0.7, 0.35]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 0, 0.25], rotation_deg: [0, 25, 0], scale: [0.45, 0.36, 0.36], texture: ../../rooms/textures/carpet.png, color: [0.85, 0.7, 0.35]}

  # lamps and pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.3, 2.45, 0.0], scale: [0.45, 0.15, 0.45], collide: false, color: [0.95, 0.85, 0.6]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.6, 1.3, -1.79], scale: [0.6, 0.75, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.85, 0.7, 0.3]}
