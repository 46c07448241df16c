// scene.yaml → Scene: reads the file with the typed-config reader, each mesh with assimp and
// each texture with OpenCV, and bakes the object transforms into world coordinates.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/sim/scene.hpp"
#include "hernav/sim/scene_file.hpp"

namespace hernav::sim {
namespace {

cv::Mat to_rgb(const cv::Mat& image) {
  cv::Mat rgb;
  if (image.channels() == 1)
    cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  else if (image.channels() == 4)
    cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB);
  else
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  if (rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U, rgb.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  return rgb;
}

// Textures are shared between materials that name the same file.
class TextureTable {
 public:
  explicit TextureTable(Scene& scene) : scene_(scene) {}

  int from_file(const std::filesystem::path& path, const std::string& named_by) {
    std::string why;
    if (!is_file(path, &why)) fail(named_by, ": texture not found: ", path.string(), why.empty() ? "" : " (" + why + ")");
    const std::string key = std::filesystem::weakly_canonical(path).string();
    if (auto it = by_path_.find(key); it != by_path_.end()) return it->second;
    const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (image.empty()) fail(path.string(), ": not an image OpenCV can read (named by ", named_by, ")");
    return by_path_[key] = add(to_rgb(image));
  }

  int from_embedded(const aiTexture& texture, const std::string& key, const std::string& mesh_file) {
    if (auto it = by_path_.find(key); it != by_path_.end()) return it->second;
    cv::Mat image;
    if (texture.mHeight == 0) {  // compressed (PNG, JPEG) bytes
      const cv::Mat bytes(1, static_cast<int>(texture.mWidth), CV_8U, texture.pcData);
      image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    } else {  // raw BGRA texels
      image = cv::Mat(static_cast<int>(texture.mHeight), static_cast<int>(texture.mWidth), CV_8UC4,
                      texture.pcData).clone();
    }
    if (image.empty()) fail(mesh_file, ": embedded texture ", key, " cannot be decoded");
    return by_path_[key] = add(to_rgb(image));
  }

