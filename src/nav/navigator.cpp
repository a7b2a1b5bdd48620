#include "nav/navigator.hpp"

#include <algorithm>
#include <cmath>

#include "control/tango_controller.hpp"
#include "core/error.hpp"

namespace tango::nav {
namespace {

bool sameIntrinsics(const std::optional<Intrinsics>& a, const std::optional<Intrinsics>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->fx == b->fx && a->fy == b->fy && a->cx == b->cx && a->cy == b->cy && a->width == b->width &&
         a->height == b->height;
}

std::vector<control::SegmentCost> toControlSegments(const std::vector<topomap::SegmentCost>& in) {
  std::vector<control::SegmentCost> out;
  out.reserve(in.size());
  for (const auto& s : in) out.push_back({s.cost, s.centroid.x(), s.centroid.y()});
  return out;
}

}  // namespace

std::optional<double> medianDepth(const cv::Mat& depth, const cv::Mat& mask) {
  if (depth.empty() || mask.empty()) return std::nullopt;
  require(depth.type() == CV_32FC1 && mask.type() == CV_8UC1 && depth.size() == mask.size(),
          "median depth: expected float32 depth and a uint8 mask of one size");
  std::vector<float> values;
  for (int r = 0; r < depth.rows; ++r) {
    const float* d = depth.ptr<float>(r);
    const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < depth.cols; ++c)
      if (m[c] && d[c] > 0.f) values.push_back(d[c]);
  }
  if (values.empty()) return std::nullopt;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

Navigator::Navigator(NavigatorConfig config, std::shared_ptr<const NavMap> map, const NavGoal& goal,
                     NavContext context, std::optional<int> start_image)
    : config_(std::move(config)), map_(std::move(map)), context_(std::move(context)) {
  config_.validate();
  perception_ = context_.perception;
  if (!perception_)
    perception_ = std::make_shared<const NavPerception>(
        config_.perception, perception::PerceptionContext{config_.camera, context_.categories, std::nullopt});
  intrinsics_ = Intrinsics::fromConfig(config_.camera);
  controller_ = makeLocalController(config_, control::controllerIntrinsics(config_.camera, config_.tango.reference_compat));
  recovery_ = LostRecovery(config_.lost_recovery);
  setGoal(goal, start_image);
}

void Navigator::setGoal(const NavGoal& goal, std::optional<int> start_image) {
  std::optional<ResolvedGoal> resolved;
  if (map_) resolved = resolveGoal(map_->map(), goal, context_.categories);
  source_ = makeGoalSource(config_, {map_.get(), context_.categories, context_.geodesic}, goal, start_image);
  goal_ = goal;
  resolved_ = resolved;
  controller_->reset();
  recovery_.reset();
  last_timestamp_s_.reset();
}

void Navigator::reset(std::optional<int> start_image) {
  source_->reset(start_image);
  controller_->reset();
  recovery_.reset();
  last_timestamp_s_.reset();
}

double Navigator::stepTime(const std::optional<double>& timestamp_s) {
  if (!timestamp_s) return config_.tango.time_delta_s;
  require(std::isfinite(*timestamp_s), "navigator frame: timestamp {}: expected finite seconds", *timestamp_s);
  double dt = config_.tango.time_delta_s;
  if (last_timestamp_s_) {
    require(*timestamp_s > *last_timestamp_s_, "navigator frame: timestamp {} s is not after the previous frame's {} s",
            *timestamp_s, *last_timestamp_s_);
    dt = *timestamp_s - *last_timestamp_s_;
  }
  return dt;
}

void Navigator::useCamera(const std::optional<Intrinsics>& intrinsics) {
  if (sameIntrinsics(intrinsics, frame_intrinsics_)) return;
  // Another camera: back-ends for its size and calibration, the controller's rays.
  if (intrinsics) {
    perception_ = std::make_shared<const NavPerception>(
        config_.perception,
        perception::PerceptionContext{cameraWithIntrinsics(config_.camera, *intrinsics), context_.categories,
                                      *intrinsics});
    controller_->setIntrinsics(*intrinsics);
    intrinsics_ = *intrinsics;
  } else {
    perception_ = context_.perception
                      ? context_.perception
                      : std::make_shared<const NavPerception>(
                            config_.perception,
                            perception::PerceptionContext{config_.camera, context_.categories, std::nullopt});
    controller_->setIntrinsics(control::controllerIntrinsics(config_.camera, config_.tango.reference_compat));
    intrinsics_ = Intrinsics::fromConfig(config_.camera);
  }
  frame_intrinsics_ = intrinsics;
}

NavStep Navigator::step(const NavFrame& frame) {
  const Observation obs = frameObservation(frame);
  if (!frame.intrinsics)
    require(obs.rgb.cols == config_.camera.width && obs.rgb.rows == config_.camera.height,
            "navigator frame: image is {}x{} without intrinsics: expected the configured camera's {}x{} (or give "
            "the frame's intrinsics)",
            obs.rgb.cols, obs.rgb.rows, config_.camera.width, config_.camera.height);
  const double dt = stepTime(frame.timestamp_s);
  useCamera(frame.intrinsics);

  NavStep out;
  out.dt_s = dt;
  if (source_->needsSegments()) out.segments = perception_->segmenter().segment(obs);
  GoalStep goal =
      source_->step(GoalFrame{obs, out.segments, intrinsics_, config_.camera.height_m, frame.pose});
  out.depth = perception_->depth().depth(obs);
  out.traversable = perception_->traversability().traversable(obs, out.segments, out.depth);

  control::ControlInput input;
  input.depth = out.depth;
  input.traversable = out.traversable;
  input.goal_mask = goal.mask.costs;
  if (source_->pairsSteer())
    input.segments = toControlSegments(goal.mask.pairs);
  else
    input.instances = obs.instances;
  input.dt_s = dt;
  // Tracked views have goal costs but no map match: the recovery counts them as lost, so
  // tracking steers the first steps of a lost stretch and cannot postpone the turn.
  const bool unmatched = goal.status == LocalizationStatus::kLost || goal.status == LocalizationStatus::kTracked;
  if (const auto turn = recovery_.step(unmatched)) {
    out.control.command = *turn;
    out.control.acting = control::ActingController::kNone;
    out.control.reason = control::StepReason::kLostTurn;
  } else {
    out.control = controller_->step(input);
    recovery_.observe(unmatched, out.control.command);
  }

  out.displacement = out.control.command;
  out.velocity = velocityCommand(out.displacement, dt, config_.velocity);
  out.localization = goal.status;
  out.image = goal.image;
  out.confidence = goal.confidence;
  out.path_length = goal.path_length;
  out.goal_distance_m = medianDepth(out.depth, goal.goal_pixels);
  out.arrived = goal.at_goal_image && out.goal_distance_m && *out.goal_distance_m <= config_.arrive_distance_m;
  out.goal = std::move(goal.mask);
  if (frame.timestamp_s) last_timestamp_s_ = frame.timestamp_s;
  return out;
}

}  // namespace tango::nav
