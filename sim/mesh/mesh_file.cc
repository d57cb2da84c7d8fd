#include "sim/mesh/mesh_file.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "sim/mesh/mass_properties.h"

namespace handover {
namespace {

constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

// The file's size, after checking that it exists and is not too large.
std::uintmax_t checkedSize(const std::string& path, const std::string& source, const std::string& key) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(source, key, "mesh file '" + path + "' not found");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxFileBytes)
    throw InputError(source, key, "mesh file '" + path + "' is larger than " + std::to_string(kMaxFileBytes >> 20) + " MB");
  return size;
}

std::string readBytes(const std::string& path, const std::string& source, const std::string& key) {
  checkedSize(path, source, key);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) throw InputError(source, key, "cannot read mesh file '" + path + "'");
  return s.str();
}

// The files assimp opens for one import (a glTF's buffers, an OBJ's materials): all are inputs.
class RecordingIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit RecordingIOSystem(std::set<std::string>& opened) : opened_(opened) {}
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    Assimp::IOStream* stream = Assimp::DefaultIOSystem::Open(file, mode);
    if (stream) opened_.insert(std::filesystem::absolute(file).lexically_normal().string());
    return stream;
  }

 private:
  std::set<std::string>& opened_;
};

std::string metres(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v << " m";
  return s.str();
}

}  // namespace

LoadedMesh loadMeshFile(const std::string& path, double scale, const std::string& source, const std::string& key) {
  LoadedMesh out;
  const std::string in_file = "mesh file '" + path + "': ";
  if (checkedSize(path, source, key) == 0) throw InputError(source, key, in_file + "empty");

  // From the file (not from memory): formats that reference other files (glTF buffers) find them.
  Assimp::Importer importer;
  std::set<std::string> opened;
  importer.SetIOHandler(new RecordingIOSystem(opened));  // the importer owns it
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) throw InputError(source, key, in_file + "cannot be read: " + importer.GetErrorString());
  opened.insert(std::filesystem::absolute(path).lexically_normal().string());
  out.fingerprint = kFnvOffset;
  for (const std::string& file : opened) out.fingerprint = fnv1a(readBytes(file, source, key), out.fingerprint);
  size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) triangles += scene->mMeshes[m]->mNumFaces;
  if (triangles == 0) throw InputError(source, key, in_file + "has no triangles");
  if (triangles > static_cast<size_t>(TriangleMesh::kMaxTriangles))
    throw InputError(source, key, in_file + std::to_string(triangles) + " triangles, more than " +
                                      std::to_string(TriangleMesh::kMaxTriangles) + ": decimate it first");
  TriangleMesh& mesh = out.mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const Eigen::Vector3d p(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
      if (!p.allFinite()) throw InputError(source, key, in_file + "vertex " + std::to_string(v) + " has a non-finite coordinate");
      mesh.vertices.push_back(scale * p);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k)  // some importers (PLY) pass indices through unchecked
        if (face.mIndices[k] >= am->mNumVertices)
          throw InputError(source, key, in_file + "face " + std::to_string(f) + " refers to vertex " + std::to_string(face.mIndices[k]) +
                                            ", there are " + std::to_string(am->mNumVertices));
      mesh.faces.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2]));
    }
  }
  out.repairs = weldAndDropCollapsed(mesh);
  if (const std::string problem = solidProblem(mesh); !problem.empty()) throw InputError(source, key, in_file + problem);
  const double size = mesh.bounds().diagonal().norm();
  if (size < kMinObjectSize || size > kMaxObjectSize)
    throw InputError(source, key, in_file + "scaled by " + std::to_string(scale) + " it is " + metres(size) +
                                      " across (bounding box diagonal), a hand-held object is " + metres(kMinObjectSize) + " to " +
                                      metres(kMaxObjectSize) + " (a file in millimetres needs scale: 0.001)");
  // Inside out as a whole (the enclosed volume negative): turn it. A shell wound inward inside another is
  // a cavity, and stays.
  const double volume = massProperties(mesh).volume;
  if (volume < 0) {
    for (Eigen::Vector3i& f : mesh.faces) std::swap(f[1], f[2]);
    out.repairs.flipped = true;
  }
  if (std::abs(volume) < kMinVolume)
    throw InputError(source, key, in_file + "encloses " + std::to_string(std::abs(volume) * 1e9) + " mm^3, less than " +
                                      std::to_string(kMinVolume * 1e9).substr(0, 4) + " mm^3: not a solid");
  return out;
}

}  // namespace handover