 private:
  int add(cv::Mat image) {
    scene_.textures.push_back(std::move(image));
    return static_cast<int>(scene_.textures.size()) - 1;
  }
  Scene& scene_;
  std::map<std::string, int> by_path_;
};

// Metres per unit of a unit the scene file names (`file` is applied by assimp instead).
float metres_per_unit(MeshUnits units) {
  switch (units) {
    case MeshUnits::cm: return 0.01f;
    case MeshUnits::mm: return 0.001f;
    case MeshUnits::in: return 0.0254f;
    case MeshUnits::ft: return 0.3048f;
    default: return 1.0f;
  }
}

// The object's rotation and scale (with its unit), then the translation that puts the point
// `align` names at `position`; that point is taken from the rotated, scaled triangle meshes.
Eigen::Matrix4f object_transform(const SceneObjectFile& object, const aiScene& ai) {
  const auto rad = [](double deg) { return static_cast<float>(deg * std::numbers::pi / 180.0); };
  Eigen::Affine3f linear = Eigen::Affine3f::Identity();
  linear.rotate(Eigen::AngleAxisf(rad(object.rotation_deg[2]), Eigen::Vector3f::UnitZ()));
  linear.rotate(Eigen::AngleAxisf(rad(object.rotation_deg[1]), Eigen::Vector3f::UnitY()));
  linear.rotate(Eigen::AngleAxisf(rad(object.rotation_deg[0]), Eigen::Vector3f::UnitX()));
  linear.scale(Eigen::Vector3f(static_cast<float>(object.scale[0]), static_cast<float>(object.scale[1]),
                               static_cast<float>(object.scale[2])) *
               metres_per_unit(object.units));
  Eigen::Vector3f anchor = Eigen::Vector3f::Zero();
  if (object.align != MeshAlign::origin) {
    Eigen::AlignedBox3f box;
    for (unsigned k = 0; k < ai.mNumMeshes; ++k)
      if (ai.mMeshes[k]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
        for (unsigned v = 0; v < ai.mMeshes[k]->mNumVertices; ++v) {
          const aiVector3D& p = ai.mMeshes[k]->mVertices[v];
          box.extend(linear * Eigen::Vector3f(p.x, p.y, p.z));
        }
    if (!box.isEmpty()) {
      anchor = box.center();
      if (object.align == MeshAlign::floor_centre) anchor.y() = box.min().y();
    }
  }
  const Eigen::Vector3f position(static_cast<float>(object.position[0]), static_cast<float>(object.position[1]),
                                 static_cast<float>(object.position[2]));
  return (Eigen::Translation3f(position - anchor) * linear).matrix();
}

// The colour a material shows: its diffuse colour, or, where that is black or missing, the first
// lit one of its PBR base colour (glTF 2.0), emissive, specular and ambient colours. Materials
// with only an emissive or specular colour (the Cornell box's blocks) once rendered black.
std::optional<Eigen::Vector3f> material_color(const aiMaterial& m) {
  const auto lit = [](float r, float g, float b) { return r + g + b > 1e-6f; };
  aiColor3D diffuse;
  const bool has_diffuse = m.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS;
  if (has_diffuse && lit(diffuse.r, diffuse.g, diffuse.b)) return Eigen::Vector3f(diffuse.r, diffuse.g, diffuse.b);
  aiColor4D base;
  if (m.Get(AI_MATKEY_BASE_COLOR, base) == AI_SUCCESS && lit(base.r, base.g, base.b))
    return Eigen::Vector3f(base.r, base.g, base.b);
  for (const auto& [key, type, index] : {std::tuple{AI_MATKEY_COLOR_EMISSIVE}, std::tuple{AI_MATKEY_COLOR_SPECULAR},
                                         std::tuple{AI_MATKEY_COLOR_AMBIENT}}) {
    aiColor3D c;
    if (m.Get(key, type, index, c) == AI_SUCCESS && lit(c.r, c.g, c.b)) return Eigen::Vector3f(c.r, c.g, c.b);
  }
  if (has_diffuse) return Eigen::Vector3f(diffuse.r, diffuse.g, diffuse.b);  // black indeed
  return std::nullopt;
}

void load_object(const SceneObjectFile& object, const std::string& where, Scene& scene, TextureTable& textures) {
  const std::filesystem::path mesh_path = object.mesh.path();
  if (object.mesh.empty()) fail(where, ".mesh: missing (every object needs a mesh file)");
  std::string why;
  if (!is_file(mesh_path, &why))
    fail(where, ".mesh: file not found: ", mesh_path.string(), why.empty() ? "" : " (" + why + ")");

  Assimp::Importer importer;
  // Points and lines are dropped; only triangles matter for rendering and collision.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // units: file lets assimp scale by the file's own unit (aiProcess_GlobalScale: FBX's
  // UnitScaleFactor, centimetres unless it says otherwise); other units are applied below.
  const unsigned file_units = object.units == MeshUnits::file ? aiProcess_GlobalScale : 0u;
  const aiScene* ai = importer.ReadFile(
      mesh_path.string(), aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_PreTransformVertices |
                              aiProcess_SortByPType | aiProcess_ValidateDataStructure | file_units);
  if (!ai || !ai->mRootNode)
    fail(mesh_path.string(), ": assimp cannot load this mesh: ", importer.GetErrorString());

  // Materials of this file, with the object's colour/texture overrides applied.
  const int material_base = static_cast<int>(scene.materials.size());
  const std::string mesh_dir = mesh_path.parent_path().string();
  for (unsigned m = 0; m < std::max(1u, ai->mNumMaterials); ++m) {
    Material material;
    if (m < ai->mNumMaterials) {
      const aiMaterial* am = ai->mMaterials[m];
      if (const auto color = material_color(*am)) material.color = *color;
      // The diffuse texture, or a glTF material's base colour texture.
      const aiTextureType kind = am->GetTextureCount(aiTextureType_DIFFUSE) > 0 ? aiTextureType_DIFFUSE
                                                                                : aiTextureType_BASE_COLOR;
      aiString texture_path;
      if (am->GetTextureCount(kind) > 0 && am->GetTexture(kind, 0, &texture_path) == AI_SUCCESS &&
          texture_path.length > 0) {
        if (const aiTexture* embedded = ai->GetEmbeddedTexture(texture_path.C_Str()))
          material.texture = textures.from_embedded(*embedded, mesh_path.string() + texture_path.C_Str(),
                                                    mesh_path.string());
        else
          material.texture = textures.from_file(std::filesystem::path(mesh_dir) / texture_path.C_Str(),
                                                mesh_path.string());
      }
    }
    if (!object.color.empty()) {
      if (object.color.size() != 3) fail(where, ".color: expected [r, g, b], got ", object.color.size(), " numbers");
      material.color = {static_cast<float>(object.color[0]), static_cast<float>(object.color[1]),
                        static_cast<float>(object.color[2])};
    }
    if (!object.texture.empty()) material.texture = textures.from_file(object.texture.path(), where + ".texture");
    scene.materials.push_back(material);
  }

  const Eigen::Matrix4f transform = object_transform(object, *ai);
  const Eigen::Matrix3f normal_transform = transform.topLeftCorner<3, 3>().inverse().transpose();
  std::size_t triangles = 0;
  for (unsigned k = 0; k < ai->mNumMeshes; ++k) {
    const aiMesh* mesh = ai->mMeshes[k];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    MeshPart part;
    part.render = object.render;
    part.collide = object.collide;
    part.material = material_base + static_cast<int>(std::min(mesh->mMaterialIndex, std::max(1u, ai->mNumMaterials) - 1));
    part.positions.reserve(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      part.positions.push_back((transform * Eigen::Vector4f(p.x, p.y, p.z, 1.0f)).head<3>());
      Eigen::Vector3f n = mesh->HasNormals()
                              ? Eigen::Vector3f(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z)
                              : Eigen::Vector3f::UnitY();
      n = normal_transform * n;
      part.normals.push_back(n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitY());
      if (mesh->HasTextureCoords(0)) part.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int c = 0; c < 3; ++c) part.indices.push_back(face.mIndices[c]);
    }
    triangles += part.triangle_count();
    if (part.triangle_count() > 0) scene.parts.push_back(std::move(part));
  }
  if (triangles == 0) fail(mesh_path.string(), ": mesh has no triangles");
}

}  // namespace

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.triangle_count();
  return n;
}

