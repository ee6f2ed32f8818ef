#include "bench/slam/mrpt_rbpf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <Eigen/Eigenvalues>
#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/CBeaconMap.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationBeaconRanges.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPoint3D.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMetricMapBuilderRBPF.h>

namespace smartobj::bench::slam {

namespace {

// The odometry between two packets: the increments composed in the frame of the first one's start, with the
// covariance this project's motion model propagates over them (first order, as its EKF does).
class OdometrySegment {
 public:
  void add(const core::slam::MotionNoise& noise, double d, double dtheta) {
    const core::slam::MotionJacobians j = core::slam::motion_jacobians(pose_, d, dtheta);
    cov_ = j.f_x * cov_ * j.f_x.transpose() + j.f_u * core::slam::odometry_noise(noise, d, dtheta) * j.f_u.transpose();
    pose_ = core::slam::apply_odometry(pose_, d, dtheta);
  }
  // As MRPT's 2D action; an empty segment (two packets at one time) gets the model's floors.
  mrpt::obs::CActionRobotMovement2D action(const core::slam::MotionNoise& noise) const {
    mrpt::math::CMatrixDouble33 c;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) c(r, k) = cov_(r, k);
    c(0, 0) += noise.d_var_floor;
    c(1, 1) += noise.d_var_floor;
    c(2, 2) += noise.theta_var_floor;
    mrpt::obs::CActionRobotMovement2D act;
    act.estimationMethod = mrpt::obs::CActionRobotMovement2D::emOdometry;
    act.rawOdometryIncrementReading = mrpt::poses::CPose2D(pose_.x, pose_.y, pose_.theta);
    act.poseChange = mrpt::poses::CPosePDFGaussian::Create(act.rawOdometryIncrementReading, c);
    return act;
  }

 private:
  core::common::Pose2D pose_;
  Eigen::Matrix3d cov_ = Eigen::Matrix3d::Zero();
};

mrpt::maps::CBeaconMap::TInsertionOptions insertion_options(const MrptRbpfSettings& s) {
  mrpt::maps::CBeaconMap::TInsertionOptions o;
  o.insertAsMonteCarlo = s.monte_carlo;
  o.MC_numSamplesPerMeter = s.samples_per_metre;
  o.MC_maxStdToGauss = s.max_std_to_gauss_m;
  return o;
}

// The trap CBeaconMap's serialisation sets (mrpt_rbpf.hpp): every particle's map gets the configured options.
void apply_options(mrpt::maps::CMultiMetricMapPDF& pdf, const mrpt::maps::CBeaconMap::TInsertionOptions& insertion,
                   double range_sigma_m) {
  for (auto& p : pdf.m_particles) {
    auto map = p.d->mapTillNow.mapByClass<mrpt::maps::CBeaconMap>();
    map->insertionOptions = insertion;
    map->likelihoodOptions.rangeStd = range_sigma_m;
  }
}

}  // namespace

MrptRbpfResult run_mrpt_rbpf(const core::slam::ReplayLog& log, const MrptRbpfSettings& s) {
  mrpt::random::getRandomGenerator().randomize(static_cast<std::uint32_t>(s.seed ^ (s.seed >> 32)));
  mrpt::slam::CMetricMapBuilderRBPF::TConstructionOptions opts;
  opts.insertionLinDistance = 0.0f;  // every packet updates the filter and the map, as the project's filter does
  opts.insertionAngDistance = 0.0f;
  opts.localizeLinDistance = 0.0f;
  opts.localizeAngDistance = 0.0f;
  opts.verbosity_level = mrpt::system::LVL_ERROR;
  opts.PF_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  opts.PF_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
  opts.PF_options.adaptiveSampleSize = false;
  opts.PF_options.sampleSize = static_cast<unsigned>(s.particles);
  opts.PF_options.BETA = 0.5;
  mrpt::maps::CBeaconMap::TMapDefinition beacons;
  beacons.insertionOpts = insertion_options(s);
  opts.mapsInitializers.push_back(beacons);
  mrpt::slam::CMetricMapBuilderRBPF builder(opts);
  builder.setVerbosityLevel(mrpt::system::LVL_ERROR);
  const mrpt::poses::CPosePDFGaussian x0(mrpt::poses::CPose2D(s.start.x, s.start.y, s.start.theta));
  builder.initialize(mrpt::maps::CSimpleMap(), &x0);

  mrpt::bayes::CParticleFilter pf;
  pf.m_options = opts.PF_options;
  pf.setVerbosityLevel(mrpt::system::LVL_ERROR);
  MrptRbpfResult result;
  OdometrySegment segment;
  for (const auto& e : log.events) {
    std::uint16_t id = 0;
    double range = 0.0;
    if (const auto* u = std::get_if<core::ports::OdometryIncrement>(&e)) {
      segment.add(s.motion, u->delta_distance_m, u->delta_theta_rad);
      continue;
    } else if (const auto* r = std::get_if<core::slam::RangeRecord>(&e)) {
      id = r->mote_id, range = r->range_m;
    } else if (const auto* o = std::get_if<core::slam::RangeObservation>(&e)) {
      id = o->mote_id, range = o->range_m ? *o->range_m : s.path_loss.range_from_dbm(o->rssi_dbm);
    } else {
      continue;  // camera fixes, compass headings, exclusions: a beacon map has no use for them
    }
    mrpt::obs::CActionCollection acts;
    acts.insert(segment.action(s.motion));
    segment = OdometrySegment();
    auto obs = mrpt::obs::CObservationBeaconRanges::Create();
    obs->minSensorDistance = 0.0f;
    obs->maxSensorDistance = 1e4f;
    const double sigma = s.range_sigma(range);
    obs->stdError = static_cast<float>(sigma);
    mrpt::obs::CObservationBeaconRanges::TMeasurement m;
    m.beaconID = id;
    m.sensedDistance = static_cast<float>(range);
    obs->sensedData.push_back(m);
    mrpt::obs::CSensoryFrame sf;
    sf.insert(obs);
    // As CMetricMapBuilderRBPF::processActionObservation steps its particle set with zero insertion and
    // localisation distances (the filter, then the insertion into every particle's map), with the options
    // re-applied before each: resampling copies the maps between the two.
    const auto insertion = insertion_options(s);
    apply_options(builder.mapPDF, insertion, sigma);
    pf.executeOn(builder.mapPDF, &acts, &sf);
    apply_options(builder.mapPDF, insertion, sigma);
    builder.mapPDF.insertObservation(sf);
    for (auto& p : builder.mapPDF.m_particles) p.d->mapTillNow.auxParticleFilterCleanUp();
    ++result.steps;
  }
  const mrpt::poses::CPose3D end = builder.getCurrentPoseEstimation()->getMeanVal();
  result.final_pose = {end.x(), end.y(), end.yaw()};
  const auto* best = builder.getCurrentlyBuiltMetricMap();
  const auto map = best->mapByClass<mrpt::maps::CBeaconMap>();
  for (const auto& b : *map) {
    const auto [cov, mean] = b.getCovarianceAndMean();
    const double half_sum = 0.5 * (cov(0, 0) + cov(1, 1)), half_diff = 0.5 * (cov(0, 0) - cov(1, 1));
    const double max_var = half_sum + std::sqrt(half_diff * half_diff + cov(0, 1) * cov(0, 1));  // of the x-y block
    result.beacons[static_cast<std::uint16_t>(b.m_ID)] = {{mean.x(), mean.y()}, std::sqrt(std::max(0.0, max_var))};
  }
  return result;
}

}  // namespace smartobj::bench::slam
