// Monte Carlo accuracy of range-only SLAM: particle-filter vs trilateration initialisation,
// range vs dB update domain, against the Cramer-Rao bound. One CSV row per (scenario, sigma_dB, variant):
//   scenario,sigma_db,init,domain,runs,mean_error_m,rms_error_m,crlb_rms_m,diverged
// Errors are Euclidean, per mote, at the end of the run, over all motes of all runs (a mote still
// initialising is scored at its initialiser's current estimate). `diverged` counts mote estimates more
// than 5 m off at the end. crlb_rms_m is sqrt(mean CRLB^2) over the same motes, from the true robot
// positions of the packets actually received. --extended adds crlb_slam_rms_m, the bound with the robot
// path unknown too (the data's true odometry noise and shadowing correlation). Seeds are paired: every
// variant sees the same data and the same filter random stream (common random numbers), so differences
// between rows are the method's.
//
// --paper-checks turns off what this project added to the paper's initialisation test: the rival-mode
// check of the particle filter (ambiguity_margin) and the re-initialisation of biased motes.
// --odometry-bias S gives the filter a curvature bias state with prior sigma S rad/m (odometry_bias.hpp):
// the co-simulated sources' encoders have the scenario's unequal wheel radii.
// --track-shadowing N: the filter tracks each mote's shadowing as a state (correlated_shadowing.hpp) with N dB
// of independent per-packet noise; it applies to particle-filter initialisation in the dB domain only, the
// other rows keep the inflated variances of --decorrelation.
//
//   bench_slam_accuracy [--quick] [--runs N] [--extended] [--paper-checks] [--odometry-variance-scale K] [--sigma S] [--decorrelation D] [--odometry-bias S] [--track-shadowing NOISE_DB]
//                       [--scenario hall|office|office_open|yard_ranging|office_cosim|office_cosim_walls|office_mission]
// --jobs N runs N seeds at a time on threads (default: the machine's hardware threads); the output is the same
// for every N. --first-seed N: seeds N .. N + runs - 1 (default 0), to split a long batch across processes. --list-diverged names
// every mote more than 5 m off on stderr (source, sigma, variant, seed, mote, where it ended).
// --quick runs 4 seeds of every source but office_mission (a whole mission per seed), unless --scenario names it.
// --logs DIR replays the logs found in DIR and saves the ones it generates there (log_cache.hpp): the same data
// for two builds of the filter.
// --set KEY=VALUE sets any filter setting by its scenario name below `slam:` (the replay meta's key), after
// everything else, e.g. --set particle_filter.outlier_probability=0.01 (the likelihood floor, bench/slam/README.md
// "The likelihood floor stays at 0.05") or --set pending_from_grid=false (a mote still initialising reported at its
// particles' dominant cluster, the alternative measured against its likelihood grid's posterior mode).
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/config_text.hpp"
#include "core/common/did_you_mean.hpp"
#include "bench/slam/cosim_source.hpp"
#include "bench/slam/log_cache.hpp"
#include "bench/slam/parallel_runs.hpp"
#include "bench/slam/synthetic_source.hpp"
#include "core/slam/replay_run.hpp"
#include "sim/scoring/consistency.hpp"
#include "sim/scoring/crlb.hpp"
#include "sim/scoring/slam_crlb.hpp"

