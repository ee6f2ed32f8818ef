#pragma once
// Finds a lost robot again from the motes it has mapped: a Monte-Carlo localisation over (x, y, theta) against
// the map as it stands (the motes held fixed at their estimates, their uncertainty widening each packet's
// likelihood), started when the robot is declared lost (pose_consistency_monitor.hpp).
//
//   RobotRelocaliser r(config, bounds);
//   r.start(rng);                                  // particles uniform over the environment and the heading
//   r.predict(increment);                          // every odometry increment while lost
//   r.observe(log_likelihood_of_a_robot_position, rng);   // every packet of a mapped mote
//   r.observe_heading(heading, sigma, rng);        // every heading fix
//   r.observe_pose(mote, log_likelihood_of_a_robot_pose, rng);   // every camera fix of a mapped mote's object
//   if (r.found()) pose = r.estimate();
//
// Why a particle filter and not the EKF's own update: the pose can be anywhere (a kidnapping carries the robot
// through walls), ranges alone are ambiguous (a circle per mote, mirror images of a straight drive), and the
// heading is only known modulo the compass's quarter turn; a single Gaussian cannot hold that. uniform_share of
// each resampling is drawn anew over the environment, so a cloud that settled on a wrong place still finds
// the right one (as PAPER.md's mote filter does).
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/ports/odometry.hpp"
#include "core/slam/environment_bounds.hpp"
#include "core/slam/relocalisation_config.hpp"

namespace smartobj::core::slam {

struct RelocalisedPose {
  common::Pose2D pose;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();  // the heading's: within its dominant mode; no cross terms
  double heading_share = 0.0;  // of the cloud's weight, in the heading's dominant quarter turn
};

class RobotRelocaliser {
 public:
  RobotRelocaliser(const RelocalisationConfig& config, const EnvironmentBounds& bounds);

  void start(common::Rng& rng);
  void predict(const ports::OdometryIncrement& u);
  // One packet: the log-likelihood of its reading were the robot at a position (the caller knows the sensor,
  // the mote and the walls). `mote` counts the distinct motes heard.
  void observe(int mote, const std::function<double(const Eigen::Vector2d&)>& log_likelihood, common::Rng& rng);
  void observe_heading(double heading_rad, double sigma_rad, common::Rng& rng);
  // A measurement of the whole pose (a camera's range and bearing to a mapped mote's object: the bearing fixes
  // the heading absolutely, which the compass, modulo a quarter turn, cannot).
  void observe_pose(int mote, const std::function<double(const common::Pose2D&)>& log_likelihood, common::Rng& rng);

  // Converged (converged_now) on each of the last found_updates measurements: one update's cloud can look
  // sharp by chance (a resampling that kept copies of few particles) or settle on a mirror image the next
  // packets refute.
  bool found() const { return streak_ >= config_.found_updates; }
  // The cloud's weighted mean and covariance of the position, and the circular mean and variance of the heading
  // within its dominant quarter turn; its fresh uniform particles left out.
  RelocalisedPose estimate() const;
  int packets() const { return packets_; }

 private:
  struct Particle {
    common::Pose2D pose;
    double log_weight = 0.0;
    // Drawn uniformly and not weighed by a measurement yet: left out of the estimate, where 5 % of the particles
    // spread over the whole environment would hide a converged cloud.
    bool fresh = false;
  };
  // The odometry since the particles last moved, applied to each with noise before a measurement weighs them.
  void move_particles(common::Rng& rng);
  void normalise_and_resample(common::Rng& rng);
  // After each measurement: whether the cloud is converged now (sigmas and heading share under the found_*
  // settings, enough packets from enough motes), counted into streak_.
  bool converged_now() const;
  void count_convergence() { streak_ = converged_now() ? streak_ + 1 : 0; }
  Particle uniform_particle(common::Rng& rng) const;

  RelocalisationConfig config_;
  EnvironmentBounds bounds_;
  std::vector<Particle> particles_;
  common::Pose2D pending_;           // accumulated odometry, in the frame of the pose it started from
  double pending_distance_m_ = 0.0;  // |distance| and |turn| summed over those increments
  double pending_turn_rad_ = 0.0;
  int packets_ = 0;
  std::vector<int> motes_heard_;
  int streak_ = 0;  // consecutive measurements after which the cloud was converged
};

}  // namespace smartobj::core::slam
