#include "controller/pipeline/pipeline_config.h"

namespace handover {

void fields(ConfigFields& f, PipelineConfig& c) {
  section(f, "mppi", c.mppi);
  section(f, "costs", c.costs);
  section(f, "proposal", c.proposal);
  section(f, "branch_guide", c.branch_guide);
  section(f, "task", c.task);
  section(f, "selection", c.selection);
  section(f, "reactive", c.reactive);
  section(f, "rmpflow", c.rmpflow);
  section(f, "contact", c.contact);
  f.section("obstacles", [&c](ConfigFields& o) {
    o.field("hand_sphere_radius", c.hand.palm_radius, 0, 0.3);
    o.field("finger_radius", c.hand.finger_radius, 0, 0.2);
    o.field("thumb_radius", c.hand.thumb_radius, 0, 0.2);
    o.field("forearm_radius", c.hand.forearm_radius, 0, 0.2);
  });
}

}  // namespace handover
