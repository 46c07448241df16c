# kitchen_01: kitchen of 5.6 x 5.2 m, ceiling 2.515 m; written by `hernav gen-scenes` (seed 3, room 1).
# Regenerate it rather than edit it; the format is docs/scenes.md.
name: kitchen_01  # scene name
category: kitchen  # room category
floor_height: 0.0  # height of the floor (y) in metres
start: [-1.69, 0.82]  # agent start position [x, z]; the grid is laid out from it
bounds: [-2.8, -2.6, 2.8, 2.6]  # navigable area [min_x, min_z, max_x, max_z]
cull_back_faces: true  # skip triangles seen from behind (faster; only for closed meshes wound outwards, as the generator writes)
light:
  direction: [-0.2, -1.0, -0.23]  # direction the light travels [x, y, z]
  ambient: 0.32  # ambient share of the light
objects:  # meshes that make up the room
  - mesh: meshes/floor.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/ceiling.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wall_0.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wall_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wall_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wall_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/door.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.617, 0.0, -2.558]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/counter_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.565, 0.0, 2.28]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/stove.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.09, 0.0, 2.275]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/counter_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.452, 0.0, 2.28]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/sink_unit.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.11, 0.0, 2.28]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/counter_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.817, 0.0, 2.28]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/fridge.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.45, 0.0, 2.24]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/upper_cabinet_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.565, 0.0, 2.41]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/range_hood.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.09, 0.0, 2.34]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/upper_cabinet_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.11, 0.0, 2.41]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/counter_4.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.48, 0.0, 0.358]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/counter_5.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.48, 0.0, 0.965]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/dishwasher.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.475, 0.0, 1.65]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/window_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.74, 0.0, -0.207]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/window_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.253, 0.0, -2.54]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/island.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.52, 0.0, -0.701]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/stool.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.145, 0.0, -0.369]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/stool.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.145, 0.0, -1.032]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/dining_table.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.699, 0.0, -0.601]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/chair.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.159, 0.0, -0.601]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/chair.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.239, 0.0, -0.601]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/trash_bin.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.63, 0.0, -2.41]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/plant.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.551, 0.0, -2.39]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/shelf.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.341, 0.0, -2.49]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.782, 0.0, -0.473]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.459, 0.0, 2.583]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.782, 0.0, -1.552]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/ceiling_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.0, 0.0, 0.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
