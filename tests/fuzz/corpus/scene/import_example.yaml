# docs/scenes.md's import walk-through: the 2.4 m test room with a cabinet from an FBX file in
# centimetres whose model sits 4 m from its origin, and a lamp whose material only glows.
name: import_example
category: other
floor_height: 0.0
start: [-0.72, -0.72]
bounds: [-1.2, -1.2, 1.2, 1.2]
objects:
  - mesh: room.obj
  - mesh: cabinet.fbx        # the file says centimetres (FBX's unit); units: file honours it
    align: floor_centre      # its bounding box's bottom centre goes to `position`
    position: [0.3, 0.0, 0.75]
  - mesh: lamp.obj           # OBJ says nothing of its unit: name it
    units: cm
    align: floor_centre
    position: [0.3, 0.8, 0.75]
    collide: false
