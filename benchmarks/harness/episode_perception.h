#pragma once
// Where an episode's perception comes from, run at the modules' rates inside the episode loop with their
// latencies: the oracle (simulator truth plus noise) or the vision stack on rendered RGBD frames.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"
#include "controller/pipeline/handover_pipeline.h"
#include "perception/replay/frame_recording.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {

// One body-tracking output, as measured against the truth (for the tracking metrics).
struct TrackingSample {
  long tick = 0;
  bool tracked = false;
  double error_m = 0;  // reported palm to true palm, when tracked
};

// One segmented frame measured against the renderer's masks.
struct SegmentationSample {
  long tick = 0;
  double hand_iou = 0, object_iou = 0;
};

class EpisodePerception {
 public:
  virtual ~EpisodePerception() = default;
  // Runs the modules due at tick k (the robot's state just read) and hands the pipeline every output
  // whose latency has passed by now.
  virtual void tick(long k, const RobotState& state, HandoverPipeline& pipeline) = 0;
  // Wall-clock ms per call of each of its modules.
  virtual const std::map<std::string, std::vector<double>>& computeTimes() const = 0;
  // Every body-tracking output so far.
  virtual const std::vector<TrackingSample>& tracking() const = 0;
  // Segmentation against the renderer's masks, when measured (vision only).
  virtual std::vector<SegmentationSample> segmentation() const { return {}; }
};

// The perception the configuration names (episode.perception: vision | oracle); the seeds derive from
// the episode's. `world` and `robot` (and `recorder`) must outlive it. Vision hands `recorder` every
// frame it segments and every body-tracking output it delivers.
std::unique_ptr<EpisodePerception> makeEpisodePerception(const EpisodeConfig& config, HandoverWorld& world, SimRobot& robot,
                                                         const std::string& camera_name, uint64_t tracker_seed,
                                                         uint64_t grasp_seed, bool measure_segmentation = false,
                                                         FrameRecorder* recorder = nullptr);

}  // namespace handover
