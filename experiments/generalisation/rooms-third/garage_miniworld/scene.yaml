# garage_miniworld: a house's garage and workshop of 5.6 x 6.6 m, ceiling 2.7 m, written by hand
# (sealed test room: experiments/generalisation/rooms-third/README.md). Unlike the generator's
# rooms: a blue car of boxes and cylinders stands parked nose-in, off centre, behind a red up-and-
# over door, leaving 0.73 m to a chest freezer, a wheelie bin and a steel side door on the east
# wall; a workbench with a pegboard of tools, a model house, keys and a key card on the west wall,
# a red tool chest and a bicycle leaning beside it; a workmate turned 15° and a lawnmower turned
# 25° stand free; steel shelving with crates, paint tins and balls on the north wall; a garden
# cupboard, a stack of tyres, a football on the floor.
# The walls, floor, doors, pegboard, key, key card, balls and model house come from the installed
# Python package miniworld (package: paths, docs/scenes.md; pip install miniworld); nothing of it is
# copied here.
# x: -2.8 (west) .. 2.8 (east), z: -3.3 (north) .. 3.3 (south).
name: garage_miniworld
category: other
floor_height: 0.0
start: [-1.0, -0.5]
bounds: [-2.8, -3.3, 2.8, 3.3]
light: {direction: [0.25, -1.0, -0.3], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: asphalt floor, concrete panel walls, a brick west wall, a plasterboard ceiling with tube lights
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/asphalt_1.png", color: [0.85, 0.85, 0.85]}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/drywall_1.png", color: [0.9, 0.9, 0.86]}
  - {mesh: wall_w.obj, position: [0, 0, -3.3], texture: "package:miniworld/textures/concrete_tiles_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, 3.3], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/concrete_tiles_1.png", color: [0.92, 0.9, 0.86]}
  - {mesh: wall_d.obj, position: [-2.8, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/brick_wall_1.png"}
  - {mesh: wall_d.obj, position: [2.8, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/concrete_tiles_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 2.64, -1.0], scale: [0.12, 0.05, 1.5], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.9, 2.64, 1.5], scale: [0.12, 0.05, 1.5], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.9, 2.64, -1.0], scale: [0.12, 0.05, 1.2], collide: false, color: [1.0, 1.0, 0.97]}

  # the red up-and-over door in the south wall and its frame; the steel side door in the east wall
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.5, 0, 3.29], rotation_deg: [0, 180, 0], scale: [2.7, 2.25, 1], collide: false, texture: "package:miniworld/textures/door_garage_red.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 2.25, 3.25], scale: [2.9, 0.1, 0.08], collide: false, color: [0.35, 0.35, 0.37]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.79, 0, -2.2], rotation_deg: [0, 270, 0], scale: [0.9, 2.05, 1], collide: false, texture: "package:miniworld/textures/door_doom_2.png"}

  # the car, parked nose-in: body, cabin and roof, four wheels, lights, number plates
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 0.2, 0.3], scale: [1.75, 0.6, 4.2], color: [0.2, 0.32, 0.55]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 0.8, 0.55], scale: [1.55, 0.5, 2.1], color: [0.22, 0.26, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 1.3, 0.6], scale: [1.5, 0.05, 1.8], color: [0.2, 0.32, 0.55]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.4, 0.32, -1.05], rotation_deg: [0, 0, 90], scale: [0.64, 0.22, 0.64], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.4, 0.32, 1.65], rotation_deg: [0, 0, 90], scale: [0.64, 0.22, 0.64], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.18, 0.32, -1.05], rotation_deg: [0, 0, 90], scale: [0.64, 0.22, 0.64], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.18, 0.32, 1.65], rotation_deg: [0, 0, 90], scale: [0.64, 0.22, 0.64], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.15, 0.55, -1.81], rotation_deg: [0, 180, 0], scale: [0.3, 0.14, 1], collide: false, color: [0.95, 0.95, 0.85]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.15, 0.55, -1.81], rotation_deg: [0, 180, 0], scale: [0.3, 0.14, 1], collide: false, color: [0.95, 0.95, 0.85]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.5, 0.3, -1.81], rotation_deg: [0, 180, 0], scale: [0.52, 0.12, 1], collide: false, color: [0.95, 0.95, 0.95]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.15, 0.6, 2.41], scale: [0.3, 0.12, 1], collide: false, color: [0.85, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.15, 0.6, 2.41], scale: [0.3, 0.12, 1], collide: false, color: [0.85, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.5, 0.35, 2.41], scale: [0.52, 0.12, 1], collide: false, color: [0.95, 0.85, 0.2]}

  # the west wall: a workbench with a vice, a pegboard of tools, a model house, keys; a red tool chest
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.5, 0, -1.1], scale: [0.6, 0.86, 1.8], texture: "package:miniworld/textures/wood_1.png", color: [0.75, 0.7, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.48, 0.86, -1.1], scale: [0.66, 0.05, 1.85], texture: "package:miniworld/textures/wood_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.2, 0.91, -1.85], scale: [0.14, 0.12, 0.2], collide: false, color: [0.2, 0.3, 0.5]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.79, 1.05, -1.1], rotation_deg: [0, 90, 0], scale: [1.8, 0.95, 1], collide: false, texture: "package:miniworld/textures/metal_grill_1.png", color: [0.75, 0.68, 0.55]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.77, 1.3, -1.6], rotation_deg: [20, 0, 0], scale: [0.03, 0.4, 0.05], collide: false, color: [0.8, 0.15, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.77, 1.25, -1.3], scale: [0.03, 0.35, 0.04], collide: false, color: [0.95, 0.75, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.77, 1.35, -0.95], rotation_deg: [-15, 0, 0], scale: [0.03, 0.3, 0.06], collide: false, color: [0.3, 0.3, 0.32]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.75, 1.5, -0.55], rotation_deg: [0, 0, 90], scale: [0.3, 0.04, 0.3], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: "package:miniworld/meshes/building.obj", scale: [0.09, 0.09, 0.09], align: floor_centre, position: [-2.5, 0.91, -0.55], rotation_deg: [0, 80, 0], texture: "package:miniworld/meshes/building.png", collide: false}
  - {mesh: "package:miniworld/meshes/key_yellow.obj", scale: [0.025, 0.025, 0.025], align: floor_centre, position: [-2.35, 0.91, -1.25], rotation_deg: [90, 30, 0], collide: false, color: [0.9, 0.8, 0.15]}
  - {mesh: "package:miniworld/meshes/keycard.obj", scale: [0.05, 0.05, 0.05], align: floor_centre, position: [-2.3, 0.91, -1.05], rotation_deg: [0, 0, 90], texture: "package:miniworld/meshes/keycard.png", collide: false}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.55, 0, 0.25], scale: [0.46, 1.0, 0.7], color: [0.8, 0.12, 0.1]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.315, 0.2, 0.25], rotation_deg: [0, 90, 0], scale: [0.6, 0.7, 1], collide: false, texture: "package:miniworld/textures/metal_grill_2.png", color: [0.6, 0.1, 0.08]}

  # the west wall: a bicycle leaning on it (wheels, frame, saddle, handlebar); a workmate turned 15° standing free
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.58, 0.33, 1.0], rotation_deg: [0, 0, 90], scale: [0.66, 0.04, 0.66], color: [0.12, 0.12, 0.12]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.58, 0.33, 2.05], rotation_deg: [0, 0, 90], scale: [0.66, 0.04, 0.66], color: [0.12, 0.12, 0.12]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.76, 1.55], scale: [0.04, 0.04, 0.6], color: [0.1, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.33, 1.3], rotation_deg: [50.7, 0, 0], scale: [0.04, 0.71, 0.04], color: [0.1, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.33, 1.3], rotation_deg: [-9, 0, 0], scale: [0.03, 0.52, 0.03], color: [0.1, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.31, 1.15], scale: [0.03, 0.04, 0.3], color: [0.1, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.33, 2.05], rotation_deg: [-20, 0, 0], scale: [0.03, 0.5, 0.03], color: [0.1, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.6, 0.84, 1.22], scale: [0.1, 0.05, 0.22], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.55, 0.92, 1.9], scale: [0.44, 0.03, 0.03], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.3, 0.76, -2.2], rotation_deg: [0, 15, 0], scale: [0.8, 0.05, 0.32], texture: "package:miniworld/textures/wood_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.962, 0, -2.291], rotation_deg: [0, 15, 0], scale: [0.04, 0.76, 0.5], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.638, 0, -2.109], rotation_deg: [0, 15, 0], scale: [0.04, 0.76, 0.5], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.25, 0.81, -2.2], rotation_deg: [0, 40, 0], scale: [0.4, 0.18, 0.2], collide: false, color: [0.85, 0.7, 0.1]}

  # the north wall: steel shelving with storage crates, paint tins and balls
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.3, 0, -3.27], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.3, 0, -2.88], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, -3.27], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, -2.88], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, -3.27], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, -2.88], scale: [0.04, 1.8, 0.04], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0.12, -3.075], scale: [2.64, 0.03, 0.44], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0.6, -3.075], scale: [2.64, 0.03, 0.44], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 1.1, -3.075], scale: [2.64, 0.03, 0.44], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 1.6, -3.075], scale: [2.64, 0.03, 0.44], color: [0.55, 0.57, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.85, 0.15, -3.08], scale: [0.55, 0.32, 0.38], color: [0.2, 0.45, 0.75]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.25, 0.15, -3.08], rotation_deg: [0, 8, 0], scale: [0.45, 0.3, 0.36], color: [0.92, 0.9, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.65, 0.15, -3.08], scale: [0.55, 0.32, 0.38], color: [0.2, 0.45, 0.75]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.0, 0.63, -3.05], scale: [0.22, 0.25, 0.22], color: [0.85, 0.85, 0.87]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.7, 0.63, -3.05], scale: [0.22, 0.25, 0.22], color: [0.85, 0.85, 0.87]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.4, 0.63, -3.1], scale: [0.18, 0.2, 0.18], color: [0.3, 0.6, 0.35]}
  - {mesh: "package:miniworld/meshes/ball_green.obj", scale: [0.08, 0.08, 0.08], align: floor_centre, position: [0.4, 0.63, -3.05], color: [0.2, 0.65, 0.25]}
  - {mesh: "package:miniworld/meshes/ball_yellow.obj", scale: [0.05, 0.05, 0.05], align: floor_centre, position: [0.75, 0.63, -3.1], color: [0.9, 0.85, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.7, 1.13, -3.08], scale: [0.9, 0.25, 0.35], color: [0.3, 0.3, 0.32]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.65, 1.13, -3.08], scale: [0.6, 0.35, 0.38], color: [0.92, 0.9, 0.85]}

  # the east wall: a chest freezer, a wheelie bin, a tall garden cupboard
  - {mesh: ../../rooms/meshes/box.obj, position: [2.46, 0, 0.0], scale: [0.66, 0.86, 1.25], color: [0.94, 0.94, 0.95]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.45, 0.86, 0.0], scale: [0.7, 0.04, 1.29], color: [0.85, 0.86, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.43, 0, -1.2], scale: [0.7, 1.05, 0.58], color: [0.15, 0.4, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.43, 1.05, -1.2], rotation_deg: [0, 0, -4], scale: [0.74, 0.05, 0.62], collide: false, color: [0.12, 0.33, 0.16]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.5, 0, 2.55], scale: [0.6, 1.9, 1.0], texture: "package:miniworld/textures/wood_1.png", color: [0.55, 0.7, 0.55]}

  # standing free: a lawnmower turned 25° (deck, engine, handle), a stack of tyres, a football
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.35, 0.06, 1.55], rotation_deg: [0, 25, 0], scale: [0.5, 0.26, 0.6], color: [0.85, 0.3, 0.1]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.35, 0.32, 1.52], scale: [0.25, 0.2, 0.25], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.04, 0.3, 1.74], rotation_deg: [40, 25, 0], scale: [0.03, 0.8, 0.03], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.4, 0.3, 1.9], rotation_deg: [40, 25, 0], scale: [0.03, 0.8, 0.03], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1, 0.9, 2.3], rotation_deg: [0, 25, 0], scale: [0.45, 0.03, 0.03], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.35, 0, 2.75], scale: [0.65, 0.21, 0.65], color: [0.12, 0.12, 0.12]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.33, 0.21, 2.76], scale: [0.65, 0.21, 0.65], color: [0.14, 0.14, 0.14]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.36, 0.42, 2.74], scale: [0.65, 0.21, 0.65], color: [0.12, 0.12, 0.12]}
  - {mesh: "package:miniworld/meshes/ball_red.obj", scale: [0.085, 0.085, 0.085], align: floor_centre, position: [1.2, 0, -2.3], color: [0.9, 0.15, 0.1]}