std::size_t Scene::rendered_triangle_count() const {
  std::size_t n = 0;
  for (const auto& p : parts)
    if (p.render) n += p.triangle_count();
  return n;
}

Scene load_scene(const std::filesystem::path& scene_yaml) {
  SceneFile file;
  config::Document::load(scene_yaml, {}).read_into(file);
  const std::string where = scene_yaml.string();

  Scene scene;
  scene.name = file.name;
  scene.category = config::name_of(file.category);
  scene.cull_back_faces = file.cull_back_faces;
  scene.file = scene_yaml;
  scene.floor_height = static_cast<float>(file.floor_height);
  scene.start = {file.start[0], file.start[1]};
  scene.light_direction = Eigen::Vector3f(static_cast<float>(file.light.direction[0]),
                                          static_cast<float>(file.light.direction[1]),
                                          static_cast<float>(file.light.direction[2]));
  if (scene.light_direction.norm() < 1e-6f) fail(where, ": light.direction must not be zero");
  scene.light_direction.normalize();
  scene.ambient = static_cast<float>(file.light.ambient);
  if (file.objects.empty()) fail(where, ": objects: the scene lists no meshes");

  TextureTable textures(scene);
  for (std::size_t i = 0; i < file.objects.size(); ++i)
    load_object(file.objects[i], cat(where, ": objects[", i, "]"), scene, textures);

  if (file.bounds.empty()) {
    Eigen::Vector4d b(1e30, 1e30, -1e30, -1e30);
    for (const auto& part : scene.parts)
      if (part.collide)
        for (const auto& p : part.positions)
          b = {std::min(b[0], double(p.x())), std::min(b[1], double(p.z())), std::max(b[2], double(p.x())),
               std::max(b[3], double(p.z()))};
    if (b[0] > b[2]) fail(where, ": bounds: not given and no colliding geometry to take them from");
    scene.bounds = b;
  } else {
    if (file.bounds.size() != 4) fail(where, ": bounds: expected [min_x, min_z, max_x, max_z], got ", file.bounds.size(), " numbers");
    scene.bounds = {file.bounds[0], file.bounds[1], file.bounds[2], file.bounds[3]};
    if (!(scene.bounds[0] < scene.bounds[2] && scene.bounds[1] < scene.bounds[3]))
      fail(where, ": bounds: min must be below max, got [", file.bounds[0], ", ", file.bounds[1], ", ",
           file.bounds[2], ", ", file.bounds[3], "]");
  }
  if (scene.start.x() < scene.bounds[0] || scene.start.x() > scene.bounds[2] || scene.start.y() < scene.bounds[1] ||
      scene.start.y() > scene.bounds[3])
    fail(where, ": start [", scene.start.x(), ", ", scene.start.y(), "] lies outside the bounds");
  log::debug(where, ": ", scene.parts.size(), " mesh parts, ", scene.triangle_count(), " triangles, ",
             scene.textures.size(), " textures");
  return scene;
}

}  // namespace hernav::sim