namespace {

using namespace smartobj;
using bench::slam::SlamDataSource;

core::slam::MotionNoise scaled(core::slam::MotionNoise n, double k) {
  n.d_var_per_m *= k;
  n.d_var_per_rad *= k;
  n.theta_var_per_rad *= k;
  n.theta_var_per_m *= k;
  return n;
}

// `odometry_variance_scale` scales the odometry noise variances of the synthetic sources (and so of the
// filter): 0.01 shows how close the estimator gets to the CRLB when the robot path is almost known.
std::vector<std::unique_ptr<SlamDataSource>> make_sources(double odometry_variance_scale) {
  std::vector<std::unique_ptr<SlamDataSource>> s;
  auto office_open = bench::slam::office_config();
  office_open.name = "office_open";  // same rooms and route, walls transparent: isolates the wall-loss mismatch
  office_open.wall_loss_db = 0.0;
  for (auto cfg : {bench::slam::hall_config(), bench::slam::office_config(), office_open}) {
    cfg.odometry_noise = scaled(cfg.odometry_noise, odometry_variance_scale);
    s.push_back(std::make_unique<bench::slam::SyntheticSource>(cfg));
  }
  // The co-simulated office: the real radio stack and walls, the Box2D robot and its encoders. Its
  // odometry noise is the scenario's own (the variance scale does not apply).
  // Ranges, not RSSI: run it with --set sensor.kind=gaussian_range (bench_range_sensors has its calibration); its
  // crlb columns are the RSSI bound's, and mean nothing for it.
  s.push_back(std::make_unique<bench::slam::SyntheticSource>(bench::slam::yard_ranging_config()));
  s.push_back(std::make_unique<bench::slam::CoSimSource>("office_cosim", "scenarios/office.yaml", false));
  // The same runs with the walls and their losses known to the filter (slam.wall_losses).
  s.push_back(std::make_unique<bench::slam::CoSimSource>("office_cosim_walls", "scenarios/office.yaml", true));
  // The whole office mission (explore, then visit every mote), walls known; the filters get its odometry, RSSI
  // and floor-compass headings, not its camera fixes. 10-30 s per run: --quick leaves it out unless named.
  s.push_back(std::make_unique<bench::slam::CoSimSource>("office_mission", "scenarios/office.yaml", true,
                                                         bench::slam::CoSimSource::Length::kMission));
  return s;
}

struct Accum {
  std::vector<double> errors;
  std::vector<double> crlb_sq;
  std::vector<double> crlb_corr_sq;  // the bound with the data's shadowing correlation
  std::vector<double> crlb_slam_sq;  // the bound with the robot path unknown too (slam_crlb.hpp)
  std::vector<double> mote_nees;
  std::vector<double> pose_nees;
  std::vector<double> init_times;
  int diverged = 0;
  int uninitialised = 0;
  int reinitialisations = 0;

  // Appends another batch's motes after this one's: merging seeds in seed order gives the serial loop's order,
  // so the means below are summed in the same order whatever --jobs is.
  void append(const Accum& o) {
    for (auto [to, from] : {std::pair{&errors, &o.errors}, {&crlb_sq, &o.crlb_sq}, {&crlb_corr_sq, &o.crlb_corr_sq},
                            {&crlb_slam_sq, &o.crlb_slam_sq}, {&mote_nees, &o.mote_nees}, {&pose_nees, &o.pose_nees},
                            {&init_times, &o.init_times}})
      to->insert(to->end(), from->begin(), from->end());
    diverged += o.diverged;
    uninitialised += o.uninitialised;
    reinitialisations += o.reinitialisations;
  }
};

using Variant = std::pair<int, int>;  // (index into kInits, index into kDomains)

// One seed's scores for every variant, and the lines --list-diverged prints for it.
struct SeedScores {
  std::map<Variant, Accum> acc;
  std::string diverged_lines;
};

// True robot position at each received packet, per mote (the truth pose at or before the packet).
std::map<std::uint16_t, std::vector<core::common::Point2D>> packet_positions(const core::slam::ReplayLog& log) {
  std::map<std::uint16_t, std::vector<core::common::Point2D>> out;
  std::size_t k = 0;
  for (const auto& e : log.events) {
    std::uint16_t id = 0;
    core::common::Time t;
    if (const auto* o = std::get_if<core::slam::RangeObservation>(&e)) id = o->mote_id, t = o->time;
    else if (const auto* r = std::get_if<core::slam::RangeRecord>(&e)) id = r->mote_id, t = r->time;
    else continue;
    while (k + 1 < log.truth_poses.size() && log.truth_poses[k + 1].time <= t) ++k;
    out[id].push_back({log.truth_poses[k].pose.x, log.truth_poses[k].pose.y});
  }
  return out;
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--quick] [--runs N] [--jobs N] [--extended] [--paper-checks] [--odometry-variance-scale K] [--sigma S] [--decorrelation D] [--odometry-bias S] [--track-shadowing NOISE_DB] [--set KEY=VALUE]... [--first-seed N] [--list-diverged] [--logs DIR] [--scenario hall|office|office_open|yard_ranging|office_cosim|office_cosim_walls|office_mission]\n", argv0);
  return 2;
}

