# scene.yaml without `units` and `align`, as a hernav without them read it (before.png): the
# cabinet 100x too large and 4 m off, the lamp 100x too large and black.
name: import_example
category: other
floor_height: 0.0
start: [-0.72, -0.72]
bounds: [-1.2, -1.2, 1.2, 1.2]
objects:
  - mesh: room.obj
  - mesh: cabinet.fbx
    position: [0.3, 0.0, 0.75]
  - mesh: lamp.obj
    position: [0.3, 0.8, 0.75]
    collide: false
