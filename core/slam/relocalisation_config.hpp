#pragma once
// The settings of the robot's own re-localisation (RangeOnlySlamConfig::relocalisation): when the robot is
// declared lost (pose_consistency_monitor.hpp) and how it is found again from the mapped motes
// (robot_relocaliser.hpp).
#include <numbers>

#include "core/common/config_fields.hpp"

namespace smartobj::core::slam {

struct RelocalisationConfig {
  bool enabled = true;
  // The detector. Every mapped mote's innovations of the last window_s, at most window_packets packets' worth
  // of the newest, are averaged as the innovation monitor
  // does (information-weighted, the estimate's own uncertainty counted once); a mote is judged once it holds
  // min_mote_packets packets' worth, its chi^2(1) statistic counted up to mote_cap. The robot is lost when at
  // least min_motes motes are judged and the sum over all but the largest exceeds the chi^2 quantile of one
  // degree of freedom fewer at false_alarm. Why a joint test without the worst mote: one mote that joined on the
  // wrong mode is biased alone and is the innovation monitor's to re-initialise (left out, it cannot declare
  // the robot lost, and the cap keeps two such from doing it easily); a wrong robot
  // pose biases every mote it hears a little, which no one mote's test sees soon, and re-initialising them
  // one by one (the seed-21 "mass re-initialisation") throws away a map that is right.
  double window_s = 60.0;
  double window_packets = 5.0;
  double min_mote_packets = 1.0;
  double mote_cap = 9.0;           // chi^2(1): 3 sigma
  int min_motes = 3;
  double false_alarm = 1e-3;
  // A mote still initialising counts as mapped for the detector and the search once its likelihood grid
  // (RingParticleFilter::posterior_mode) holds at least placed_mass of its posterior in one cluster whose sigma
  // is under placed_sigma_m. Why: in the office no mote joins the EKF before 80 s, while the grids hold every
  // packet from where the robot really was; a robot carried off or slipping in its first minutes is found
  // against them, and its later packets are then not what drags the map.
  double placed_sigma_m = 0.75;
  double placed_mass = 0.9;
  // The search (a Monte-Carlo localisation against the mapped motes, from the moment the robot is declared
  // lost): particles drawn uniformly over the environment and the heading, moved by the odometry with
  // motion_noise_fraction of each increment as sigma, weighed by every packet of a mapped mote and every heading
  // fix; uniform_share of them drawn anew at each resampling (the kidnapped-robot particles of PAPER.md 3.2).
  int particles = 4000;
  double uniform_share = 0.05;
  double motion_noise_fraction = 0.1;
  double outlier_probability = 0.05;
  // A heading fix is used modulo this (0: as it is): the floor compass reads the heading modulo a quarter turn
  // and resolves it against the estimate, which is what is wrong when the robot is lost.
  double heading_fix_modulo_rad = std::numbers::pi / 2;
  // Found when the cloud's position sigma (its covariance's largest axis) and its heading's sigma (within the
  // dominant quarter turn, which holds at least found_heading_share of the weight) are below these after at least min_packets packets from at least min_motes motes; given up (the pose kept lost) never.
  double found_sigma_m = 0.75;
  double found_heading_sigma_rad = 0.35;
  double found_heading_share = 0.5;  // of the cloud's weight in the heading's dominant quarter turn
  int min_packets = 20;
  // ... and all of that on found_updates measurements in a row.
  int found_updates = 1;
  // A pose found is not judged by the detector for rearm_s: the EKF, given the found pose with the cloud's
  // covariance, needs the next packets to pull it onto the map; judged at once, the innovations of that
  // pull-in would declare it lost again.
  double rearm_s = 0.0;

