#include "sim/mujoco/world.h"

#include <cstring>

#include "controller/common/input_error.h"
#include "sim/mujoco/contact_midphase.h"

namespace handover {

std::unique_ptr<World> World::fromXml(const std::string& mjcf, const std::string& source_name) {
  // Load from an in-memory virtual file: no temporary files. mjVFS is ~2 MB, so it lives on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf.size())) != 0)
    throw InputError(source_name, "", "could not create the MuJoCo virtual file");
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(source_name, "MJCF", std::string("MuJoCo rejected the model: ") + error);
  return std::unique_ptr<World>(new World(m, source_name));
}

World::World(mjModel* m, std::string source) : m_(m), d_(mj_makeData(m)), source_(std::move(source)) { forward(); }

World::~World() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void World::forward() {
  enableContactMidphase(midphase_ ? m_ : nullptr);
  mj_forward(m_, d_);
}

void World::step() {
  enableContactMidphase(midphase_ ? m_ : nullptr);
  mj_step1(m_, d_);
  for (auto& hook : hooks_) hook();
  mj_step2(m_, d_);
  for (auto& observer : observers_) observer();
}

int World::id(mjtObj type, const std::string& name) const {
  const int i = mj_name2id(m_, type, name.c_str());
  if (i < 0) throw InputError(source_, mju_type2Str(type) + std::string(" '") + name + "'", "not in the model");
  return i;
}

}  // namespace handover
