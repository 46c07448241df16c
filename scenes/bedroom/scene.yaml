# bedroom_01: bedroom of 5.2 x 4.6 m, ceiling 2.555 m; written by `hernav gen-scenes` (seed 3, room 1).
# Regenerate it rather than edit it; the format is docs/scenes.md.
name: bedroom_01  # scene name
category: bedroom  # room category
floor_height: 0.0  # height of the floor (y) in metres
start: [0.63, 0.76]  # agent start position [x, z]; the grid is laid out from it
bounds: [-2.6, -2.3, 2.6, 2.3]  # navigable area [min_x, min_z, max_x, max_z]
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
  - mesh: meshes/window.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.54, 0.0, 1.149]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/bed.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.575, 0.0, -0.681]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/nightstand.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.368, 0.0, -1.406]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/table_lamp.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.368, 0.0, -1.406]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/rug.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.277, 0.0, -0.681]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.174, 0.0, 2.282]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wardrobe.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.283, 0.0, -1.487]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/desk.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.515, 0.0, -1.99]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/chair.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.47, 0.0, -1.597]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/dresser.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.36, 0.0, 1.016]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/mirror.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.585, 0.0, 1.016]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/plant.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [2.42, 0.0, 2.088]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/laundry_basket.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-2.405, 0.0, -2.065]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.782, 0.0, -2.282]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/shelf.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.605, 0.0, 2.19]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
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
