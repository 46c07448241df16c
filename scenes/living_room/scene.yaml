# living_room_01: living room of 6.4 x 5.6 m, ceiling 2.735 m; written by `hernav gen-scenes` (seed 2, room 1).
# Regenerate it rather than edit it; the format is docs/scenes.md.
name: living_room_01  # scene name
category: living_room  # room category
floor_height: 0.0  # height of the floor (y) in metres
start: [-1.12, -0.72]  # agent start position [x, z]; the grid is laid out from it
bounds: [-3.2, -2.8, 3.2, 2.8]  # navigable area [min_x, min_z, max_x, max_z]
cull_back_faces: true  # skip triangles seen from behind (faster; only for closed meshes wound outwards, as the generator writes)
light:
  direction: [-0.39, -1.0, -0.06]  # direction the light travels [x, y, z]
  ambient: 0.39  # ambient share of the light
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
    position: [2.51, 0.0, 2.758]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/window.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-3.14, 0.0, 0.731]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/sofa.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.207, 0.0, 2.318]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/coffee_table.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.207, 0.0, 1.172]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/rug.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.207, 0.0, 1.272]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/side_table.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.535, 0.0, 2.535]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/table_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.535, 0.0, 2.535]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/side_table.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.12, 0.0, 2.535]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/tv_stand.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.209, 0.0, -2.57]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/tv.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.209, 0.0, -2.58]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/armchair.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.728, 0.0, -1.236]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/bookshelf.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-3.045, 0.0, -1.026]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/sideboard.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.948, 0.0, 2.013]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/plant_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.948, 0.755, 1.878]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/floor_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.96, 0.0, -2.6]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/plant_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.974, 0.0, -2.543]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/plant_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.896, 0.0, 2.558]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.207, 0.0, 2.782]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.978, 0.0, -2.782]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/shelf.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [3.09, 0.0, -0.386]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.732, 0.0, 2.782]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_4.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-3.183, 0.0, -2.094]  # translation [x, y, z] in metres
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