// What the command line sets; the defaults are the benchmark bench/slam/README.md documents.
struct Options {
  int runs = 100;
  int jobs = bench::slam::default_jobs();
  bool quick = false;
  int first_seed = 0;           // seeds first_seed .. first_seed + runs - 1: split a long batch across processes
  bool list_diverged = false;   // name every mote more than 5 m off on stderr
  bool extended = false;
  bool paper_checks = false;
  double odo_scale = 1.0;
  double decorrelation_m = 0.0;
  double curvature_bias_sigma = 0.0;
  double tracked_noise_db = 0.0;  // > 0: the particle filter tracks the shadowing, this the per-packet noise
  std::vector<std::pair<std::string, std::string>> settings;  // --set KEY=VALUE, applied last, in order
  std::string only;
  std::string log_dir;  // non-empty: replay the logs found there, save the ones generated
  std::vector<double> sigmas = {2.0, 4.0, 6.0, 8.0};
};

// Parses argv into `o`; returns 0, or the exit code after printing what was wrong.
int parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      o.runs = 4;
      o.quick = true;
    } else if (std::strcmp(argv[i], "--paper-checks") == 0) {
      o.paper_checks = true;
    } else if (std::strcmp(argv[i], "--extended") == 0) {
      o.extended = true;
    } else if (std::strcmp(argv[i], "--list-diverged") == 0) {
      o.list_diverged = true;
    } else if ((std::strcmp(argv[i], "--runs") == 0 || std::strcmp(argv[i], "--first-seed") == 0 ||
                std::strcmp(argv[i], "--jobs") == 0) &&
               i + 1 < argc) {
      const bool is_seed = std::strcmp(argv[i], "--first-seed") == 0;
      const bool is_jobs = std::strcmp(argv[i], "--jobs") == 0;
      const long lowest = is_seed ? 0 : 1;
      const long highest = is_jobs ? 1024 : 100000;
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || argv[i][0] == '\0' || v < lowest || v > highest) {
        std::fprintf(stderr, "%s: expected an integer in %ld..%ld, got '%s'\n", argv[i - 1], lowest, highest, argv[i]);
        return 2;
      }
      (is_seed ? o.first_seed : is_jobs ? o.jobs : o.runs) = static_cast<int>(v);
    } else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      core::slam::RangeOnlySlamConfig probe;
      bool found = false;
      const auto error = eq == std::string::npos ? std::optional<std::string>("expected KEY=VALUE")
                                                 : core::config::set_field(probe, kv.substr(0, eq), kv.substr(eq + 1), found);
      if (error || !found) {
        std::string message = error ? *error : "unknown key '" + kv.substr(0, eq) + "'";
        if (!error) {
          if (const auto near = core::common::closest_match(kv.substr(0, eq), core::config::field_keys(probe)))
            message += " (did you mean '" + *near + "'?)";
        }
        std::fprintf(stderr, "--set %s: %s\n", kv.c_str(), message.c_str());
        return 2;
      }
      o.settings.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (std::strcmp(argv[i], "--scenario") == 0 && i + 1 < argc) {
      o.only = argv[++i];
    } else if (std::strcmp(argv[i], "--logs") == 0 && i + 1 < argc) {
      o.log_dir = argv[++i];
      if (o.log_dir.empty()) {
        std::fprintf(stderr, "--logs: expected a directory, got ''\n");
        return 2;
      }
    } else if ((std::strcmp(argv[i], "--odometry-variance-scale") == 0 || std::strcmp(argv[i], "--sigma") == 0 ||
                std::strcmp(argv[i], "--decorrelation") == 0 || std::strcmp(argv[i], "--odometry-bias") == 0 ||
                std::strcmp(argv[i], "--track-shadowing") == 0) &&
               i + 1 < argc) {
      const bool is_sigma = argv[i][2] == 's';
      const bool is_decorrelation = argv[i][2] == 'd';
      const bool is_bias = std::strcmp(argv[i], "--odometry-bias") == 0;
      const bool is_track = std::strcmp(argv[i], "--track-shadowing") == 0;
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(v >= 0.0) || (is_sigma && !(v > 0.0))) {
        std::fprintf(stderr, "%s: expected a number %s, got '%s'\n", argv[i - 1], is_sigma ? "> 0" : ">= 0", argv[i]);
        return 2;
      }
      if (is_sigma) o.sigmas = {v};
      else if (is_decorrelation) o.decorrelation_m = v;
      else if (is_bias) o.curvature_bias_sigma = v;
      else if (is_track) o.tracked_noise_db = v;
      else o.odo_scale = v;
    } else {
      return usage(argv[0]);
    }
  }
  return 0;
}

