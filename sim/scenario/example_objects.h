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
};

const std::vector<std::string>& exampleObjectShapes();  // ring, mug, tool
// Writes DIR/SHAPE.FORMAT (obj, ply or stl), DIR/SHAPE.yaml and DIR/SHAPE_handover.yaml (holding `holding`,
// or the object's first). InputError for an unknown shape or format.
ExampleObjectFiles writeExampleObject(const std::string& shape, const std::string& format, const std::string& dir,
                                      const std::string& holding = "");

}  // namespace handover
