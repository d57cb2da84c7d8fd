#include "perception/replay/frame_recording.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "controller/common/input_error.h"
#include "controller/common/write_file.h"

namespace handover {
namespace {

using nlohmann::json;
constexpr char kFormat[] = "handover-frames";
constexpr int kVersion = 1;
constexpr char kMagic[4] = {'R', 'G', 'B', 'D'};

json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json vec7(const Vec7& v) { return json(std::vector<double>(v.data(), v.data() + 7)); }
json pose(const Pose& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}
json optionalVec(const std::optional<Eigen::Vector3d>& v) { return v ? vec(*v) : json(nullptr); }

void putU32(std::vector<char>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
uint32_t getU32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

// Strict reading of index.json: every error names the file and the key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const { throw InputError(file_, key, reason); }
  const json& at(const json& j, const std::string& name, const std::string& key) const {
    if (!j.is_object() || !j.contains(name)) fail(key, "missing");
    return j.at(name);
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }
  int integer(const json& j, const std::string& key, int lo, int hi) const {
    if (!j.is_number_integer()) fail(key, "must be an integer");
    const long v = j.get<long>();
    if (v < lo || v > hi) fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != N) fail(key, "must be an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(j[i], key + "[" + std::to_string(i) + "]");
    return v;
  }
  std::optional<Eigen::Vector3d> optionalVector(const json& j, const std::string& name, const std::string& key) const {
    if (!j.contains(name) || j.at(name).is_null()) return std::nullopt;
    return vector<3>(j.at(name), key);
  }
  Pose pose(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 4) fail(key, "must be 4 rows of 4 numbers");
    Pose T = Pose::Identity();
    for (int r = 0; r < 4; ++r) {
      const Eigen::Vector4d row = vector<4>(j[r], key + "[" + std::to_string(r) + "]");
      for (int c = 0; c < 4; ++c) T(r, c) = row[c];
    }
    const Eigen::Matrix3d R = T.linear();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-4 || R.determinant() < 0)
      fail(key, "the rotation is not orthonormal");
    return T;
  }

 private:
  std::string file_;
};

// The 16-byte header and the size of a frame file against its index entry's pixels.
void checkFrameHeader(const Reader& in, const char* head, size_t size, size_t w, size_t h) {
  if (size < 16 || std::memcmp(head, kMagic, 4) != 0) in.fail("", "not a frame file (no RGBD header)");
  if (getU32(head + 4) != kVersion) in.fail("version", "must be " + std::to_string(kVersion));
  if (getU32(head + 8) != w || getU32(head + 12) != h) in.fail("size", "the file's pixels do not match the index's valid rectangle");
  if (size != 16 + w * h * (3 + sizeof(float))) in.fail("size", "truncated or too long for its pixels");
}

}  // namespace

FrameRecorder::FrameRecorder(const std::filesystem::path& dir) : dir_(dir) { checkWritableDir(dir_ / "frames"); }

void FrameRecorder::addFrame(const RgbdFrame& frame, const FrameJoints& joints) {
  const CameraIntrinsics& K = frame.intrinsics;
  PixelRect r = frame.valid.empty() ? PixelRect{0, 0, K.width, K.height} : frame.valid;
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.rgbd", frames_.size());
  buffer_.clear();
  buffer_.insert(buffer_.end(), kMagic, kMagic + 4);
  putU32(buffer_, kVersion);
  putU32(buffer_, static_cast<uint32_t>(r.width()));
  putU32(buffer_, static_cast<uint32_t>(r.height()));
  for (int v = r.v0; v < r.v1; ++v) {
    const char* row = reinterpret_cast<const char*>(&frame.rgb[3 * static_cast<size_t>(frame.index(r.u0, v))]);
    buffer_.insert(buffer_.end(), row, row + 3 * r.width());
  }
  for (int v = r.v0; v < r.v1; ++v) {
    const char* row = reinterpret_cast<const char*>(&frame.depth[frame.index(r.u0, v)]);
    buffer_.insert(buffer_.end(), row, row + sizeof(float) * r.width());
  }
  writeWhole(dir_ / "frames" / name, std::string(buffer_.begin(), buffer_.end()));
  frames_.push_back({std::string("frames/") + name, frame.time, K, frame.T_base_camera, r, joints});
}

void FrameRecorder::addHand(const HandObservation& hand, double available_s) { hands_.push_back({hand, available_s}); }

