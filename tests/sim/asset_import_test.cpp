// Faithful import of third-party models: the file's own unit (an FBX file in centimetres, written
// here by assimp's exporter), a unit named in scene.yaml, `align` for models far from their
// origin, and the colour of materials whose diffuse colour is black (OBJ+MTL, glTF 2.0 PBR with
// a base colour texture, both written here by hand).
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <cstring>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "hernav/sim/scene.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

// An axis-aligned box from `low` to `high` (file units) as one mesh, 12 triangles.
aiScene* box_scene(const aiVector3D& low, const aiVector3D& high) {
  auto* scene = new aiScene();
  scene->mRootNode = new aiNode("root");
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  const aiColor3D grey(0.5f, 0.5f, 0.5f);
  scene->mMaterials[0]->AddProperty(&grey, 1, AI_MATKEY_COLOR_DIFFUSE);
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1]{new aiMesh()};
  aiMesh& mesh = *scene->mMeshes[0];
  mesh.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh.mNumVertices = 8;
  mesh.mVertices = new aiVector3D[8];
  for (unsigned i = 0; i < 8; ++i)
    mesh.mVertices[i] = {i & 1 ? high.x : low.x, i & 2 ? high.y : low.y, i & 4 ? high.z : low.z};
  const unsigned faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  mesh.mNumFaces = 12;
  mesh.mFaces = new aiFace[12];
  for (unsigned f = 0; f < 12; ++f) {
    mesh.mFaces[f].mNumIndices = 3;
    mesh.mFaces[f].mIndices = new unsigned[3]{faces[f][0], faces[f][1], faces[f][2]};
  }
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  return scene;
}

Eigen::AlignedBox3f bounds_of(const sim::Scene& scene) {
  Eigen::AlignedBox3f box;
  for (const auto& part : scene.parts)
    for (const auto& p : part.positions) box.extend(p);
  return box;
}

std::string one_object(const std::string& mesh, const std::string& keys) {
  return "start: [0, 0]\nbounds: [-50, -50, 50, 50]\nobjects:\n  - mesh: " + mesh + "\n" + keys;
}

TEST(AssetImport, AnFbxFileInCentimetresLoadsInMetresAndAlignsItsFloorCentre) {
  test::ScratchDir dir("fbx_units");
  // A 200 x 100 x 50 cm cabinet that sits 10 m from its file's origin, as kit models often do.
  const std::unique_ptr<aiScene> cabinet(box_scene({1000, 0, 300}, {1200, 100, 350}));
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(cabinet.get(), "fbxa", (dir.path() / "cabinet.fbx").string()), AI_SUCCESS)
      << exporter.GetErrorString();

  const auto file_units = sim::load_scene(dir.write("a.yaml", one_object("cabinet.fbx", "")));
  const Eigen::Vector3f size = bounds_of(file_units).sizes();
  EXPECT_NEAR(size.x(), 2.0f, 1e-4f);  // FBX's unit is the centimetre unless the file says otherwise
  EXPECT_NEAR(size.y(), 1.0f, 1e-4f);
  EXPECT_NEAR(size.z(), 0.5f, 1e-4f);
  EXPECT_NEAR(bounds_of(file_units).min().x(), 10.0f, 1e-3f) << "align: origin keeps the file's offset";

  const auto aligned = sim::load_scene(
      dir.write("b.yaml", one_object("cabinet.fbx", "    align: floor_centre\n    position: [0.5, 0.0, -0.5]\n")));
  const Eigen::AlignedBox3f box = bounds_of(aligned);
  EXPECT_NEAR(box.center().x(), 0.5f, 1e-4f);
  EXPECT_NEAR(box.center().z(), -0.5f, 1e-4f);
  EXPECT_NEAR(box.min().y(), 0.0f, 1e-4f) << "standing on the floor";
  EXPECT_NEAR(box.sizes().x(), 2.0f, 1e-4f);

  // A unit named in scene.yaml replaces the file's: metres, so 200 m wide.
  const auto forced = sim::load_scene(dir.write("c.yaml", one_object("cabinet.fbx", "    units: m\n")));
  EXPECT_NEAR(bounds_of(forced).sizes().x(), 200.0f, 1e-2f);
}

