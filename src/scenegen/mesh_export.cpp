#include "mesh_export.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <map>
#include <memory>

#include "hernav/core/error.hpp"

namespace hernav::scenegen {
namespace {

// Collects what the exporter writes, by file name, instead of touching the disk.
class MemoryStream : public Assimp::IOStream {
 public:
  explicit MemoryStream(std::string& sink) : sink_(sink) {}
  size_t Read(void*, size_t, size_t) override { return 0; }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    sink_.append(static_cast<const char*>(buffer), size * count);
    return count;
  }
  aiReturn Seek(size_t, aiOrigin) override { return aiReturn_FAILURE; }
  size_t Tell() const override { return sink_.size(); }
  size_t FileSize() const override { return sink_.size(); }
  void Flush() override {}

 private:
  std::string& sink_;
};

class MemoryFileSystem : public Assimp::IOSystem {
 public:
  bool Exists(const char* path) const override { return files.count(path) != 0; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (std::string(mode).find('w') == std::string::npos) return nullptr;  // write-only
    auto& sink = files[path];
    sink.clear();
    return new MemoryStream(sink);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

  std::map<std::string, std::string> files;
};

aiMaterial* make_material(const Material& m, const std::string& texture_prefix) {
  auto* material = new aiMaterial();
  const aiString name(m.name);
  material->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor3D diffuse(static_cast<float>(m.color[0]), static_cast<float>(m.color[1]),
                          static_cast<float>(m.color[2]));
  material->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
  // Matte: no highlights, so a view depends on the pose and the light only.
  const aiColor3D black(0.0f, 0.0f, 0.0f);
  material->AddProperty(&black, 1, AI_MATKEY_COLOR_SPECULAR);
  if (!m.texture.empty()) {
    const aiString path(texture_prefix + m.texture + ".png");
    material->AddProperty(&path, AI_MATKEY_TEXTURE_DIFFUSE(0));
  }
  return material;
}

aiMesh* make_mesh(const Model::Batch& batch, unsigned material_index, const std::string& name) {
  auto* mesh = new aiMesh();
  mesh->mName = aiString(name);
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = material_index;
  const auto n = static_cast<unsigned>(batch.positions.size());
  mesh->mNumVertices = n;
  mesh->mVertices = new aiVector3D[n];
  mesh->mNormals = new aiVector3D[n];
  mesh->mTextureCoords[0] = new aiVector3D[n];
  mesh->mNumUVComponents[0] = 2;
  for (unsigned i = 0; i < n; ++i) {
    const auto& p = batch.positions[i];
    const auto& q = batch.normals[i];
    const auto& t = batch.uvs[i];
    mesh->mVertices[i] = aiVector3D(p[0], p[1], p[2]);
    mesh->mNormals[i] = aiVector3D(q[0], q[1], q[2]);
    mesh->mTextureCoords[0][i] = aiVector3D(t[0], t[1], 0.0f);
  }
  const auto faces = static_cast<unsigned>(batch.indices.size() / 3);
  mesh->mNumFaces = faces;
  mesh->mFaces = new aiFace[faces];
  for (unsigned f = 0; f < faces; ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (unsigned k = 0; k < 3; ++k) face.mIndices[k] = batch.indices[3 * f + k];
  }
  return mesh;
}

}  // namespace

std::vector<ExportedFile> export_obj(const Model& model, const std::string& stem, const std::string& texture_prefix) {
  const auto& batches = model.batches();
  if (batches.empty()) fail("mesh '", stem, "' has no geometry");
  // aiScene owns (and deletes) everything hung on it.
  auto scene = std::make_unique<aiScene>();
  const auto count = static_cast<unsigned>(batches.size());
  scene->mNumMaterials = count;
  scene->mMaterials = new aiMaterial*[count];
  scene->mNumMeshes = count;
  scene->mMeshes = new aiMesh*[count];
  scene->mRootNode = new aiNode(stem);
  scene->mRootNode->mNumMeshes = count;
  scene->mRootNode->mMeshes = new unsigned[count];
  for (unsigned i = 0; i < count; ++i) {
    scene->mMaterials[i] = make_material(batches[i].material, texture_prefix);
    scene->mMeshes[i] = make_mesh(batches[i], i, stem + "_" + batches[i].material.name);
    scene->mRootNode->mMeshes[i] = i;
  }

  Assimp::Exporter exporter;
  auto* files = new MemoryFileSystem();  // the exporter owns its IO handler
  exporter.SetIOHandler(files);
  if (exporter.Export(scene.get(), "obj", stem + ".obj") != AI_SUCCESS)
    fail("cannot export mesh '", stem, "': ", exporter.GetErrorString());
  std::vector<ExportedFile> out;
  for (const auto& [name, bytes] : files->files) out.push_back({name, bytes});
  return out;
}

}  // namespace hernav::scenegen