void FrameRecorder::finish(const RecordedScene& scene, const std::string& source) {
  json index = {{"format", kFormat}, {"version", kVersion}, {"source", source}};
  json s = json::object();
  if (scene.table) s["table"] = {{"centre", vec(scene.table->centre)}, {"half_extents", vec(scene.table->half_extents)}};
  if (scene.camera) s["camera"] = vec(*scene.camera);
  index["scene"] = s;
  json frames = json::array();
  for (const Entry& e : frames_) {
    const CameraIntrinsics& K = e.intrinsics;
    frames.push_back({{"file", e.file},
                      {"time_s", e.time},
                      {"intrinsics", {{"width", K.width}, {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy}}},
                      {"T_base_camera", pose(e.T_base_camera)},
                      {"valid", {e.valid.u0, e.valid.v0, e.valid.u1, e.valid.v1}},
                      {"q", vec7(e.joints.q)},
                      {"gripper_width", e.joints.gripper_width}});
  }
  index["frames"] = frames;
  json hands = json::array();
  for (const RecordedHand& h : hands_) {
    const HandObservation& o = h.hand;
    hands.push_back({{"time_s", o.time}, {"available_s", h.available_s}, {"tracked", o.tracked}, {"palm", vec(o.p_base_hand)},
                     {"wrist", optionalVec(o.p_base_wrist)}, {"elbow", optionalVec(o.p_base_elbow)},
                     {"handtip", optionalVec(o.p_base_handtip)}, {"thumb", optionalVec(o.p_base_thumb)}});
  }
  index["hands"] = hands;
  writeWhole(dir_ / "index.json", index.dump(1) + "\n");
}

FrameRecording FrameRecording::load(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "index.json";
  const Reader in(path.string());
  std::ifstream file(path);
  std::error_code ec;
  if (!file) in.fail("", std::filesystem::exists(dir, ec) ? "missing or unreadable: not a finished frame recording" : "the folder does not exist");
  json index;
  try {
    index = json::parse(file);
  } catch (const json::exception& e) {
    in.fail("", std::string("not JSON: ") + e.what());
  }
  const json& format = in.at(index, "format", "format");
  if (format != kFormat) in.fail("format", "must be \"" + std::string(kFormat) + "\"");
  if (in.integer(in.at(index, "version", "version"), "version", 0, 1 << 20) != kVersion)
    in.fail("version", "must be " + std::to_string(kVersion));

  FrameRecording r;
  r.dir_ = dir;
  if (index.contains("source") && index["source"].is_string()) r.source_ = index["source"].get<std::string>();
  const json& scene = in.at(index, "scene", "scene");
  if (scene.contains("table")) {
    BoxObstacle box;
    box.centre = in.vector<3>(in.at(scene["table"], "centre", "scene.table.centre"), "scene.table.centre");
    box.half_extents = in.vector<3>(in.at(scene["table"], "half_extents", "scene.table.half_extents"), "scene.table.half_extents");
    if ((box.half_extents.array() <= 0).any()) in.fail("scene.table.half_extents", "must be positive");
    r.scene_.table = box;
  }
  r.scene_.camera = in.optionalVector(scene, "camera", "scene.camera");

  const json& frames = in.at(index, "frames", "frames");
  if (!frames.is_array()) in.fail("frames", "must be an array");
  double last = -1e300;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string key = "frames[" + std::to_string(i) + "]";
    const json& f = frames[i];
    Entry e;
    const json& file_name = in.at(f, "file", key + ".file");
    if (!file_name.is_string()) in.fail(key + ".file", "must be a string");
    const std::filesystem::path rel(file_name.get<std::string>());
    if (rel.is_absolute() || rel.string().find("..") != std::string::npos) in.fail(key + ".file", "must lie inside the recording");
    e.file = dir / rel;
    e.time = in.number(in.at(f, "time_s", key + ".time_s"), key + ".time_s");
    if (e.time < last) in.fail(key + ".time_s", "frames must be in time order");
    last = e.time;
    const json& K = in.at(f, "intrinsics", key + ".intrinsics");
    const std::string kk = key + ".intrinsics.";
    e.intrinsics.width = in.integer(in.at(K, "width", kk + "width"), kk + "width", 1, 8192);
    e.intrinsics.height = in.integer(in.at(K, "height", kk + "height"), kk + "height", 1, 8192);
    e.intrinsics.fx = in.number(in.at(K, "fx", kk + "fx"), kk + "fx");
    e.intrinsics.fy = in.number(in.at(K, "fy", kk + "fy"), kk + "fy");
    e.intrinsics.cx = in.number(in.at(K, "cx", kk + "cx"), kk + "cx");
    e.intrinsics.cy = in.number(in.at(K, "cy", kk + "cy"), kk + "cy");
    if (e.intrinsics.fx <= 0 || e.intrinsics.fy <= 0) in.fail(kk + "fx", "focal lengths must be positive");
    e.T_base_camera = in.pose(in.at(f, "T_base_camera", key + ".T_base_camera"), key + ".T_base_camera");
    const json& v = in.at(f, "valid", key + ".valid");
    if (!v.is_array() || v.size() != 4) in.fail(key + ".valid", "must be [u0, v0, u1, v1]");
    const std::string vk = key + ".valid";
    e.valid = {in.integer(v[0], vk, 0, 8192), in.integer(v[1], vk, 0, 8192), in.integer(v[2], vk, 0, 8192), in.integer(v[3], vk, 0, 8192)};
    if (e.valid.u0 < 0 || e.valid.v0 < 0 || e.valid.u1 > e.intrinsics.width || e.valid.v1 > e.intrinsics.height || e.valid.empty())
      in.fail(key + ".valid", "must be a non-empty rectangle inside the image");
    e.joints.q = in.vector<7>(in.at(f, "q", key + ".q"), key + ".q");
    e.joints.gripper_width = in.number(in.at(f, "gripper_width", key + ".gripper_width"), key + ".gripper_width");
    // Each file's header and size now, not when the robot is moving.
    const Reader frame_in(e.file.string());
    std::ifstream frame_file(e.file, std::ios::binary);
    if (!frame_file) frame_in.fail("", "missing or unreadable");
    char head[16] = {};
    frame_file.read(head, sizeof head);
    std::error_code ec;
    const auto size = std::filesystem::file_size(e.file, ec);
    checkFrameHeader(frame_in, head, ec ? 0 : static_cast<size_t>(size), e.valid.width(), e.valid.height());
    r.frames_.push_back(e);
  }
  const json& hands = in.at(index, "hands", "hands");
  if (!hands.is_array()) in.fail("hands", "must be an array");
  last = -1e300;
  for (size_t i = 0; i < hands.size(); ++i) {
    const std::string key = "hands[" + std::to_string(i) + "]";
    const json& h = hands[i];
    RecordedHand rh;
    rh.hand.time = in.number(in.at(h, "time_s", key + ".time_s"), key + ".time_s");
    rh.available_s = in.number(in.at(h, "available_s", key + ".available_s"), key + ".available_s");
    if (rh.available_s < last) in.fail(key + ".available_s", "hands must be in the order they became available");
    if (rh.available_s < rh.hand.time) in.fail(key + ".available_s", "before the hand's capture time");
    last = rh.available_s;
    const json& tracked = in.at(h, "tracked", key + ".tracked");
    if (!tracked.is_boolean()) in.fail(key + ".tracked", "must be true or false");
    rh.hand.tracked = tracked.get<bool>();
    rh.hand.p_base_hand = in.vector<3>(in.at(h, "palm", key + ".palm"), key + ".palm");
    rh.hand.p_base_wrist = in.optionalVector(h, "wrist", key + ".wrist");
    rh.hand.p_base_elbow = in.optionalVector(h, "elbow", key + ".elbow");
    rh.hand.p_base_handtip = in.optionalVector(h, "handtip", key + ".handtip");
    rh.hand.p_base_thumb = in.optionalVector(h, "thumb", key + ".thumb");
    r.hands_.push_back(rh);
  }
  return r;
}