constexpr core::slam::InitMethod kInits[] = {core::slam::InitMethod::kParticleFilter, core::slam::InitMethod::kTrilateration};
constexpr core::slam::MeasurementDomain kDomains[] = {core::slam::MeasurementDomain::kRange, core::slam::MeasurementDomain::kDb};

// The filter of one variant, as the options configure it for this source and sigma.
core::slam::RangeOnlySlamConfig filter_config(const SlamDataSource& source, double sigma, Variant v,
                                              const core::slam::ReplayLog& log, const Options& o) {
  core::slam::RangeOnlySlamConfig cfg;
  cfg.sigma_db = sigma;
  cfg.bounds = source.bounds();
  cfg.motion = source.odometry_noise();
  cfg.walls = source.filter_walls();
  cfg.shadowing_decorrelation_m = o.decorrelation_m;
  cfg.odometry_bias.curvature_sigma_rad_per_m = o.curvature_bias_sigma;
  cfg.init = kInits[v.first];
  if (o.tracked_noise_db > 0.0) {
    cfg.track_shadowing = true;
    cfg.independent_noise_db = o.tracked_noise_db;
  }
  cfg.domain = kDomains[v.second];
  cfg.initial_pose = log.truth_poses.front().pose;
  if (o.paper_checks) {
    cfg.particle_filter.ambiguity_margin = 0.0;
    cfg.reinitialisation.enabled = false;
  }
  for (const auto& [key, value] : o.settings) {
    bool found = false;
    (void)core::config::set_field(cfg, key, value, found);  // checked when parsed
  }
  return cfg;
}

// Generates (or reads) one seed's data and scores every variant's filter on it. Touches nothing shared, so
// seeds may run on different threads.
SeedScores score_seed(const SlamDataSource& source, std::uint64_t seed, double sigma, const Options& o) {
  const core::slam::ReplayLog log = o.log_dir.empty() ? source.generate(seed, sigma)
                                                      : bench::slam::cached_or_generated(source, seed, sigma, o.log_dir);
  const auto positions = packet_positions(log);
  std::map<std::uint16_t, double> slam_bound;
  if (o.extended) {
    sim::scoring::SlamBoundModel bound_model;
    bound_model.odometry = source.odometry_noise();
    bound_model.wheels = source.true_wheel_noise();
    bound_model.sigma_db = sigma;
    bound_model.decorrelation_m = source.shadowing_decorrelation_m();
    slam_bound = sim::scoring::slam_crlb_rms(log, bound_model);
  }
  SeedScores out;
  for (int ii = 0; ii < 2; ++ii) {
    for (int di = 0; di < 2; ++di) {
      const core::slam::RangeOnlySlamConfig cfg = filter_config(source, sigma, {ii, di}, log, o);
      const core::slam::ReplayResult res = core::slam::run_replay(log, cfg, seed);
      Accum& a = out.acc[{ii, di}];
      a.pose_nees.push_back(sim::scoring::pose_nees(res.final_pose, log.truth_poses.back().pose, res.final_pose_cov));
      for (const auto& [id, truth] : log.truth_motes) {
        const auto pos = positions.find(id);
        if (pos == positions.end()) continue;  // never heard: nothing to score
        const double crlb = sim::scoring::rss_crlb_rms(pos->second, truth, sigma, cfg.path_loss.n_p);
        a.crlb_sq.push_back(crlb * crlb);
        const double crlb_corr = sim::scoring::rss_crlb_rms_correlated(pos->second, truth, sigma, cfg.path_loss.n_p,
                                                                       source.shadowing_decorrelation_m());
        a.crlb_corr_sq.push_back(crlb_corr * crlb_corr);
        if (const auto b = slam_bound.find(id); b != slam_bound.end()) a.crlb_slam_sq.push_back(b->second * b->second);
        const core::slam::MoteEstimate* est = nullptr;
        for (const auto& m : res.motes)
          if (m.id == id) est = &m;
        if (!est) continue;
        const double err = sim::scoring::position_error(est->mean, truth);
        a.reinitialisations += est->reinitialisations;
        a.errors.push_back(err);
        if (err > 5.0) {
          ++a.diverged;
          if (o.list_diverged) {
            char line[320];
            std::snprintf(line, sizeof line, "diverged: %s sigma %g %s/%s seed %llu mote %u: %.2f m off at (%.2f, %.2f), %s\n",
                          source.name().c_str(), sigma, core::slam::to_string(kInits[ii]),
                          core::slam::to_string(kDomains[di]), static_cast<unsigned long long>(seed),
                          static_cast<unsigned>(id), err, est->mean.x(), est->mean.y(),
                          est->initialised ? "in the EKF" : "still initialising");
            out.diverged_lines += line;
          }
        }
        if (!est->initialised) {
          ++a.uninitialised;
        } else {
          a.mote_nees.push_back(sim::scoring::position_nees(est->mean, truth, est->cov));
          a.init_times.push_back(est->init_time->seconds());
        }
      }
    }
  }
  return out;
}

