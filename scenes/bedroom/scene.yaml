# bedroom_01: bedroom of 5.2 x 4.6 m, ceiling 2.555 m; written by `hernav gen-scenes` (seed 3, room 1).
# Regenerate it rather than edit it; the format is docs/scenes.md.
name: bedroom_01  # scene name
category: bedroom  # room category
floor_height: 0.0  # height of the floor (y) in metres
start: [-0.88, 0.27]  # agent start position [x, z]; the grid is laid out from it
bounds: [-2.6, -2.3, 2.6, 2.3]  # navigable area [min_x, min_z, max_x, max_z]
cull_back_faces: true  # skip triangles seen from behind (faster; only for closed meshes wound outwards, as the generator writes)
light:
  direction: [-0.42, -1.0, -0.03]  # direction the light travels [x, y, z]
  ambient: 0.33  # ambient share of the light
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
    position: [-0.851, 0.0, 2.258]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/window_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.07, 0.0, -2.24]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/window_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.54, 0.0, 0.183]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/bed.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.545, 0.0, -0.101]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/nightstand.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.38, 0.0, -1.186]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/table_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.38, 0.0, -1.186]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/nightstand.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.38, 0.0, 0.984]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/table_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.38, 0.0, 0.984]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/rug.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.238, 0.0, -0.101]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.583, 0.0, -0.101]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wardrobe.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.295, 0.0, -1.412]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/desk.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.429, 0.0, -2.0]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/chair.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-0.394, 0.0, -1.622]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/dresser.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.355, 0.0, 1.531]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/mirror.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.585, 0.0, 1.531]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/floor_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.355, 0.0, -2.015]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.831, 0.0, -2.282]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_3.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.583, 0.0, 1.085]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_4.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.669, 0.0, 2.282]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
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
