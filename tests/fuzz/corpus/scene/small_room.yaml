# A 2.4 m x 2.4 m test room: four coloured walls, a textured floor and one crate.
name: small_room
category: other
floor_height: 0.0
start: [-0.72, -0.72]
bounds: [-1.2, -1.2, 1.2, 1.2]
objects:
  - mesh: room.obj
