# office_miniworld: an open-plan office of 6.8 x 5.4 m, ceiling 3.0 m, written by hand (sealed test
# room: experiments/generalisation/rooms/README.md). Unlike the generator's rooms: a block of four
# desks with office chairs, a meeting table with four more chairs, filing cabinets, cardboard
# boxes, a steel drum, a couch corner, a brick wall and a concrete floor. The desks, chairs, drum,
# their textures and every wall, floor and picture texture come from the installed Python package
# miniworld (package: paths, docs/scenes.md; pip install miniworld); nothing of it is copied here.
# x: -3.4 (west) .. 3.4 (east), z: -2.7 (north) .. 2.7 (south).
name: office_miniworld
category: other
floor_height: 0.0
start: [0.8, 1.9]
bounds: [-3.4, -2.7, 3.4, 2.7]
light: {direction: [0.3, -1.0, -0.25], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: concrete tiles, drywall, a brick west wall, a tiled ceiling
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/concrete_tiles_1.png"}
  - {mesh: floor.obj, position: [0, 3.0, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/ceiling_tile_noborder_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, -2.7], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, 2.7], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: wall_d.obj, position: [-3.4, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/brick_wall_1.png"}
  - {mesh: wall_d.obj, position: [3.4, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: ../meshes/plane.obj, position: [1.8, 0, 2.69], rotation_deg: [0, 180, 0], scale: [1.0, 2.1, 1], collide: false, texture: "package:miniworld/textures/door_steel_grey.png"}

  # the desk block: two rows of two desks back to back, a chair at each (miniworld's chair faces -z)
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.8, 1.2, 2.0], align: floor_centre, position: [-1.6, 0, -0.63], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.8, 1.2, 2.0], align: floor_centre, position: [-0.4, 0, -0.63], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.8, 1.2, 2.0], align: floor_centre, position: [-1.6, 0, 0.03], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.8, 1.2, 2.0], align: floor_centre, position: [-0.4, 0, 0.03], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [-1.6, 0, -1.4], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [-0.4, 0, -1.4], rotation_deg: [0, 200, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [-1.6, 0, 0.8], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [-0.4, 0, 0.8], rotation_deg: [0, 340, 0], texture: "package:miniworld/meshes/office_chair.png"}

  # the meeting table and its chairs, a whiteboard beside it
  - {mesh: ../meshes/box.obj, position: [2.0, 0.7, 0.9], scale: [2.0, 0.05, 1.0], texture: "package:miniworld/textures/wood_1.png"}
  - {mesh: ../meshes/box.obj, position: [2.0, 0, 0.9], scale: [1.6, 0.7, 0.08], color: [0.2, 0.2, 0.22]}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [1.5, 0, 0.05], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [2.5, 0, 0.05], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [1.5, 0, 1.75], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [2.5, 0, 1.75], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: ../meshes/plane.obj, position: [3.39, 0.95, 0.9], rotation_deg: [0, 270, 0], scale: [1.7, 1.05, 1], collide: false, color: [0.3, 0.3, 0.32]}
  - {mesh: ../meshes/plane.obj, position: [3.38, 1.0, 0.9], rotation_deg: [0, 270, 0], scale: [1.6, 0.95, 1], collide: false, texture: "package:miniworld/textures/white_1.png"}

  # along the north wall: filing cabinets, cardboard boxes; a steel drum in the corner
  - {mesh: ../meshes/box.obj, position: [0.6, 0, -2.4], scale: [0.5, 1.3, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../meshes/box.obj, position: [1.12, 0, -2.4], scale: [0.5, 1.3, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../meshes/box.obj, position: [1.64, 0, -2.4], scale: [0.5, 1.3, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../meshes/box.obj, position: [2.5, 0, -2.45], scale: [0.55, 0.45, 0.45], texture: "package:miniworld/textures/cardboard_1.png"}
  - {mesh: ../meshes/box.obj, position: [3.05, 0, -2.4], scale: [0.5, 0.4, 0.5], rotation_deg: [0, 12, 0], texture: "package:miniworld/textures/cardboard_2.png"}
  - {mesh: ../meshes/box.obj, position: [3.05, 0.4, -2.4], scale: [0.4, 0.35, 0.4], rotation_deg: [0, -8, 0], texture: "package:miniworld/textures/cardboard_4.png"}
  - {mesh: "package:miniworld/meshes/barrel.obj", align: floor_centre, position: [-3.0, 0, -2.3], texture: "package:miniworld/meshes/barrel.png"}

  # the couch corner (south-west): couch and seat cushions, a round low table
  - {mesh: ../meshes/box.obj, position: [-2.2, 0, 2.2], scale: [1.8, 0.42, 0.8], color: [0.3, 0.31, 0.34]}
  - {mesh: ../meshes/box.obj, position: [-2.2, 0, 2.6], scale: [1.8, 0.85, 0.2], color: [0.27, 0.28, 0.31]}
  - {mesh: ../meshes/box.obj, position: [-2.2, 0.42, 2.1], scale: [1.7, 0.08, 0.6], texture: "package:miniworld/textures/cardboard_3.png", color: [0.55, 0.6, 0.7]}
  - {mesh: ../meshes/cylinder.obj, position: [-2.2, 0, 1.3], scale: [0.7, 0.42, 0.7], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [-0.9, 0, 2.4]}

  # portraits and ceiling panels
  - {mesh: ../meshes/plane.obj, position: [-1.2, 1.3, -2.69], scale: [0.5, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/francisco_goya_lucientes1.png"}
  - {mesh: ../meshes/plane.obj, position: [-2.2, 1.3, -2.69], scale: [0.5, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/hans_holbein1.png"}
  - {mesh: ../meshes/plane.obj, position: [-2.2, 1.4, 2.69], rotation_deg: [0, 180, 0], scale: [0.6, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/velazquez_diego1.png"}
  - {mesh: ../meshes/plane.obj, position: [3.39, 1.3, -1.3], rotation_deg: [0, 270, 0], scale: [0.5, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/byron1.png"}
  - {mesh: ../meshes/box.obj, position: [-1.0, 2.94, -0.3], scale: [1.4, 0.04, 0.35], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../meshes/box.obj, position: [2.0, 2.94, 0.9], scale: [1.4, 0.04, 0.35], collide: false, color: [1.0, 1.0, 0.97]}
