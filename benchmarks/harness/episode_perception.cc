#include "benchmarks/harness/episode_perception.h"

#include <cmath>

#include "benchmarks/harness/delayed_queue.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/scoped_timer.h"
#include "controller/kinematics/kinematic_chain.h"
#include "perception/vision/hand_region.h"
#include "perception/vision/vision_stack.h"
#include "sim/mujoco/ground_truth_masks.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/sensors/skeleton_tracker.h"

namespace handover {
namespace {

long ticksOf(double seconds, double period) { return std::lround(seconds / period); }

// m the hand may move between the tracker's last report and a frame (a reach at 0.6 m/s for 0.1 s).
constexpr double kHandMotionMargin = 0.06;

// Module timing: a rate and a latency in robot periods.
struct Schedule {
  long every = 1, latency = 0;
  Schedule(const ModuleRate& m, double dt) : every(std::max(1L, ticksOf(1 / m.rate_hz, dt))), latency(ticksOf(m.latency_s, dt)) {}
  bool due(long k) const { return k % every == 0; }
};

// Simulator truth with seeded noise.
class OracleEpisodePerception final : public EpisodePerception {
 public:
  OracleEpisodePerception(const EpisodeConfig& c, HandoverWorld& world, double dt, uint64_t tracker_seed, uint64_t grasp_seed)
      : grasps_(world, c.oracle, grasp_seed),
        tracker_(world, c.tracker_noise, tracker_seed),
        world_(world),
        tracking_(c.body_tracking, dt),
        generation_(c.grasp_generation, dt),
        ms_tracking_(ms_["body_tracking"]),
        ms_grasps_(ms_["grasp_generation"]) {}

  void tick(long k, const RobotState& state, HandoverPipeline& pipeline) override {
    const double t = state.time;
    if (tracking_.due(k)) {
      ScopedTimer timer(ms_tracking_);
      const HandObservation o = tracker_.observe(t);
      hand_queue_.push(k + tracking_.latency, o);
      samples_.push_back({k, true, (o.p_base_hand - world_.human().palmPose().translation()).norm()});
    }
    if (generation_.due(k)) {
      ScopedTimer timer(ms_grasps_);
      grasp_queue_.push(k + generation_.latency, grasps_.generate(t));
    }
    HandObservation hand;
    while (hand_queue_.pop(k, hand)) pipeline.onHand(hand);
    std::vector<GraspCandidate> grasps;
    while (grasp_queue_.pop(k, grasps)) pipeline.onGrasps(t, grasps);
  }
  const std::map<std::string, std::vector<double>>& computeTimes() const override { return ms_; }
  const std::vector<TrackingSample>& tracking() const override { return samples_; }

 private:
  OracleGraspSource grasps_;
  OracleHandTracker tracker_;
  HandoverWorld& world_;
  Schedule tracking_, generation_;
  std::map<std::string, std::vector<double>> ms_;
  std::vector<double>& ms_tracking_;
  std::vector<double>& ms_grasps_;
  DelayedQueue<HandObservation> hand_queue_;
  DelayedQueue<std::vector<GraspCandidate>> grasp_queue_;
  std::vector<TrackingSample> samples_;
};

// The vision stack on frames rendered by the scene's RGBD camera: the simulated body tracker sees the
// latest depth frame; segmentation cuts each frame around the latest tracked hand; grasp generation runs
// on the latest segmentation that is ready.
class VisionEpisodePerception final : public EpisodePerception {
 public:
  VisionEpisodePerception(const EpisodeConfig& c, HandoverWorld& world, SimRobot& robot, const std::string& camera,
                          const UrdfModel& urdf, const std::vector<std::string>& joints, uint64_t tracker_seed, bool measure,
                          FrameRecorder* recorder)
      : world_(world),
        robot_(robot),
        camera_(world.world(), camera, c.camera_width, c.camera_height, RenderOptions{measure, false}),
        measure_(measure),
        tracker_(world, c.skeleton, tracker_seed),
        vision_(c.vision, urdf, joints),
        tracking_(c.body_tracking, robot.period()),
        segmentation_(c.segmentation, robot.period()),
        generation_(c.grasp_generation, robot.period()),
        ms_render_(ms_["render"]),
        ms_tracking_(ms_["body_tracking"]),
        ms_segmentation_(ms_["segmentation"]),
        ms_cloud_(ms_["point_cloud"]),
        ms_grasps_(ms_["grasp_generation"]),
        region_(c.vision.segmentation.region),
        recorder_(recorder) {}

