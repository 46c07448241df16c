// Writes a Model as Wavefront OBJ + MTL text through assimp's exporter, into memory so that the
// caller can write the files atomically (or compare them).
#pragma once
#include <string>
#include <vector>

#include "procedural_model.hpp"

namespace hernav::scenegen {

struct ExportedFile {
  std::string name;   // file name as the exporter wrote it: "<stem>.obj", "<stem>.mtl"
  std::string bytes;
};

// `texture_prefix` goes before each texture's file name in `map_Kd` ("../textures/"); it is
// resolved against the mesh file's folder, as OBJ readers do.
std::vector<ExportedFile> export_obj(const Model& model, const std::string& stem, const std::string& texture_prefix);

}  // namespace hernav::scenegen