void print_row(const std::string& source, double sigma, Variant v, int runs, const Accum& a, bool extended) {
  std::printf("%s,%g,%s,%s,%d,%.4f,%.4f,%.4f,%d", source.c_str(), sigma, core::slam::to_string(kInits[v.first]),
              core::slam::to_string(kDomains[v.second]), runs, sim::scoring::mean(a.errors), sim::scoring::rms(a.errors),
              std::sqrt(sim::scoring::mean(a.crlb_sq)), a.diverged);
  if (extended)
    std::printf(",%d,%.2f,%.3f,%.3f,%.4f,%d,%.4f", a.uninitialised, sim::scoring::mean(a.init_times),
                sim::scoring::mean(a.mote_nees), sim::scoring::mean(a.pose_nees),
                std::sqrt(sim::scoring::mean(a.crlb_corr_sq)), a.reinitialisations,
                std::sqrt(sim::scoring::mean(a.crlb_slam_sq)));
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse(argc, argv, o)) return rc;

  std::vector<std::unique_ptr<SlamDataSource>> sources;
  try {
    sources = make_sources(o.odo_scale);  // loads scenarios/office.yaml: run from the project root
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_slam_accuracy: %s\n", e.what());
    return 1;
  }
  if (!o.only.empty() && std::none_of(sources.begin(), sources.end(), [&](const auto& s) { return s->name() == o.only; })) {
    std::fprintf(stderr, "--scenario: no source named '%s'\n", o.only.c_str());
    return usage(argv[0]);
  }
  std::printf("scenario,sigma_db,init,domain,runs,mean_error_m,rms_error_m,crlb_rms_m,diverged%s\n",
              o.extended ? ",uninitialised,mean_init_time_s,mean_mote_nees,mean_pose_nees,crlb_corr_rms_m,reinitialisations,crlb_slam_rms_m" : "");
  for (const auto& source : sources) {
    if (!o.only.empty() && source->name() != o.only) continue;
    if (o.only.empty() && o.quick && !source->fits_quick_mode()) continue;
    if (o.only.empty() && !source->fits_the_default_filter()) continue;
    for (double sigma : o.sigmas) {
      std::vector<SeedScores> per_seed(static_cast<std::size_t>(o.runs));
      try {
        bench::slam::run_indexed(o.runs, o.jobs, [&](int run) {
          per_seed[static_cast<std::size_t>(run)] =
              score_seed(*source, static_cast<std::uint64_t>(o.first_seed + run), sigma, o);
        });
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_slam_accuracy: %s\n", e.what());
        return 1;
      }
      std::map<Variant, Accum> acc;
      for (const SeedScores& s : per_seed) {  // seed order: the output does not depend on --jobs
        for (const auto& [v, a] : s.acc) acc[v].append(a);
        std::fputs(s.diverged_lines.c_str(), stderr);
      }
      for (int ii = 0; ii < 2; ++ii)
        for (int di = 0; di < 2; ++di) print_row(source->name(), sigma, {ii, di}, o.runs, acc[{ii, di}], o.extended);
    }
  }
  return 0;
}
