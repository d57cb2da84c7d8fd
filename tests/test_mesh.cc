// Meshes as solids: mass properties against closed forms, the repairs and the refusals of the loader,
// convex hulls and the decomposition that keeps a ring's hole and a mug's cavity open.
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "controller/common/input_error.h"
#include "sim/mesh/convex_decomposition.h"
#include "sim/mesh/example_meshes.h"
#include "sim/mesh/mass_properties.h"
#include "sim/mesh/mesh_file.h"
#include "sim/mesh/mesh_writers.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh cube(double h) {  // [-h, h]^3, outward
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

std::string tempDir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("handover_test_mesh_" + name)).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(MassProperties, CubeAndTorusMatchTheirClosedForms) {
  const MassProperties c = massProperties(cube(0.05));
  EXPECT_NEAR(c.volume, 1e-3, 1e-12);
  EXPECT_NEAR(c.centroid.norm(), 0, 1e-12);
  EXPECT_NEAR(c.inertia(0, 0), 1e-3 * (0.1 * 0.1 * 2) / 12, 1e-12);  // m (a^2 + b^2) / 12 at unit density
  EXPECT_NEAR(c.inertia(0, 1), 0, 1e-12);
  // A fine torus: V = 2 pi^2 R r^2; Izz = m (R^2 + 3/4 r^2), Ixx = m (R^2/2 + 5/8 r^2).
  const double R = 0.05, r = 0.015;
  const MassProperties t = massProperties(torusMesh(R, r, 256, 96));
  const double V = 2 * kPi * kPi * R * r * r;
  EXPECT_NEAR(t.volume / V, 1, 2e-3);
  EXPECT_NEAR(t.inertia(2, 2) / (V * (R * R + 0.75 * r * r)), 1, 3e-3);
  EXPECT_NEAR(t.inertia(0, 0) / (V * (0.5 * R * R + 0.625 * r * r)), 1, 3e-3);
  EXPECT_NEAR(t.inertia(0, 2), 0, 1e-12);
}

TEST(MassProperties, AnOffsetCubeHasItsCentroidThere) {
  TriangleMesh m = cube(0.02);
  for (Eigen::Vector3d& v : m.vertices) v += Eigen::Vector3d(0.1, -0.2, 0.3);
  const MassProperties p = massProperties(m);
  EXPECT_LT((p.centroid - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), 0.04 * 0.04 * 0.04 * (2 * 0.04 * 0.04) / 12, 1e-14);
}

TEST(MeshRepair, TheExamplesAreClosedManifolds) {
  for (const TriangleMesh& m : {torusMesh(), mugMesh(), toolMesh()}) {
    EXPECT_EQ(solidProblem(m), "");
    EXPECT_GT(massProperties(m).volume, 0);
  }
}

TEST(MeshRepair, NamesHolesCrowdedEdgesFlipsAndSlivers) {
  TriangleMesh open = cube(0.05);
  open.faces.pop_back();
  EXPECT_NE(solidProblem(open).find("not closed"), std::string::npos) << solidProblem(open);
  TriangleMesh flipped = cube(0.05);
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_NE(solidProblem(flipped).find("inconsistently wound"), std::string::npos) << solidProblem(flipped);
  TriangleMesh crowded = cube(0.05);
  crowded.faces.push_back(crowded.faces[0]);
  crowded.faces.push_back({crowded.faces[0][0], crowded.faces[0][2], crowded.faces[0][1]});
  EXPECT_NE(solidProblem(crowded).find("not manifold"), std::string::npos) << solidProblem(crowded);
  TriangleMesh sliver = cube(0.05);
  sliver.vertices.push_back(0.5 * (sliver.vertices[0] + sliver.vertices[1]));
  sliver.faces.push_back({0, 1, 8});
  EXPECT_NE(solidProblem(sliver).find("triangle 12 is degenerate"), std::string::npos) << solidProblem(sliver);
  TriangleMesh nan = cube(0.05);
  nan.vertices[3].x() = std::nan("");
  EXPECT_NE(solidProblem(nan).find("non-finite"), std::string::npos);
  EXPECT_EQ(solidProblem(TriangleMesh{}), "no triangles");
}

TEST(MeshRepair, WeldsDuplicatesAndDropsCollapsedTriangles) {
  TriangleMesh soup;  // every corner apart, as STL stores them, plus a triangle with a repeated corner
  const TriangleMesh c = cube(0.05);
  for (const Eigen::Vector3i& f : c.faces) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(c.vertices[f[k]]);
    soup.faces.emplace_back(base, base + 1, base + 2);
  }
  soup.faces.emplace_back(0, 0, 1);
  const MeshRepairs r = weldAndDropCollapsed(soup);
  EXPECT_EQ(soup.vertices.size(), 8u);
  EXPECT_EQ(r.welded_vertices, 36 - 8);
  EXPECT_EQ(r.dropped_faces, 1);
  EXPECT_EQ(solidProblem(soup), "");
}

