#include "sim/scenario/mesh_object.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "sim/mesh/convex_decomposition.h"
#include "sim/mesh/mass_properties.h"
#include "sim/mesh/mesh_file.h"

namespace handover {
namespace {

struct Decomposed {
  LoadedMesh loaded;
  MassProperties mass;
  std::vector<std::shared_ptr<const ConvexHull>> pieces;
};

std::shared_ptr<const Decomposed> decomposeCached(const std::string& path, double scale, const DecompositionConfig& c,
                                                  const std::string& source, const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const Decomposed>> cache;
  std::lock_guard<std::mutex> lock(mutex);  // held throughout: one decomposition per mesh, however many threads load it
  auto d = std::make_shared<Decomposed>();
  d->loaded = loadMeshFile(path, scale, source, key);  // reads the bytes each time: the cache key is their hash
  std::ostringstream id;
  id.precision(17);
  id << fingerprintHex(d->loaded.fingerprint) << ' ' << scale << ' ' << c.voxels << ' ' << c.min_resolution << ' '
     << c.max_resolution << ' ' << c.max_pieces << ' ' << c.min_gap;
  if (const auto it = cache.find(id.str()); it != cache.end()) return it->second;
  d->mass = massProperties(d->loaded.mesh);
  for (ConvexHull& h : convexDecomposition(d->loaded.mesh, c)) d->pieces.push_back(std::make_shared<const ConvexHull>(std::move(h)));
  if (d->pieces.empty()) throw InputError(source, key, "mesh file '" + path + "': no convex piece could be built from it");
  return cache.emplace(id.str(), std::move(d)).first->second;
}

}  // namespace

void readMeshObject(const YamlReader& r, ObjectSpec& spec) {
  std::string file;
  r.read("mesh", file);
  if (file.empty()) r.fail("mesh", "must name a file");
  const std::filesystem::path path = std::filesystem::path(spec.source).parent_path() / file;
  ObjectMesh mesh;
  mesh.file = path.lexically_normal().string();
  r.read("scale", mesh.scale, 1e-6, 1e3);
  DecompositionConfig dc;
  if (r.has("decomposition")) {
    const YamlReader d = r.child("decomposition");
    d.read("voxels", dc.voxels, 1000, 1000000);
    d.read("min_resolution", dc.min_resolution, 8, 128);
    d.read("max_resolution", dc.max_resolution, dc.min_resolution, 256);
    d.read("max_pieces", dc.max_pieces, 1, 64);
    d.read("min_gap", dc.min_gap, 1, 64);
    d.finish();
  }
  if (r.has("mass") == r.has("density")) r.fail(r.has("mass") ? "density" : "mass", "give exactly one of mass and density");
  const std::shared_ptr<const Decomposed> d = decomposeCached(mesh.file, mesh.scale, dc, spec.source, r.path("mesh"));
  const double volume = d->mass.volume;
  if (r.has("mass")) {
    r.read("mass", spec.mass, 0.001, 5.0);
  } else {
    double density = 0;
    r.read("density", density, 1, 25000);
    spec.mass = density * volume;
    if (spec.mass < 0.001 || spec.mass > 5.0)
      r.fail("density", "gives " + std::to_string(spec.mass) + " kg for the mesh's " + std::to_string(volume * 1e6) +
                            " cm^3; a hand-held object is 0.001-5 kg");
  }
  mesh.surface = std::shared_ptr<const TriangleMesh>(d, &d->loaded.mesh);
  mesh.centre_of_mass = d->mass.centroid;
  mesh.inertia = d->mass.inertia * (spec.mass / volume);
  for (const std::shared_ptr<const ConvexHull>& h : d->pieces) {
    ObjectPart part;
    part.shape = ObjectPart::Shape::kConvex;
    part.hull = h;
    spec.parts.push_back(part);
  }
  spec.fingerprint = fnv1a(fingerprintHex(d->loaded.fingerprint), spec.fingerprint);
  spec.mesh = std::move(mesh);
}

void checkHoldingsOnSurface(const ObjectSpec& spec) {
  for (const HoldingWay& h : spec.holdings) {
    const double off = surfaceDistance(*spec.mesh->surface, h.contact);
    if (off > kMaxContactOffSurface) {
      std::ostringstream why;
      why.precision(3);
      why << "is " << off << " m from the surface of mesh '" << spec.mesh->file << "', more than " << kMaxContactOffSurface
          << " m (the palm is placed from a point on the surface)";
      throw InputError(spec.source, "holdings." + h.name + ".contact", why.str());
    }
  }
}

}  // namespace handover
