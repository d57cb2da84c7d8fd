#include "sim/scenario/example_objects.h"

#include <filesystem>

#include "controller/common/input_error.h"
#include "controller/common/write_file.h"
#include "sim/mesh/example_meshes.h"
#include "sim/mesh/mesh_writers.h"

namespace handover {
namespace {

// Holding ways with the palm facing a point on the surface (mesh_object.h checks it lies there).
std::string objectText(const std::string& shape, const std::string& mesh_file) {
  const std::string head = "# Example mesh object written by `handover example-object`: " + shape +
                           ".\nmesh: " + mesh_file + "\nscale: 1.0\n";
  if (shape == "ring")
    return head +
           "# A ring 130 mm across, its tube 30 mm thick, lying flat (z up) round the origin.\n"
           "density: 300\n"
           "rgba: [0.85, 0.35, 0.20, 1]\n"
           "holdings:\n"
           "  - name: upright         # standing on edge facing the robot, held at its bottom from below\n"
           "    grip: wrap\n"
           "    object_rpy_deg: [0, 90, 0]\n"
           "    contact: [0.065, 0, 0]\n"
           "    palm_normal: [-1, 0, 0]\n"
           "    fingers: [0, 0, -1]\n"
           "    standoff: 0.003\n"
           "  - name: side            # the near side of the ring in the fist from above, fingers into the hole\n"
           "    grip: wrap\n"
           "    contact: [0, -0.05, 0.015]\n"
           "    palm_normal: [0, 0, -1]\n"
           "    fingers: [0, 1, 0]\n"
           "    standoff: 0.003\n"
           "  - name: below           # lying flat on the open palm\n"
           "    grip: support\n"
           "    contact: [0, -0.05, -0.015]\n"
           "    palm_normal: [0, 0, 1]\n"
           "    fingers: [0, 1, 0]\n"
           "    standoff: 0.002\n";
  if (shape == "mug")
    return head +
           "# A mug 82 mm across and 95 mm tall with a handle on +x; standing, centred on the origin.\n"
           "mass: 0.118\n"
           "rgba: [0.20, 0.45, 0.70, 1]\n"
           "holdings:\n"
           "  - name: below           # standing on the open palm\n"
           "    grip: support\n"
           "    contact: [0, 0, -0.0475]\n"
           "    palm_normal: [0, 0, 1]\n"
           "    fingers: [0, 1, 0]\n"
           "    standoff: 0.002\n"
           "  - name: body            # the body in the hand from the side, the handle toward the wrist\n"
           "    grip: wrap_large\n"
           "    contact: [0, -0.041, 0]\n"
           "    palm_normal: [0, 1, 0]\n"
           "    fingers: [-1, 0, 0]\n"
           "    standoff: 0.003\n";
  return head +
         "# A screwdriver-like tool 200 mm long: a 28 mm handle (z < 0) and an 8 mm shaft (z > 0).\n"
         "density: 900\n"
         "rgba: [0.90, 0.75, 0.15, 1]\n"
         "holdings:\n"
         "  - name: upright         # the handle in the fist from the side, the shaft up\n"
         "    grip: wrap\n"
         "    contact: [0, -0.014, -0.05]\n"
         "    palm_normal: [0, 1, 0]\n"
         "    fingers: [-1, 0, 0]\n"
         "    standoff: 0.003\n"
         "  - name: handle          # the handle in the fist from above, the shaft toward the robot\n"
         "    grip: wrap\n"
         "    object_rpy_deg: [0, -90, 0]\n"
         "    contact: [0.014, 0, -0.05]\n"
         "    palm_normal: [-1, 0, 0]\n"
         "    fingers: [0, 1, 0]\n"
         "    standoff: 0.003\n"
         "  - name: lying           # lying across the open palm\n"
         "    grip: support\n"
         "    object_rpy_deg: [90, 0, 0]\n"
         "    contact: [0, -0.014, -0.05]\n"
         "    palm_normal: [0, 1, 0]\n"
         "    fingers: [-1, 0, 0]\n"
         "    standoff: 0.002\n";
}

}  // namespace

std::vector<std::string> exampleHoldings(const std::string& shape) {
  if (shape == "ring") return {"upright", "side", "below"};
  if (shape == "mug") return {"below", "body"};
  return {"upright", "handle", "lying"};
}

const std::vector<std::string>& exampleObjectShapes() {
  static const std::vector<std::string> shapes{"ring", "mug", "tool"};
  return shapes;
}

ExampleObjectFiles writeExampleObject(const std::string& shape, const std::string& format, const std::string& dir,
                                      const std::string& holding) {
  TriangleMesh mesh;
  if (shape == "ring") mesh = torusMesh();
  else if (shape == "mug") mesh = mugMesh();
  else if (shape == "tool") mesh = toolMesh();
  else throw InputError("example object", shape, "unknown shape (known: ring, mug, tool)");
  if (format != "obj" && format != "ply" && format != "stl")
    throw InputError("example object", format, "unknown format (known: obj, ply, stl)");
  const std::filesystem::path d(dir);
  ExampleObjectFiles files{(d / (shape + "." + format)).string(), (d / (shape + ".yaml")).string(),
                           (d / (shape + "_handover.yaml")).string(), {}};
  auto scenario = [&](const std::string& way) {
    std::string text = "# Hands over the example " + shape + " (written by `handover example-object`).\nobject: " + shape +
                       ".yaml\n";
    if (!way.empty()) text += "holding: " + way + "\n";
    return text + "location: center\nseed: 1\n";
  };
  std::vector<std::pair<std::filesystem::path, std::string>> out{{files.mesh, meshFileBytes(mesh, format)},
                                                                 {files.object, objectText(shape, shape + "." + format)},
                                                                 {files.scenario, scenario(holding)}};
  for (const std::string& way : exampleHoldings(shape)) {
    files.per_holding.push_back((d / (shape + "_" + way + ".yaml")).string());
    out.emplace_back(files.per_holding.back(), scenario(way));
  }
  writeWholeSet(out);
  return files;
}

}  // namespace handover