TEST(MeshFile, EveryWrittenFormatLoadsBackTheSameSolid) {
  const std::string dir = tempDir("formats");
  const TriangleMesh mug = mugMesh();
  const double volume = massProperties(mug).volume;
  for (const std::string format : {"obj", "ply", "stl"}) {
    const std::string path = dir + "/mug." + format;
    writeMeshFile(mug, path);
    const LoadedMesh m = loadMeshFile(path, 1.0, "objects/mug.yaml", "mesh");
    EXPECT_EQ(m.mesh.faces.size(), mug.faces.size()) << format;
    EXPECT_EQ(m.mesh.vertices.size(), mug.vertices.size()) << format;
    EXPECT_NEAR(massProperties(m.mesh).volume / volume, 1, 1e-5) << format;
    EXPECT_FALSE(m.repairs.flipped);
  }
  // Millimetres with scale 0.001; an inside-out file is turned.
  TriangleMesh mm = mug;
  for (Eigen::Vector3d& v : mm.vertices) v *= 1000;
  for (Eigen::Vector3i& f : mm.faces) std::swap(f[1], f[2]);
  writeMeshFile(mm, dir + "/mug_mm.obj");
  const LoadedMesh m = loadMeshFile(dir + "/mug_mm.obj", 0.001, "objects/mug.yaml", "mesh");
  EXPECT_TRUE(m.repairs.flipped);
  EXPECT_NEAR(massProperties(m.mesh).volume / volume, 1, 1e-5);
}

TEST(MeshFile, GltfAndColladaLoadToo) {
  const std::string dir = tempDir("exported");
  const TriangleMesh ring = torusMesh();
  writeMeshFile(ring, dir + "/ring.obj");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir + "/ring.obj", 0);
  ASSERT_TRUE(scene) << importer.GetErrorString();
  Assimp::Exporter exporter;
  for (const auto& [id, file] : {std::pair<std::string, std::string>{"gltf2", "ring.gltf"}, {"collada", "ring.dae"}}) {
    ASSERT_EQ(exporter.Export(scene, id, dir + "/" + file), AI_SUCCESS) << exporter.GetErrorString();
    const LoadedMesh m = loadMeshFile(dir + "/" + file, 1.0, "objects/ring.yaml", "mesh");
    EXPECT_EQ(m.mesh.faces.size(), ring.faces.size()) << file;
    EXPECT_NEAR(massProperties(m.mesh).volume / massProperties(ring).volume, 1, 1e-5) << file;
  }
}

