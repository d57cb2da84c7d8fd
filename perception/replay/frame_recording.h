#pragma once
// A folder of recorded camera frames, as `handover run --record-frames DIR` writes it and
// `handover robot --frames DIR` plays it back: every frame the vision stack saw, with its capture time,
// calibration and the robot's joints then, and every body-tracking output with the time it became
// available. Layout:
//
//   DIR/index.json          format, the known scene (table box, camera), per frame its file, time_s,
//                           intrinsics, T_base_camera, the valid pixels, q and gripper_width; the hands
//   DIR/frames/NNNNNN.rgbd  the valid pixels only: "RGBD" u32 version u32 width u32 height, then the rows
//                           of RGB (3 bytes each), then of depth (float32 metres, 0 = no return),
//                           little-endian; exact, unlike 16-bit PNG millimetres, so a replay sees the
//                           very depths the simulated episode's vision stack saw (a negative or
//                           non-finite depth reads as no return)
//
// The index is written last (writeWhole): a folder without one is an unfinished recording.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "controller/collision/obstacles.h"
#include "perception/frame_source.h"

namespace handover {

// What is known of the scene before the handover (the program's PipelineScene).
struct RecordedScene {
  std::optional<BoxObstacle> table;
  std::optional<Eigen::Vector3d> camera;  // the body tracker's camera origin (occlusion cost)
};

struct RecordedHand {
  HandObservation hand;
  double available_s = 0;  // when the pipeline received it (its capture time plus the tracker's latency)
};

class FrameRecorder {
 public:
  // Writes into `dir` (created; a recording there before is replaced when finish() writes the index).
  // Throws OutputError if the folder cannot be written.
  explicit FrameRecorder(const std::filesystem::path& dir);
  // Writes the frame's valid pixels now; `frame.valid` empty means the whole image.
  void addFrame(const RgbdFrame& frame, const FrameJoints& joints);
  void addHand(const HandObservation& hand, double available_s);
  // Writes the index; `source` describes what was recorded (scenario, method, seed, program).
  void finish(const RecordedScene& scene, const std::string& source);
  int frames() const { return static_cast<int>(frames_.size()); }

 private:
  struct Entry {
    std::string file;
    double time;
    CameraIntrinsics intrinsics;
    Pose T_base_camera;
    PixelRect valid;
    FrameJoints joints;
  };
  std::filesystem::path dir_;
  std::vector<Entry> frames_;
  std::vector<RecordedHand> hands_;
  std::vector<char> buffer_;
};

// A recording read back: throws InputError naming the file, the key and the reason for a missing
// index, a malformed or inconsistent entry, or a frame file that does not match its entry.
class FrameRecording {
 public:
  static FrameRecording load(const std::filesystem::path& dir);

  const RecordedScene& scene() const { return scene_; }
  const std::string& source() const { return source_; }
  int frames() const { return static_cast<int>(frames_.size()); }
  double frameTime(int i) const { return frames_[i].time; }
  // Frame i at full size (no return outside its valid pixels), its joints, from its file.
  void readFrame(int i, CapturedFrame& out) const;
  const std::vector<RecordedHand>& hands() const { return hands_; }

 private:
  struct Entry {
    std::filesystem::path file;
    double time = 0;
    CameraIntrinsics intrinsics;
    Pose T_base_camera = Pose::Identity();
    PixelRect valid;
    FrameJoints joints;
  };
  std::filesystem::path dir_;
  RecordedScene scene_;
  std::string source_;
  std::vector<Entry> frames_;
  std::vector<RecordedHand> hands_;
};

// Plays a recording back on the robot's clock (recording time 0 = the program's start).
class ReplayFrameSource final : public FrameSource {
 public:
  explicit ReplayFrameSource(const FrameRecording& recording) : recording_(recording) {}
  bool poll(double t, CapturedFrame& out) override;
  bool ended(double t) const override;

 private:
  const FrameRecording& recording_;
  int next_ = 0;
};

class ReplayHandTracks final : public HandTrackSource {
 public:
  explicit ReplayHandTracks(const FrameRecording& recording) : hands_(recording.hands()) {}
  bool poll(double t, HandObservation& out) override;

 private:
  const std::vector<RecordedHand>& hands_;
  size_t next_ = 0;
};

}  // namespace handover
