# bathroom_01: bathroom of 3.6 x 3.2 m, ceiling 2.585 m; written by `hernav gen-scenes` (seed 3, room 1).
# Regenerate it rather than edit it; the format is docs/scenes.md.
name: bathroom_01  # scene name
category: bathroom  # room category
floor_height: 0.0  # height of the floor (y) in metres
start: [-0.03, 0.36]  # agent start position [x, z]; the grid is laid out from it
bounds: [-1.8, -1.6, 1.8, 1.6]  # navigable area [min_x, min_z, max_x, max_z]
cull_back_faces: true  # skip triangles seen from behind (faster; only for closed meshes wound outwards, as the generator writes)
light:
  direction: [-0.0, -1.0, 0.44]  # direction the light travels [x, y, z]
  ambient: 0.41  # ambient share of the light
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
    position: [-0.087, 0.0, -1.558]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/bathtub.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.4, 0.0, -0.82]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/bath_mat.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.72, 0.0, -0.81]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/toilet.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.455, 0.0, -0.17]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/vanity.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.543, 0.0, 0.927]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/mirror.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.785, 0.0, 0.927]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/towel_rack.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.016, 0.0, 1.545]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/wall_cabinet.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.7, 0.0, 0.641]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/laundry_basket.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.585, 0.0, 1.405]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [0.804, 0.0, -1.583]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 0.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/shelf_1.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.69, 0.0, 0.019]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 270.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: true  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/painting_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [1.197, 0.0, 1.583]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 180.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
    scale: [1.0, 1.0, 1.0]  # scale [x, y, z]
    render: true  # drawn by the camera
    collide: false  # an obstacle for the agent
    color: []  # optional [r, g, b] in 0..1 replacing the mesh's diffuse colour
    texture: ""  # optional image replacing the mesh's diffuse texture
  - mesh: meshes/shelf_2.obj  # mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)
    position: [-1.69, 0.0, -0.578]  # translation [x, y, z] in metres
    rotation_deg: [0.0, 90.0, 0.0]  # Euler angles [x, y, z] in degrees, applied x then y then z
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
