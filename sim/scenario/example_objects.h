#pragma once
// Example mesh objects the project writes itself (no downloaded assets): a ring, a mug with a handle and
// a thin long tool (sim/mesh/example_meshes.h), each as a mesh file, an object file with its holding
// ways, and a scenario that hands it over at the centre location. `handover example-object` and the
// tests write them.
#include <string>
#include <vector>

namespace handover {

struct ExampleObjectFiles {
  std::string mesh, object, scenario;  // paths written
  std::vector<std::string> per_holding;  // SHAPE_HOLDING.yaml, one scenario per holding way
};

const std::vector<std::string>& exampleObjectShapes();  // ring, mug, tool
std::vector<std::string> exampleHoldings(const std::string& shape);  // in the object file's order
// Writes DIR/SHAPE.FORMAT (obj, ply or stl), DIR/SHAPE.yaml, DIR/SHAPE_handover.yaml (holding `holding`,
// or the object's first) and DIR/SHAPE_HOLDING.yaml for each holding way. InputError for an unknown shape or
// format.
ExampleObjectFiles writeExampleObject(const std::string& shape, const std::string& format, const std::string& dir,
                                      const std::string& holding = "");

}  // namespace handover