// Every bad file gives an InputError naming the object file, the key and the mesh file.
void expectRefused(const std::string& path, double scale, const std::string& reason) {
  try {
    loadMeshFile(path, scale, "objects/thing.yaml", "mesh");
    ADD_FAILURE() << path << " loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "objects/thing.yaml");
    EXPECT_EQ(e.key(), "mesh");
    EXPECT_NE(e.reason().find(path), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(MeshFile, RefusesMissingEmptyOpenDegenerateHugeAndTooFineMeshes) {
  const std::string dir = tempDir("bad");
  expectRefused(dir + "/missing.obj", 1, "not found");
  std::ofstream(dir + "/empty.obj");
  expectRefused(dir + "/empty.obj", 1, "empty");
  std::ofstream(dir + "/garbage.stl") << "solid nothing\nthis is not an STL file at all\n";
  expectRefused(dir + "/garbage.stl", 1, "mesh file");
  std::ofstream(dir + "/points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectRefused(dir + "/points.obj", 1, "");
  TriangleMesh open = cube(0.05);
  open.faces.pop_back();
  writeMeshFile(open, dir + "/open.ply");
  expectRefused(dir + "/open.ply", 1, "not closed");
  TriangleMesh sliver = cube(0.05);
  sliver.vertices.push_back(0.5 * (sliver.vertices[0] + sliver.vertices[1]));
  sliver.faces.push_back({0, 1, 8});
  writeMeshFile(sliver, dir + "/sliver.obj");
  expectRefused(dir + "/sliver.obj", 1, "degenerate");
  // A PLY face index past the vertices (assimp passes it through), a NaN after a valid vertex (it must not
  // be welded onto it), and two triangles back to back (closed, but no volume).
  std::ofstream(dir + "/index.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                       "0 0 0\n0.1 0 0\n0 0.1 0\n3 0 1 99\n";
  expectRefused(dir + "/index.ply", 1, "refers to vertex 99");
  std::ofstream(dir + "/nan.obj") << "v 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nv nan 0 0\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";
  expectRefused(dir + "/nan.obj", 1, "non-finite");
  std::ofstream(dir + "/flat.obj") << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\nf 1 3 2\n";
  expectRefused(dir + "/flat.obj", 1, "not a solid");
  writeMeshFile(cube(0.05), dir + "/cube.stl");
  expectRefused(dir + "/cube.stl", 1000, "across");   // 173 m
  expectRefused(dir + "/cube.stl", 0.01, "across");   // 1.7 mm
  // More triangles than kMaxTriangles, in a valid binary STL.
  std::string stl(80, ' ');
  const std::uint32_t n = TriangleMesh::kMaxTriangles + 1;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  for (std::uint32_t i = 0; i < n; ++i) {
    float tri[12] = {0, 0, 1, float(i) * 1e-4f, 0, 0, float(i) * 1e-4f + 1e-4f, 0, 0, float(i) * 1e-4f, 1e-4f, 0};
    stl.append(reinterpret_cast<const char*>(tri), sizeof tri);
    stl.append(2, '\0');
  }
  std::ofstream(dir + "/fine.stl", std::ios::binary) << stl;
  expectRefused(dir + "/fine.stl", 1, "decimate");
}

TEST(ConvexHull, OfACubesCornersAndCentreIsTheCube) {
  std::vector<Eigen::Vector3d> points = cube(0.05).vertices;
  points.push_back(Eigen::Vector3d::Zero());
  const auto hull = convexHull(points);
  ASSERT_TRUE(hull);
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_NEAR(hull->volume, 1e-3, 1e-12);
  EXPECT_NEAR(hull->signedDistance(Eigen::Vector3d::Zero()), -0.05, 1e-12);
  EXPECT_NEAR(hull->signedDistance(Eigen::Vector3d(0.08, 0, 0)), 0.03, 1e-12);
  EXPECT_NEAR(hull->signedDistance(Eigen::Vector3d(0.08, 0.09, 0)), std::hypot(0.03, 0.04), 1e-12);
  EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));  // flat
}

double piecesDistance(const std::vector<ConvexHull>& pieces, const Eigen::Vector3d& p) {
  double d = 1e9;
  for (const ConvexHull& h : pieces) d = std::min(d, h.signedDistance(p));
  return d;
}

TEST(ConvexDecomposition, KeepsTheRingsHoleAndTheMugsCavityOpen) {
  const std::vector<ConvexHull> ring = convexDecomposition(torusMesh());
  EXPECT_GE(ring.size(), 6u);
  EXPECT_LE(ring.size(), 24u);
  EXPECT_GT(piecesDistance(ring, Eigen::Vector3d::Zero()), 0.02);               // the hole (tube starts at 35 mm)
  for (int i = 0; i < 36; ++i) {  // round the tube's core, and 3 mm outside the tube above it and inside the ring
    const Eigen::Vector3d radial(std::cos(i * kPi / 18), std::sin(i * kPi / 18), 0);
    EXPECT_LT(piecesDistance(ring, 0.05 * radial), 0) << i;
    EXPECT_GT(piecesDistance(ring, 0.05 * radial + Eigen::Vector3d(0, 0, 0.018)), 0.0) << i;
    EXPECT_GT(piecesDistance(ring, 0.032 * radial), 0.0) << i;
  }
  double volume = 0;
  for (const ConvexHull& h : ring) volume += h.volume;
  EXPECT_NEAR(volume / massProperties(torusMesh()).volume, 1, 0.25);

  const std::vector<ConvexHull> mug = convexDecomposition(mugMesh());
  EXPECT_GT(piecesDistance(mug, Eigen::Vector3d(0, 0, 0.01)), 0.02);           // the cavity
  EXPECT_LT(piecesDistance(mug, Eigen::Vector3d(0.038, 0, 0)), 0);             // in the wall
  EXPECT_LT(piecesDistance(mug, Eigen::Vector3d(0, 0, -0.045)), 0);            // in the base
  EXPECT_LT(piecesDistance(mug, Eigen::Vector3d(0.0685, 0, 0.0025)), 0);       // in the handle
  EXPECT_GT(piecesDistance(mug, Eigen::Vector3d(0.055, 0, 0.0025)), 0.001);    // the gap inside the handle
}

TEST(ConvexDecomposition, PiecesStayWithinAVoxelOfTheSurface) {
  const TriangleMesh tool = toolMesh();
  const std::vector<ConvexHull> pieces = convexDecomposition(tool);
  const double voxel = tool.bounds().sizes().maxCoeff() / DecompositionConfig{}.min_resolution;
  for (const ConvexHull& h : pieces)
    for (const Eigen::Vector3d& v : h.vertices) EXPECT_LT(surfaceDistance(tool, v), 0.5 * voxel);
  // The shaft keeps its 4 mm radius: 6 mm off its axis is outside.
  EXPECT_GT(piecesDistance(pieces, Eigen::Vector3d(0.006, 0, 0.05)), 0.0015);
}

}  // namespace
}  // namespace handover
