# gallery_miniworld: a small art gallery of 7.2 x 5.6 m, ceiling 3.4 m, written by hand (sealed test
# room: experiments/generalisation/rooms-third/README.md). Unlike the generator's rooms: an L-shaped
# partition in museum red and a straight one in slate blue stand free and carry framed portraits on
# both faces; a glass vitrine on a wooden base stands 0.7 m from the L; three plinths (one turned
# 20°, one 30°) carry a stone sphere, a key sculpture and a glass bottle; a rope barrier on brass
# stanchions keeps visitors off the large painting on the north wall, with a bench 0.47 m in front
# of it, another bench turned 15° near the entrance and a third before a portrait; a low platform
# with a large sphere, a tall glass cabinet, an information counter under the sign, a steel exit
# door. The portraits, floor, walls, ceiling, sign, door, sphere, keys, key card and
# bottle come from the installed Python package miniworld (package: paths, docs/scenes.md; pip
# install miniworld); nothing of it is copied here.
# x: -3.6 (west) .. 3.6 (east), z: -2.8 (north) .. 2.8 (south).
name: gallery_miniworld
category: other
floor_height: 0.0
start: [0.2, -0.6]
bounds: [-3.6, -2.8, 3.6, 2.8]
light: {direction: [-0.3, -1.0, 0.25], ambient: 0.46}
cull_back_faces: false
objects:
  # shell: honey wood floor, white plaster walls, a ceiling of white tiles with track lights
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/wood_1.png", color: [0.95, 0.9, 0.85]}
  - {mesh: floor.obj, position: [0, 3.4, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/ceiling_tiles_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, -2.8], texture: "package:miniworld/textures/drywall_1.png", color: [0.98, 0.97, 0.94]}
  - {mesh: wall_w.obj, position: [0, 0, 2.8], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/drywall_1.png", color: [0.98, 0.97, 0.94]}
  - {mesh: wall_d.obj, position: [-3.6, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/drywall_1.png", color: [0.98, 0.97, 0.94]}
  - {mesh: wall_d.obj, position: [3.6, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/drywall_1.png", color: [0.98, 0.97, 0.94]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 3.33, 0], scale: [0.06, 0.05, 4.6], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.6, 3.33, 0], scale: [0.06, 0.05, 4.6], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.8, 3.15, -1.5], rotation_deg: [30, 0, 0], scale: [0.1, 0.18, 0.1], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.8, 3.15, 1.4], rotation_deg: [-30, 0, 0], scale: [0.1, 0.18, 0.1], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.6, 3.15, -1.8], rotation_deg: [30, 0, 0], scale: [0.1, 0.18, 0.1], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.6, 3.15, 0.8], rotation_deg: [-30, 0, 0], scale: [0.1, 0.18, 0.1], collide: false, color: [0.15, 0.15, 0.16]}

  # the steel exit door in the south wall; the information counter and its stool under the sign
  - {mesh: "package:miniworld/meshes/doom_door.obj", scale: [1, 2.1, 1.0], align: floor_centre, position: [2.0, 0, 2.75], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.9, 0, 1.3], scale: [0.6, 1.02, 1.4], texture: "package:miniworld/textures/wood_1.png", color: [0.55, 0.42, 0.32]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.88, 1.02, 1.3], scale: [0.7, 0.04, 1.5], color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [3.35, 0, 1.1], scale: [0.34, 0.65, 0.34], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.59, 1.6, 1.3], rotation_deg: [0, 270, 0], scale: [1.2, 0.6, 1], collide: false, texture: "package:miniworld/textures/logo_mila_1.png"}
  - {mesh: "package:miniworld/meshes/keycard.obj", scale: [0.05, 0.05, 0.05], align: floor_centre, position: [2.75, 1.06, 1.0], rotation_deg: [0, 0, 90], texture: "package:miniworld/meshes/keycard.png", collide: false}

  # the L-shaped partition in museum red and the straight one in slate blue, standing free
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.0, 0, -0.25], scale: [0.15, 2.6, 2.3], texture: "package:miniworld/textures/drywall_1.png", color: [0.55, 0.15, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.775, 0, 0.825], scale: [1.4, 2.6, 0.15], texture: "package:miniworld/textures/drywall_1.png", color: [0.55, 0.15, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.65, 0, -0.5], scale: [1.5, 2.6, 0.15], texture: "package:miniworld/textures/drywall_1.png", color: [0.3, 0.38, 0.5]}

  # the glass vitrine on a wooden base, 0.7 m from the L, with a key and a key card inside
  - {mesh: ../../rooms/meshes/box.obj, position: [0.38, 0, 0.6], scale: [1.2, 0.8, 0.6], texture: "package:miniworld/textures/wood_1.png", color: [0.45, 0.32, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.38, 0.8, 0.6], scale: [1.16, 0.35, 0.56], color: [0.8, 0.9, 0.95]}
  - {mesh: "package:miniworld/meshes/key_red.obj", scale: [0.03, 0.03, 0.03], align: floor_centre, position: [0.1, 0.81, 0.6], rotation_deg: [90, 70, 0], collide: false, color: [0.8, 0.15, 0.1]}
  - {mesh: "package:miniworld/meshes/keycard.obj", scale: [0.06, 0.06, 0.06], align: floor_centre, position: [0.65, 0.81, 0.55], rotation_deg: [0, 20, 90], texture: "package:miniworld/meshes/keycard.png", collide: false}

  # three plinths: a stone sphere (turned 20°), a key sculpture, a glass bottle (turned 30°)
  - {mesh: ../../rooms/meshes/box.obj, position: [0.2, 0, -1.6], rotation_deg: [0, 20, 0], scale: [0.5, 1.0, 0.5], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: "package:miniworld/meshes/ball_grey.obj", scale: [0.1, 0.1, 0.1], align: floor_centre, position: [0.2, 1.0, -1.6], collide: false, color: [0.5, 0.5, 0.53]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.3, 0, -0.35], scale: [0.5, 0.9, 0.5], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: "package:miniworld/meshes/key_purple.obj", scale: [0.08, 0.08, 0.08], align: floor_centre, position: [-2.3, 0.9, -0.35], rotation_deg: [-90, 30, 0], collide: false, color: [0.5, 0.25, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0, 1.55], rotation_deg: [0, 30, 0], scale: [0.45, 1.05, 0.45], texture: "package:miniworld/textures/drywall_1.png"}
  - {mesh: "package:miniworld/meshes/potion.obj", scale: [0.12, 0.12, 0.12], align: floor_centre, position: [1.3, 1.05, 1.55], texture: "package:miniworld/meshes/potion.png", collide: false}

  # the rope barrier on brass stanchions before the large painting, a bench in front of it, a bench turned 15°
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.0, 0, -2.2], scale: [0.06, 0.95, 0.06], color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.2, 0, -2.2], scale: [0.06, 0.95, 0.06], color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [3.4, 0, -2.2], scale: [0.06, 0.95, 0.06], color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.0, 0, -2.2], scale: [0.3, 0.03, 0.3], collide: false, color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.2, 0, -2.2], scale: [0.3, 0.03, 0.3], collide: false, color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [3.4, 0, -2.2], scale: [0.3, 0.03, 0.3], collide: false, color: [0.78, 0.62, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.6, 0.8, -2.2], scale: [1.2, 0.04, 0.04], color: [0.6, 0.08, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.8, 0.8, -2.2], scale: [1.2, 0.04, 0.04], color: [0.6, 0.08, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.0, 0.8, -2.5], scale: [0.04, 0.04, 0.6], color: [0.6, 0.08, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.0, 0, -1.5], scale: [1.4, 0.45, 0.42], texture: "package:miniworld/textures/wood_1.png", color: [0.45, 0.32, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.2, 0, 1.9], rotation_deg: [0, 15, 0], scale: [1.6, 0.45, 0.45], texture: "package:miniworld/textures/wood_1.png", color: [0.45, 0.32, 0.24]}

  # the south-west corner: a low platform with a large purple sphere; a bench before the north-west portrait; a tall glass cabinet
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.75, 0, 1.95], scale: [1.1, 0.3, 1.1], texture: "package:miniworld/textures/concrete_tiles_1.png"}
  - {mesh: "package:miniworld/meshes/ball_purple.obj", scale: [0.27, 0.27, 0.27], align: floor_centre, position: [-2.75, 0.3, 1.95], collide: false, color: [0.45, 0.2, 0.55]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.2, 0, -1.85], scale: [1.3, 0.45, 0.42], texture: "package:miniworld/textures/wood_1.png", color: [0.45, 0.32, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.3, 0, -2.5], scale: [0.7, 1.8, 0.5], color: [0.8, 0.9, 0.95]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.3, 0, -2.5], scale: [0.72, 0.4, 0.52], texture: "package:miniworld/textures/wood_1.png", color: [0.45, 0.32, 0.24]}
  - {mesh: "package:miniworld/meshes/ball_yellow.obj", scale: [0.05, 0.05, 0.05], align: floor_centre, position: [-0.3, 0.9, -2.5], collide: false, color: [0.92, 0.74, 0.22]}
  - {mesh: "package:miniworld/meshes/potion.obj", scale: [0.1, 0.1, 0.1], align: floor_centre, position: [-0.35, 1.3, -2.45], texture: "package:miniworld/meshes/potion.png", collide: false}

  # framed portraits on the partitions (both faces) and the walls
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.92, 1.13, -0.75], rotation_deg: [0, 90, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.915, 1.2, -0.75], rotation_deg: [0, 90, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/konstantin_makovsky1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.92, 1.18, 0.35], rotation_deg: [0, 90, 0], scale: [0.74, 0.74, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.915, 1.25, 0.35], rotation_deg: [0, 90, 0], scale: [0.6, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/francesco_hayez1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.08, 1.13, -0.5], rotation_deg: [0, 270, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.085, 1.2, -0.5], rotation_deg: [0, 270, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/antonello_messina1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.8, 1.13, 0.905], rotation_deg: [0, 0, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.8, 1.2, 0.91], rotation_deg: [0, 0, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/adelaide_hanscom1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.8, 1.18, 0.745], rotation_deg: [0, 180, 0], scale: [0.74, 0.74, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.8, 1.25, 0.74], rotation_deg: [0, 180, 0], scale: [0.6, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/cristobal_rojas1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.65, 1.13, -0.42], rotation_deg: [0, 0, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.65, 1.2, -0.415], rotation_deg: [0, 0, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/parmigianino1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.65, 1.23, -0.58], rotation_deg: [0, 180, 0], scale: [0.74, 0.74, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.65, 1.3, -0.585], rotation_deg: [0, 180, 0], scale: [0.6, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/alexandre_cabanel1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.595, 1.08, -1.5], rotation_deg: [0, 90, 0], scale: [0.94, 0.94, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.59, 1.15, -1.5], rotation_deg: [0, 90, 0], scale: [0.8, 0.8, 1], collide: false, texture: "package:miniworld/textures/portraits/john_william_godward1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.595, 1.13, 1.7], rotation_deg: [0, 90, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.59, 1.2, 1.7], rotation_deg: [0, 90, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/domenikos_theotokopoulos1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.5, 1.13, 2.795], rotation_deg: [0, 180, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.5, 1.2, 2.79], rotation_deg: [0, 180, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/robert_lefevre1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.4, 1.18, 2.795], rotation_deg: [0, 180, 0], scale: [0.74, 0.74, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.4, 1.25, 2.79], rotation_deg: [0, 180, 0], scale: [0.6, 0.6, 1], collide: false, texture: "package:miniworld/textures/portraits/sichel_nathanael1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.2, 0.88, -2.795], rotation_deg: [0, 0, 0], scale: [1.44, 1.44, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.2, 0.95, -2.79], rotation_deg: [0, 0, 0], scale: [1.3, 1.3, 1], collide: false, texture: "package:miniworld/textures/portraits/paolo_veronese1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2, 1.08, -2.795], rotation_deg: [0, 0, 0], scale: [0.94, 0.94, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2, 1.15, -2.79], rotation_deg: [0, 0, 0], scale: [0.8, 0.8, 1], collide: false, texture: "package:miniworld/textures/portraits/benoist_marie-guillemine1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.595, 1.13, -1.6], rotation_deg: [0, 270, 0], scale: [0.84, 0.84, 1], collide: false, color: [0.72, 0.56, 0.25]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.59, 1.2, -1.6], rotation_deg: [0, 270, 0], scale: [0.7, 0.7, 1], collide: false, texture: "package:miniworld/textures/portraits/carl_fredric_breda1.png"}