void FrameRecording::readFrame(int i, CapturedFrame& out) const {
  const Entry& e = frames_.at(i);
  const Reader in(e.file.string());
  std::ifstream file(e.file, std::ios::binary);
  if (!file) in.fail("", "missing or unreadable");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t w = e.valid.width(), h = e.valid.height();
  checkFrameHeader(in, bytes.data(), bytes.size(), w, h);

  RgbdFrame& f = out.frame;
  f.intrinsics = e.intrinsics;
  f.T_base_camera = e.T_base_camera;
  f.time = e.time;
  f.valid = e.valid;
  const size_t n = static_cast<size_t>(e.intrinsics.width) * e.intrinsics.height;
  f.rgb.assign(3 * n, 0);
  f.depth.assign(n, 0.0f);
  f.segmentation.clear();
  const char* rgb = &bytes[16];
  const char* depth = rgb + 3 * w * h;
  for (size_t row = 0; row < h; ++row) {
    const int v = e.valid.v0 + static_cast<int>(row);
    std::memcpy(&f.rgb[3 * static_cast<size_t>(f.index(e.valid.u0, v))], rgb + 3 * w * row, 3 * w);
    std::memcpy(&f.depth[f.index(e.valid.u0, v)], depth + sizeof(float) * w * row, sizeof(float) * w);
  }
  for (float& d : f.depth)
    if (!std::isfinite(d) || d < 0) d = 0;  // as a camera driver reports a pixel it could not measure: no return
  out.joints = e.joints;
}

bool ReplayFrameSource::poll(double t, CapturedFrame& out) {
  int newest = -1;
  while (next_ < recording_.frames() && recording_.frameTime(next_) <= t) newest = next_++;
  if (newest < 0) return false;
  recording_.readFrame(newest, out);
  return true;
}

bool ReplayFrameSource::ended(double t) const {
  return next_ >= recording_.frames() && (recording_.frames() == 0 || recording_.frameTime(recording_.frames() - 1) <= t);
}

bool ReplayHandTracks::poll(double t, HandObservation& out) {
  if (next_ >= hands_.size() || hands_[next_].available_s > t) return false;
  out = hands_[next_++].hand;
  return true;
}

}  // namespace handover
