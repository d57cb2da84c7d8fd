#include <iostream>
#include <memory>

#include "app/commands.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/scenario/example_objects.h"
#include "sim/scenario/scenario.h"

namespace handover::cli {

namespace {
struct ExampleObjectOptions {
  std::string shape = "mug", format = "obj", out, holding;
};
}  // namespace

Command addExampleObject(CLI::App& app) {
  auto o = std::make_shared<ExampleObjectOptions>();
  CLI::App* c = app.add_subcommand(
      "example-object",
      "Writes an example mesh object that the project builds itself: OUT/SHAPE.FORMAT, the object file OUT/SHAPE.yaml, "
      "the scenario OUT/SHAPE_handover.yaml and one scenario per holding way (OUT/SHAPE_HOLDING.yaml), then loads the "
      "scenario and prints what it made of the mesh.");
  c->add_option("--shape", o->shape, "ring, mug or tool")->capture_default_str();
  c->add_option("--format", o->format, "obj, ply or stl")->capture_default_str();
  c->add_option("--holding", o->holding, "the scenario's holding way (default: the object's first)");
  c->add_option("--out", o->out, "folder to write into")->required();
  return [o] {
    checkWritableDir(o->out);
    const ExampleObjectFiles files = writeExampleObject(o->shape, o->format, o->out, o->holding);
    const Scenario s = loadScenario(files.scenario, scenesDir());
    const ObjectMesh& mesh = *s.object.mesh;
    std::string per_holding;
    for (const std::string& f : files.per_holding) per_holding += ", " + f;
    std::cout << "wrote " << files.mesh << ", " << files.object << ", " << files.scenario << per_holding << "\n"
              << s.object.name << ": " << mesh.surface->faces.size() << " triangles, " << s.object.mass << " kg, "
              << s.object.parts.size() << " convex pieces, " << sampleAntipodalGrasps(s.object).size()
              << " oracle grasps; holdings: " << s.object.holdingNames() << "\n"
              << "run it: handover run --scenario " << files.scenario << " --method mpc --out DIR\n";
    return 0;
  };
}

}  // namespace handover::cli
