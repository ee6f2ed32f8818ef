// bench_recognition: MoBIF against OpenCV's SIFT, ORB and AKAZE on identical frames.
// Writes CSV to stdout (one row per method and blur level):
//   method,blur_px,recognition_rate,false_positive_rate,correct_matches,extract_ms,match_ms
// --block-loss writes recognition against the fraction of cloud blocks lost instead, --merge-stats
// the descriptor-distance statistics that set the cloud merge threshold, --extract-only the extraction
// CPU time per method alone. See README.md.
#include <cmath>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/recognition/photo_source.hpp"
#include "bench/recognition/rendered_source.hpp"
#include "bench/recognition/synthetic_source.hpp"
#include "core/common/rng.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"
#include "core/vision/recogniser.hpp"

namespace {

using namespace smartobj;
using namespace smartobj::core::vision;
using bench::recognition::FrameSource;
using bench::recognition::TestFrame;

struct MethodSpec {
  std::string label;
  Method method = Method::kSift;
  MobifConfig mobif;
  bool use_prior = false;
  RecogniserConfig rec;
  int sift_features = 0;  // SIFT's cap (0 = all)
};

std::unique_ptr<FeatureExtractor> extractor_for(const MethodSpec& m) {
  if (m.method == Method::kMobif) return std::make_unique<MobifExtractor>(m.mobif);
  if (m.method == Method::kSift) return std::make_unique<SiftExtractor>(m.sift_features);
  return make_extractor(m.method);
}

std::vector<MethodSpec> method_specs_all(bool variants) {
  std::vector<MethodSpec> out;
  for (Method m : {Method::kMobif, Method::kSift, Method::kOrb, Method::kAkaze})
    out.push_back({std::string(method_name(m)), m, {}, false, {}});
  if (!variants) return out;
  MethodSpec s{"mobif+prior", Method::kMobif, {}, true, {}};
  out.push_back(s);
  s = {"sift-budget", Method::kSift, {}, false, {}};
  s.sift_features = MobifConfig{}.max_features;  // SIFT with MoBIF's frame budget, strongest first
  out.push_back(s);
  s = {"mobif-500", Method::kMobif, {}, false, {}};
  s.mobif.max_features = 500;
  out.push_back(s);
  s = {"mobif-nogrid", Method::kMobif, {}, false, {}};
  s.mobif.spatial_grid = 1;
  out.push_back(s);
  s = {"mobif-iso", Method::kMobif, {}, false, {}};
  s.mobif.compensation = BlurCompensation::kIsotropise;
  out.push_back(s);
  s = {"mobif-nocomp", Method::kMobif, {}, false, {}};
  s.mobif.compensation = BlurCompensation::kNone;
  out.push_back(s);
  s = {"mobif-nolevels", Method::kMobif, {}, false, {}};
  s.mobif.reference_blur_levels_px.clear();
  out.push_back(s);
  s = {"mobif-half", Method::kMobif, {}, false, {}};
  s.mobif.always_half_res = true;
  out.push_back(s);
  s = {"mobif-quarter", Method::kMobif, {}, false, {}};
  s.mobif.quarter_res_blur_px = 22;
  out.push_back(s);
  s = {"mobif-nsr002", Method::kMobif, {}, false, {}};
  s.mobif.wiener_nsr = 0.002;
  out.push_back(s);
  s = {"mobif-nsr02", Method::kMobif, {}, false, {}};
  s.mobif.wiener_nsr = 0.02;
  out.push_back(s);
  s = {"mobif-nsr05", Method::kMobif, {}, false, {}};
  s.mobif.wiener_nsr = 0.05;
  out.push_back(s);
  s = {"mobif-nogeom", Method::kMobif, {}, false, {}};
  s.rec.geometric_check = false;
  out.push_back(s);
  s = {"sift-nogeom", Method::kSift, {}, false, {}};
  s.rec.geometric_check = false;
  out.push_back(s);
  s = {"mobif-2nn", Method::kMobif, {}, false, {}};
  s.rec.match.distinct_second = false;
  out.push_back(s);
  s = {"mobif-plainratio", Method::kMobif, {}, false, {}};
  s.rec.match.squared_ratio = false;
  out.push_back(s);
  s = {"sift-plainratio", Method::kSift, {}, false, {}};
  s.rec.match.squared_ratio = false;
  out.push_back(s);
  s = {"mobif-flann", Method::kMobif, {}, false, {}};
  s.rec.match.backend = MatcherBackend::kFlann;
  out.push_back(s);
  s = {"sift-flann", Method::kSift, {}, false, {}};
  s.rec.match.backend = MatcherBackend::kFlann;
  out.push_back(s);
  return out;
}

std::vector<MethodSpec> method_specs(bool variants, const std::vector<std::string>& only) {
  std::vector<MethodSpec> all = method_specs_all(variants || !only.empty());
  if (only.empty()) return all;
  std::vector<MethodSpec> out;
  for (const auto& name : only)
    for (const auto& m : all)
      if (m.label == name) out.push_back(m);
  return out;
}

// CPU time of this thread: the machine is shared, so wall time would measure the other jobs too
// (OpenCV runs single-threaded here, see main).
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Tally {
  int pos = 0, hit = 0, neg = 0, fp = 0;
  double correct_matches = 0, extract_ms = 0, match_ms = 0;
  int frames = 0, match_calls = 0;
};

// Scores one method on one frame against every object's cloud.
void score(const MethodSpec& spec, const FeatureExtractor& ex, const std::vector<DescriptorCloud>& clouds,
           const TestFrame& tf, Tally& t) {
  const double t0 = cpu_ms();
  const FeatureSet fs = ex.extract(tf.frame.image, cv::Mat(), spec.use_prior ? &tf.prior : nullptr);
  t.extract_ms += cpu_ms() - t0;
  ++t.frames;
  for (std::size_t o = 0; o < clouds.size(); ++o) {
    const double t1 = cpu_ms();
    const Recogniser rec(clouds[o], spec.rec);
    const Recognition r = rec.recognise(fs, tf.frame.intrinsics);
    t.match_ms += cpu_ms() - t1;
    ++t.match_calls;
    if (static_cast<int>(o) == tf.object) {
      ++t.pos;
      const bool inside = cv::pointPolygonTest(tf.outline, r.centre, false) >= 0;
      if (r.present && inside) ++t.hit;
      else if (r.present) ++t.fp, ++t.neg;  // found, but somewhere else: a false detection
      // Correct matches: correspondences whose frame keypoint lies on the object.
      int good = 0;
      const CloudMatcher m(clouds[o], spec.rec.match.backend);
      for (const auto& c : m.match(fs, spec.rec.match))
        good += cv::pointPolygonTest(tf.outline, fs.keypoints[static_cast<std::size_t>(c.query)].pt, false) >= 0 ? 1 : 0;
      t.correct_matches += good;
    } else {
      ++t.neg;
      if (r.present) ++t.fp;
    }
  }
}

// Wilson score interval (95 %) of k successes in n trials.
std::pair<double, double> wilson(int k, int n) {
  if (n == 0) return {0.0, 0.0};
  const double z = 1.96, p = static_cast<double>(k) / n, d = 1 + z * z / n;
  const double c = (p + z * z / (2.0 * n)) / d, h = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / d;
  return {std::max(0.0, c - h), std::min(1.0, c + h)};
}

int run_main(const FrameSource& src, const std::vector<MethodSpec>& specs, const std::vector<double>& blurs, int frames,
             const CloudConfig& cp) {
  std::vector<std::unique_ptr<FeatureExtractor>> ex;
  std::vector<std::vector<DescriptorCloud>> clouds;
  // Reference views are sharp (exact zero-blur prior), so only the method and MoBIF's reference blur
  // levels change a cloud: variants share clouds.
  std::map<std::string, std::size_t> built;
  for (const auto& s : specs) {
    ex.push_back(extractor_for(s));
    std::string key(method_name(s.method));
    if (s.method == Method::kMobif)
      for (double l : s.mobif.reference_blur_levels_px) key += "," + std::to_string(l);
    if (s.mobif.always_half_res) key += ",half";
    if (auto it = built.find(key); it != built.end()) {
      clouds.push_back(clouds[it->second]);
      continue;
    }
    built[key] = clouds.size();
    clouds.emplace_back();
    for (const auto& obj : src.objects()) clouds.back().push_back(build_cloud(obj.views, *ex.back(), cp));
  }
  std::printf("method,blur_px,recognition_rate,false_positive_rate,correct_matches,extract_ms,match_ms,rate_lo,rate_hi,fp_hi,"
              "extract_vs_sift\n");
  std::size_t sift = specs.size();
  for (std::size_t m = 0; m < specs.size(); ++m)
    if (specs[m].label == "sift") sift = m;
  for (double blur : blurs) {
    std::vector<Tally> tallies(specs.size());
    for (int f = 0; f < frames; ++f) {
      const TestFrame tf = src.frame(f, blur);
      for (std::size_t m = 0; m < specs.size(); ++m) score(specs[m], *ex[m], clouds[m], tf, tallies[m]);
    }
    for (std::size_t m = 0; m < specs.size(); ++m) {
      const Tally& t = tallies[m];
      const auto [lo, hi] = wilson(t.hit, t.pos);
      const double ms = t.extract_ms / std::max(1, t.frames);
      // CPU time against SIFT's on the same frames in this run (NaN when SIFT is not run).
      const double vs = sift < specs.size() ? ms / std::max(1e-9, tallies[sift].extract_ms / std::max(1, tallies[sift].frames))
                                            : std::nan("");
      std::printf("%s,%g,%.3f,%.4f,%.1f,%.1f,%.2f,%.3f,%.3f,%.4f,%.2f\n", specs[m].label.c_str(), blur,
                  t.pos ? static_cast<double>(t.hit) / t.pos : 0.0, t.neg ? static_cast<double>(t.fp) / t.neg : 0.0,
                  t.pos ? t.correct_matches / t.pos : 0.0, ms, t.match_ms / std::max(1, t.match_calls), lo, hi,
                  wilson(t.fp, t.neg).second, vs);
      std::fflush(stdout);
    }
  }
  return 0;
}

// Extraction alone (no clouds, no matching): CPU time per frame and features kept, every method on the
// same frames in turn, each frame described `repeat` times (for a profiler; the mean is reported).
int run_extract_only(const FrameSource& src, const std::vector<MethodSpec>& specs, const std::vector<double>& blurs,
                     int frames, int repeat) {
  std::printf("method,blur_px,extract_ms,features,extract_vs_sift\n");
  std::vector<std::unique_ptr<FeatureExtractor>> ex;
  std::size_t sift = specs.size();
  for (std::size_t m = 0; m < specs.size(); ++m) {
    ex.push_back(extractor_for(specs[m]));
    if (specs[m].label == "sift") sift = m;
  }
  // One untimed call each first: OpenCV's first call pays its one-off set-up (in the main mode the
  // clouds are built before any frame is timed).
  {
    const TestFrame tf = src.frame(0, blurs.front());
    for (std::size_t m = 0; m < specs.size(); ++m) ex[m]->extract(tf.frame.image, cv::Mat(), nullptr);
  }
  for (double blur : blurs) {
    std::vector<double> ms(specs.size(), 0.0), features(specs.size(), 0.0);
    for (int f = 0; f < frames; ++f) {
      const TestFrame tf = src.frame(f, blur);
      for (std::size_t m = 0; m < specs.size(); ++m)
        for (int r = 0; r < repeat; ++r) {
          const double t0 = cpu_ms();
          const FeatureSet fs = ex[m]->extract(tf.frame.image, cv::Mat(), specs[m].use_prior ? &tf.prior : nullptr);
          ms[m] += cpu_ms() - t0;
          features[m] += static_cast<double>(fs.size());
        }
    }
    const double n = static_cast<double>(frames) * repeat;
    for (std::size_t m = 0; m < specs.size(); ++m)
      std::printf("%s,%g,%.1f,%.0f,%.2f\n", specs[m].label.c_str(), blur, ms[m] / n, features[m] / n,
                  sift < specs.size() ? ms[m] / std::max(1e-9, ms[sift]) : std::nan(""));
    std::fflush(stdout);
  }
  return 0;
}

int run_block_loss(const FrameSource& src, const std::vector<double>& blurs, int frames, const CloudConfig& cp,
                   std::uint64_t seed) {
  std::printf("method,blocks_lost,blur_px,recognition_rate,false_positive_rate,mean_blocks\n");
  for (Method method : {Method::kMobif, Method::kSift}) {
    MethodSpec spec{std::string(method_name(method)), method, {}, false, {}};
    const auto ex = extractor_for(spec);
    std::vector<std::vector<Block>> blocks;
    for (const auto& obj : src.objects()) blocks.push_back(cloud_to_blocks(build_cloud(obj.views, *ex, cp)));
    for (double blur : blurs) {
      std::vector<TestFrame> tfs;
      std::vector<FeatureSet> fss;
      for (int f = 0; f < frames; ++f) {
        tfs.push_back(src.frame(f, blur));
        fss.push_back(ex->extract(tfs.back().frame.image, cv::Mat(), nullptr));
      }
      for (double lost : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) {
        std::vector<DescriptorCloud> clouds;
        double kept = 0;
        for (std::size_t o = 0; o < blocks.size(); ++o) {
          auto rng = core::common::Rng::stream(seed, "loss-" + std::to_string(o) + "-" + std::to_string(lost));
          std::vector<Block> arrived;
          for (const auto& b : blocks[o])
            if (!rng.bernoulli(lost)) arrived.push_back(b);
          kept += static_cast<double>(arrived.size());
          clouds.push_back(cloud_from_blocks(arrived).cloud);
        }
        Tally t;
        for (int f = 0; f < frames; ++f) {
          for (std::size_t o = 0; o < clouds.size(); ++o) {
            const Recognition r = Recogniser(clouds[o], spec.rec).recognise(fss[static_cast<std::size_t>(f)], tfs[static_cast<std::size_t>(f)].frame.intrinsics);
            if (static_cast<int>(o) == tfs[static_cast<std::size_t>(f)].object) {
              ++t.pos;
              if (r.present && cv::pointPolygonTest(tfs[static_cast<std::size_t>(f)].outline, r.centre, false) >= 0) ++t.hit;
            } else {
              ++t.neg;
              if (r.present) ++t.fp;
            }
          }
        }
        std::printf("%s,%.2f,%g,%.3f,%.4f,%.1f\n", spec.label.c_str(), lost, blur, t.pos ? 1.0 * t.hit / t.pos : 0.0,
                    t.neg ? 1.0 * t.fp / t.neg : 0.0, kept / static_cast<double>(blocks.size()));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

// Distances that set the merge threshold: nearest neighbour of a descriptor in the adjacent view (30 deg
// away, same distance) when its normalised position agrees (same place) versus the nearest other
// descriptor in the same view (another place).
int run_merge_stats(const FrameSource& src) {
  std::printf("method,set,count,p10,p25,p50,p75,p90\n");
  for (Method method : {Method::kMobif, Method::kSift, Method::kOrb}) {
    const auto ex = make_extractor(method);
    std::vector<double> same, other;
    for (const auto& obj : src.objects()) {
      std::vector<FeatureSet> fs;
      std::vector<cv::Rect> boxes;
      for (const auto& v : obj.views) {
        BlurPrior sharp;
        sharp.exact = true;
        fs.push_back(ex->extract(v.image, v.mask, &sharp));
        boxes.push_back(cv::boundingRect(v.mask));
      }
      const int bytes = method_descriptor_bytes(method);
      auto norm_pos = [&](std::size_t v, const cv::KeyPoint& k) {
        const cv::Rect& b = boxes[v];
        return cv::Point2f((k.pt.x - b.x) / b.width, (k.pt.y - b.y) / b.height);
      };
      for (std::size_t v = 0; v + 1 < fs.size(); ++v) {
        if (obj.views[v].distance_m != obj.views[v + 1].distance_m) continue;
        for (std::size_t i = 0; i < fs[v].size(); ++i) {
          const auto* d = fs[v].descriptors.ptr<std::uint8_t>(static_cast<int>(i));
          double best_same = 1e9, best_other = 1e9;
          for (std::size_t j = 0; j < fs[v + 1].size(); ++j) {
            const cv::Point2f dp = norm_pos(v, fs[v].keypoints[i]) - norm_pos(v + 1, fs[v + 1].keypoints[j]);
            if (std::abs(dp.y) < 0.03 && std::abs(dp.x) < 0.08)
              best_same = std::min(best_same, descriptor_distance(d, fs[v + 1].descriptors.ptr<std::uint8_t>(static_cast<int>(j)), bytes, method_norm(method)));
          }
          for (std::size_t j = 0; j < fs[v].size(); ++j)
            if (j != i) best_other = std::min(best_other, descriptor_distance(d, fs[v].descriptors.ptr<std::uint8_t>(static_cast<int>(j)), bytes, method_norm(method)));
          if (best_same < 1e9) same.push_back(best_same);
          if (best_other < 1e9) other.push_back(best_other);
        }
      }
    }
    auto pct = [](std::vector<double> v, double p) {
      if (v.empty()) return 0.0;
      std::sort(v.begin(), v.end());
      return v[static_cast<std::size_t>(p * (v.size() - 1))];
    };
    for (auto [name, v] : {std::pair{"same_place_adjacent_view", &same}, std::pair{"other_place_same_view", &other}})
      std::printf("%s,%s,%zu,%.0f,%.0f,%.0f,%.0f,%.0f\n", std::string(method_name(method)).c_str(), name, v->size(),
                  pct(*v, 0.1), pct(*v, 0.25), pct(*v, 0.5), pct(*v, 0.75), pct(*v, 0.9));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Recognition benchmark: MoBIF vs SIFT, ORB, AKAZE on synthetic frames"};
  bool quick = false, variants = false, block_loss = false, merge_stats = false, extract_only = false;
  int repeat = 1;
  int frames = 0;
  std::uint64_t seed = 1;
  std::size_t budget = 0;
  std::vector<double> blurs;
  std::vector<std::string> only;
  std::string source_name = "synthetic";
  std::string dump_dir;
  app.add_option("--dump-frames", dump_dir, "write --frames frames (first --blur) with their true outline as PNGs here");
  app.add_option("--source", source_name,
                 "frame source: synthetic (default), rendered (sim/camera, OSMesa) or photos (scikit-image photographs)")
      ->check(CLI::IsMember({"synthetic", "rendered", "photos"}));
  bool defocus = false;
  std::string prior_quality = "noisy";
  app.add_flag("--defocus", defocus, "photos: a defocus disc of radius --blur px instead of motion blur");
  app.add_option("--prior", prior_quality, "photos: the odometry prior of mobif+prior: true, noisy or wrong")
      ->check(CLI::IsMember({"true", "noisy", "wrong"}));
  app.add_option("--methods", only, "method labels to run (default: mobif sift orb akaze)");
  app.add_flag("--quick", quick, "small run, under a minute");
  app.add_flag("--variants", variants, "also run MoBIF/SIFT ablations (prior, compensation, geometry, FLANN)");
  app.add_flag("--block-loss", block_loss, "recognition vs fraction of cloud blocks lost");
  app.add_flag("--merge-stats", merge_stats, "descriptor distance statistics behind the merge threshold");
  app.add_flag("--extract-only", extract_only, "extraction CPU time and features per method only (no clouds, no matching)");
  app.add_option("--repeat", repeat, "--extract-only: describe each frame this many times")->check(CLI::PositiveNumber);
  app.add_option("--frames", frames, "frames per blur level")->check(CLI::PositiveNumber);
  app.add_option("--blur", blurs, "blur lengths in px");
  app.add_option("--seed", seed, "master seed");
  app.add_option("--budget-bytes", budget, "cloud byte budget per object (0 = unlimited)");
  CLI11_PARSE(app, argc, argv);
  // One thread: timings comparable between methods and independent of the other jobs on the machine.
  cv::setNumThreads(1);
#ifdef __GLIBC__
  // Keep freed memory in the heap: with glibc's defaults a SIFT pyramid's 5 MB buffers are mapped and
  // unmapped anew, and whether a call pays those page faults depends on what ran before it (SIFT alone
  // on 30 px frames 32 ms, right after MoBIF 61 ms). Timed methods then differ by their own work.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  std::unique_ptr<FrameSource> source;
  try {
    if (source_name == "photos") {
      bench::recognition::PhotoConfig pp;
      pp.seed = seed;
      pp.blur = defocus ? bench::recognition::PhotoBlur::kDefocus : bench::recognition::PhotoBlur::kMotion;
      pp.prior = prior_quality == "true"    ? bench::recognition::PriorQuality::kTrue
                 : prior_quality == "wrong" ? bench::recognition::PriorQuality::kWrong
                                            : bench::recognition::PriorQuality::kNoisy;
      if (quick) pp.objects = 3;
      source = std::make_unique<bench::recognition::PhotoFrameSource>(pp);
    } else if (source_name == "rendered") {
      bench::recognition::RenderedConfig rp;
      rp.seed = seed;
      if (quick) rp.objects = 3;
      source = std::make_unique<bench::recognition::RenderedFrameSource>(rp);
    } else {
      bench::recognition::SyntheticConfig sp;
      sp.seed = seed;
      if (quick) sp.objects = 4;
      source = std::make_unique<bench::recognition::SyntheticFrameSource>(sp);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_recognition: cannot create the %s frame source: %s\n", source_name.c_str(), e.what());
    return 1;
  }
  const FrameSource& src = *source;
  if (!dump_dir.empty()) {
    // Frames with the true outline drawn, for checking a frame source by eye.
    for (int f = 0; f < std::max(frames, 1); ++f) {
      const TestFrame tf = src.frame(f, blurs.empty() ? 0.0 : blurs.front());
      cv::Mat img = tf.frame.image.clone();
      std::vector<cv::Point> poly;
      for (const auto& p : tf.outline) poly.emplace_back(cvRound(p.x), cvRound(p.y));
      if (!poly.empty()) cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, cv::Scalar(0, 0, 255), 2);
      const PsfMap psf = estimate_psf_map(to_gray(tf.frame.image));
      for (const auto& c : psf.clusters)
        std::fprintf(stderr, "frame %d psf: %s, angle %.2f rad, length %.1f px, confidence %.2f\n", f,
                     c.shape == PsfShape::kDisc ? "disc" : "line", c.angle_rad, c.length_px, c.confidence);
      const std::string path = dump_dir + "/frame" + std::to_string(f) + ".png";
      if (!cv::imwrite(path, img)) {
        std::fprintf(stderr, "bench_recognition: cannot write %s\n", path.c_str());
        return 1;
      }
    }
    return 0;
  }
  if (merge_stats) return run_merge_stats(src);
  CloudConfig cp;
  cp.byte_budget = budget;
  if (blurs.empty()) blurs = quick ? std::vector<double>{0, 15, 30} : std::vector<double>{0, 5, 10, 15, 20, 25, 30};
  if (frames == 0) frames = quick ? 8 : 40;
  if (extract_only) return run_extract_only(src, method_specs(variants, only), blurs, frames, repeat);
  if (block_loss) return run_block_loss(src, quick ? std::vector<double>{0} : std::vector<double>{0, 15}, frames, cp, seed);
  return run_main(src, method_specs(variants, only), blurs, frames, cp);
}