TEST(AssetImport, UnitsAndAlignWorkTheSameForObjAndCentreAfterRotation) {
  test::ScratchDir dir("obj_units");
  dir.write("tall.obj", "v 100 0 0\nv 120 0 0\nv 100 0 40\nv 100 250 0\nf 1 2 3\nf 1 2 4\nf 1 3 4\n");
  // 20 x 250 x 40 cm; turned 90° about y, its x and z sizes swap.
  const auto scene = sim::load_scene(dir.write(
      "s.yaml", one_object("tall.obj", "    units: cm\n    align: centre\n    rotation_deg: [0, 90, 0]\n"
                                       "    position: [1, 2, 3]\n")));
  const Eigen::AlignedBox3f box = bounds_of(scene);
  EXPECT_NEAR(box.sizes().x(), 0.4f, 1e-4f);
  EXPECT_NEAR(box.sizes().y(), 2.5f, 1e-4f);
  EXPECT_NEAR(box.sizes().z(), 0.2f, 1e-4f);
  EXPECT_TRUE(box.center().isApprox(Eigen::Vector3f(1, 2, 3), 1e-4f)) << box.center().transpose();
  // OBJ says nothing of its unit: `file` reads metres.
  const auto plain = sim::load_scene(dir.write("p.yaml", one_object("tall.obj", "")));
  EXPECT_NEAR(bounds_of(plain).sizes().y(), 250.0f, 1e-3f);
}

TEST(AssetImport, ABlackDiffuseShowsTheEmissiveSpecularOrAmbientColour) {
  test::ScratchDir dir("black_diffuse");
  dir.write("blocks.mtl",
            "newmtl glowing\nKd 0 0 0\nKe 0.9 0.2 0.1\n"
            "newmtl shiny\nKd 0 0 0\nKs 0.3 0.4 0.5\n"
            "newmtl plain\nKd 0.2 0.3 0.4\nKe 1 1 1\n");
  dir.write("blocks.obj",
            "mtllib blocks.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
            "usemtl glowing\nf 1 2 3\nusemtl shiny\nf 1 3 2\nusemtl plain\nf 2 1 3\n");
  const sim::Scene scene = sim::load_scene(dir.write("s.yaml", one_object("blocks.obj", "")));
  std::vector<Eigen::Vector3f> colors;
  for (const auto& part : scene.parts) colors.push_back(scene.materials[static_cast<std::size_t>(part.material)].color);
  const auto has = [&](const Eigen::Vector3f& want) {
    for (const auto& c : colors)
      if (c.isApprox(want, 1e-4f)) return true;
    return false;
  };
  EXPECT_TRUE(has({0.9f, 0.2f, 0.1f})) << "the emissive block rendered black";
  EXPECT_TRUE(has({0.3f, 0.4f, 0.5f})) << "the specular block rendered black";
  EXPECT_TRUE(has({0.2f, 0.3f, 0.4f})) << "a diffuse colour that is there wins";
  for (const auto& c : colors) EXPECT_GT(c.sum(), 0.1f) << c.transpose();
}

TEST(AssetImport, GltfPbrBaseColourAndTextureAreRead) {
  test::ScratchDir dir("gltf_pbr");
  // One triangle with texture coordinates; its buffer and texture beside it.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float uvs[6] = {0, 0, 1, 0, 0, 1};
  std::string bytes(sizeof positions + sizeof uvs, '\0');
  std::memcpy(bytes.data(), positions, sizeof positions);
  std::memcpy(bytes.data() + sizeof positions, uvs, sizeof uvs);
  dir.write("tri.bin", bytes);
  cv::Mat texture(4, 4, CV_8UC3, cv::Scalar(40, 160, 220));  // BGR
  ASSERT_TRUE(cv::imwrite((dir.path() / "wood.png").string(), texture));
  const std::string common =
      R"("asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "buffers": [{"uri": "tri.bin", "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],)";
  dir.write("plain.gltf", "{" + common + R"(
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.6, 0.9, 1.0]}}]})");
  dir.write("textured.gltf", "{" + common + R"(
  "images": [{"uri": "wood.png"}], "textures": [{"source": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]})");

  const sim::Scene plain = sim::load_scene(dir.write("a.yaml", one_object("plain.gltf", "")));
  ASSERT_EQ(plain.parts.size(), 1u);
  EXPECT_TRUE(plain.materials[static_cast<std::size_t>(plain.parts[0].material)].color.isApprox(
      Eigen::Vector3f(0.2f, 0.6f, 0.9f), 1e-4f));

  const sim::Scene textured = sim::load_scene(dir.write("b.yaml", one_object("textured.gltf", "")));
  ASSERT_EQ(textured.parts.size(), 1u);
  const sim::Material& m = textured.materials[static_cast<std::size_t>(textured.parts[0].material)];
  ASSERT_GE(m.texture, 0) << "the base colour texture was not read";
  const cv::Vec3b texel = textured.textures[static_cast<std::size_t>(m.texture)].at<cv::Vec3b>(0, 0);
  EXPECT_EQ(texel, cv::Vec3b(220, 160, 40)) << "RGB of the texture";
  EXPECT_EQ(textured.parts[0].uvs.size(), 3u);
}

}  // namespace
}  // namespace hernav