  void tick(long k, const RobotState& state, HandoverPipeline& pipeline) override {
    const double t = state.time;
    if (segmentation_.due(k)) {
      // Only the region the segmentation will read, around the last tracked hand (plus its possible
      // motion since); the whole image while no hand is tracked.
      ScopedTimer timer(ms_render_);
      const PixelRect all{0, 0, camera_.intrinsics().width, camera_.intrinsics().height};
      camera_.capture(frame_, latest_hand_.tracked ? handRegionRect(region_, latest_hand_, camera_.intrinsics(), camera_.cameraPose(),
                                                                    kHandMotionMargin)
                                                   : all);
    }
    if (tracking_.due(k)) {
      ScopedTimer timer(ms_tracking_);
      const HandObservation o = tracker_.observe(t, frame_.depth.empty() ? nullptr : &frame_);
      hand_queue_.push(k + tracking_.latency, o);
      samples_.push_back({k, o.tracked, o.tracked ? (o.p_base_hand - tracker_.lastTruth()).norm() : 0.0});
    }
    HandObservation hand;
    while (hand_queue_.pop(k, hand)) {
      pipeline.onHand(hand);
      if (recorder_) recorder_->addHand(hand, t);
      if (hand.time > latest_hand_.time) latest_hand_ = hand;
    }
    if (segmentation_.due(k)) {
      auto segmented = std::make_shared<SegmentedFrame>();
      const double width = robot_.readOnce().width;
      if (recorder_) recorder_->addFrame(frame_, {state.q, width});
      vision_.segment(frame_, state.q, width, latest_hand_, *segmented);
      ms_segmentation_.push_back(vision_.lastTimings().segmentation);
      if (measure_ && latest_hand_.tracked) {
        const GroundTruthMasks truth = groundTruthMasks(world_.world(), frame_);
        if (truth.hand_pixels + truth.object_pixels > 0)
          measured_.push_back({k, maskIou(segmented->segmentation.hand_mask, truth.hand),
                               maskIou(segmented->segmentation.object_mask, truth.object)});
      }
      segmented_queue_.push(k + segmentation_.latency, std::move(segmented));
    }
    std::shared_ptr<SegmentedFrame> ready;
    while (segmented_queue_.pop(k, ready)) latest_segmented_ = std::move(ready);
    if (generation_.due(k) && latest_segmented_) {
      grasp_queue_.push(k + generation_.latency, vision_.grasps(*latest_segmented_));
      ms_cloud_.push_back(vision_.lastTimings().cloud);
      ms_grasps_.push_back(vision_.lastTimings().grasps);
      latest_segmented_.reset();  // each segmentation feeds grasp generation once
    }
    std::vector<GraspCandidate> grasps;
    while (grasp_queue_.pop(k, grasps)) pipeline.onGrasps(t, grasps);
  }
  const std::map<std::string, std::vector<double>>& computeTimes() const override { return ms_; }
  const std::vector<TrackingSample>& tracking() const override { return samples_; }
  std::vector<SegmentationSample> segmentation() const override { return measured_; }

 private:
  HandoverWorld& world_;
  SimRobot& robot_;
  RgbdCamera camera_;
  bool measure_;
  std::vector<SegmentationSample> measured_;
  SkeletonTracker tracker_;
  VisionStack vision_;
  Schedule tracking_, segmentation_, generation_;
  std::map<std::string, std::vector<double>> ms_;
  std::vector<double>&ms_render_, &ms_tracking_, &ms_segmentation_, &ms_cloud_, &ms_grasps_;
  RgbdFrame frame_;
  HandRegionConfig region_;
  FrameRecorder* recorder_;
  HandObservation latest_hand_;
  std::shared_ptr<SegmentedFrame> latest_segmented_;
  DelayedQueue<HandObservation> hand_queue_;
  DelayedQueue<std::shared_ptr<SegmentedFrame>> segmented_queue_;
  DelayedQueue<std::vector<GraspCandidate>> grasp_queue_;
  std::vector<TrackingSample> samples_;
};

}  // namespace

std::unique_ptr<EpisodePerception> makeEpisodePerception(const EpisodeConfig& config, HandoverWorld& world, SimRobot& robot,
                                                         const std::string& camera_name, uint64_t tracker_seed,
                                                         uint64_t grasp_seed, bool measure_segmentation,
                                                         FrameRecorder* recorder) {
  if (config.perception == "oracle")
    return std::make_unique<OracleEpisodePerception>(config, world, robot.period(), tracker_seed, grasp_seed);
  static const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(scenesDir()));
  static const std::vector<std::string> joints = [] {
    const auto names = KinematicChain::fromUrdf(urdf).jointNames();
    return std::vector<std::string>(names.begin(), names.end());
  }();
  return std::make_unique<VisionEpisodePerception>(config, world, robot, camera_name, urdf, joints, tracker_seed,
                                                   measure_segmentation, recorder);
}

}  // namespace handover