  // The heading alone, while the robot is not lost: heading_reset_fixes heading fixes in a row that the EKF's gate
  // refused, of one sign, each at least heading_reset_min_rad and within heading_reset_agreement_rad of each
  // other, say that the heading is wrong and not the compass (a turn the odometry over-counted: on a floor where
  // the wheels slip 20 %, a 110 degree sweep is counted 22 degrees too far). The heading's variance is then
  // widened by the innovation squared and the fix applied: the estimate comes back to the compass, which the
  // gate would refuse for ever, before it passes 45 degrees, where the compass (read modulo a quarter turn)
  // would resolve it a quarter turn wrong. Two fixes and 20 degrees: turning on the spot at 0.5 rad/s with a
  // fix every 1.25 s, the error of a 20 % slip grows by 8 degrees a fix. 0: off.
  int heading_reset_fixes = 2;
  double heading_reset_agreement_rad = 0.35;
  double heading_reset_min_rad = 0.15;

  static constexpr const char* kDefinedIn = "core/slam/relocalisation_config.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.enabled, {"enabled", "", {}, "the robot is declared lost when many mapped motes disagree with its pose at once, and found again from them"});
    v.field(c.window_s, {"window_s", "s", Range::between(1, 3600), "each mapped mote's recent innovations the detector averages"});
    v.field(c.window_packets, {"window_packets", "", Range::between(0.01, 1e6), "at most this many packets' worth of a mote's newest innovations"});
    v.field(c.min_mote_packets, {"min_mote_packets", "", Range::between(0.01, 1e6), "packets' worth in a mote's window before it is judged"});
    v.field(c.mote_cap, {"mote_cap", "", Range::between(0.1, 1e6), "a mote's chi-square(1) statistic counts at most this in the joint test"});
    v.field(c.min_motes, {"min_motes", "", Range::between(2, 1000), "motes judged at once before the robot can be lost (also: heard by the search before it is found)"});
    v.field(c.false_alarm, {"false_alarm", "", Range::between(1e-12, 0.1), "the joint test's false-alarm probability per verdict"});
    v.field(c.placed_sigma_m, {"placed_sigma_m", "m", Range::between(0.01, 100), "a mote still initialising counts as mapped when its grid's posterior cluster has a sigma under this"});
    v.field(c.placed_mass, {"placed_mass", "", Range::between(0, 1), "and holds at least this share of the posterior"});
    v.field(c.particles, {"particles", "", Range::between(100, 1'000'000), "particles of the pose search"});
    v.field(c.uniform_share, {"uniform_share", "", Range::between(0, 0.5), "share of particles drawn anew, uniformly, at each resampling"});
    v.field(c.motion_noise_fraction, {"motion_noise_fraction", "", Range::between(0, 1), "sigma of a particle's motion as a fraction of the odometry increment"});
    v.field(c.outlier_probability, {"outlier_probability", "", Range::between(0, 0.5), "floor of a packet's likelihood in the pose search"});
    v.field(c.heading_fix_modulo_rad, {"heading_fix_modulo", "rad", Range::between(0, 6.2832), "a heading fix weighs the search modulo this (0: as it is)"});
    v.field(c.found_sigma_m, {"found_sigma_m", "m", Range::between(0.01, 100), "the pose is found when the cloud's position sigma is below this"});
    v.field(c.found_heading_sigma_rad, {"found_heading_sigma", "rad", Range::between(0.001, 3.1416), "and its heading sigma below this"});
    v.field(c.found_heading_share, {"found_heading_share", "", Range::between(0.25, 1), "and that heading's quarter turn holds at least this share of the cloud"});
    v.field(c.min_packets, {"min_packets", "", Range::between(1, 1e6), "packets of mapped motes the search weighs before it may be found"});
    v.field(c.found_updates, {"found_updates", "", Range::between(1, 1e6), "measurements in a row after which the cloud must be converged before it is found"});
    v.field(c.heading_reset_fixes, {"heading_reset_fixes", "", Range::between(0, 1000), "heading fixes in a row refused by the gate, agreeing, before the heading is widened to take them (0: never)"});
    v.field(c.heading_reset_agreement_rad, {"heading_reset_agreement", "rad", Range::between(0.001, 1), "the spread of their innovations at most this"});
    v.field(c.heading_reset_min_rad, {"heading_reset_min", "rad", Range::between(0, 0.7854), "and each innovation at least this"});
    v.field(c.rearm_s, {"rearm_s", "s", Range::between(0, 3600), "after a pose is found, the detector does not judge it for this long"});
  }
};

}  // namespace smartobj::core::slam
