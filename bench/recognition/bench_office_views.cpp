// bench_office_views: recognition on mission-like views of the office scenario, without the mission
// (office_views_source.hpp). Every frame is tested against every smart object's cloud (the clouds the
// motes hold). CSV per target and motion on stdout; per-view detail with --detail.
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/recognition/office_views_source.hpp"
#include "core/robot/object_sighting.hpp"
#include "core/vision/blur_psf.hpp"
#include "core/vision/matcher.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/recogniser.hpp"

namespace sv = smartobj::core::vision;
using smartobj::bench::recognition::OfficeView;
using smartobj::bench::recognition::OfficeViewConfig;
using smartobj::bench::recognition::OfficeViewsSource;

namespace {

struct Tally {
  int views = 0, recognised = 0, wrong_place = 0, fp_tests = 0, fp = 0, others_seen = 0;
  double width = 0, features_on = 0, matches_on = 0, inliers = 0;
};

bool inside(const std::vector<cv::Point2f>& outline, cv::Point2f p, double margin) {
  return !outline.empty() && cv::pointPolygonTest(outline, p, true) >= -margin;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Recognition on mission-like views of the office scenario (bench/recognition/README.md)"};
  OfficeViewConfig vp;
  int views = 12;
  bool quick = false, no_blur = false, detail = false;
  int max_features = 1500;
  double ratio = 0.49;
  int min_inliers = 5;
  double contrast = 0;
  std::string dump;
  app.add_option("--scenario", vp.scenario, "scenario file");
  app.add_option("--seed", vp.seed, "viewpoint and noise seed");
  app.add_option("--views", views, "viewpoints per target");
  app.add_option("--min-distance", vp.min_distance_m, "nearest viewpoint, robot centre to the target's axis (m)");
  app.add_option("--max-distance", vp.max_distance_m, "farthest viewpoint (m)");
  app.add_flag("--quick", quick, "4 viewpoints per target, still frames only");
  app.add_flag("--no-blur", no_blur, "still frames only");
  app.add_flag("--detail", detail, "per-view CSV on stderr");
  app.add_option("--max-features", max_features, "frame features (MissionConfig::frame_max_features)");
  app.add_option("--ratio", ratio, "ratio test (squared distances)");
  app.add_option("--min-inliers", min_inliers, "geometric check inliers");
  app.add_option("--contrast", contrast, "frames: DoG contrast threshold (default MobifConfig')");
  app.add_option("--distances", vp.distances_m, "reference view distances (default: the scenario's)");
  app.add_option("--step-deg", vp.step_deg, "reference view step (default: the scenario's)");
  app.add_option("--budget-bytes", vp.budget_bytes, "cloud budget (default: the scenario's)");
  app.add_option("--dump", dump, "write each frame with the truth outline and detections to this folder");
  app.add_option("--ref-supersample", vp.ref_supersample, "--pair: reference views supersampled");
  bool exact_prior = false, unmasked = false;
  app.add_flag("--unmasked", unmasked, "--pair: reference features without the object mask");
  app.add_flag("--exact-prior", exact_prior, "frames: the blur is known exactly (no PSF estimation)");
  std::vector<int> pair;
  app.add_option("--pair", pair, "diagnose: target index and view; match its object features against each sharp reference view")->expected(2);
  double max_offset_deg = 25.0;
  app.add_option("--max-offset-deg", max_offset_deg, "largest yaw offset between heading and target");
  CLI11_PARSE(app, argc, argv);
  vp.max_yaw_offset_rad = max_offset_deg * 3.14159265358979 / 180.0;
  if (quick) {
    views = 4;
    no_blur = true;
  }
  cv::setNumThreads(1);

  std::unique_ptr<OfficeViewsSource> src;
  try {
    src = std::make_unique<OfficeViewsSource>(vp);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  sv::MobifConfig mp;
  mp.max_features = max_features;
  if (contrast > 0) mp.contrast_threshold = contrast;
  const sv::MobifExtractor extractor(mp);
  sv::RecogniserConfig rp;
  rp.match.ratio = ratio;
  rp.geometry.min_inliers = min_inliers;
  std::vector<sv::Recogniser> recognisers;
  std::vector<sv::CloudMatcher> matchers;
  for (const auto& c : src->clouds()) {
    recognisers.emplace_back(c, rp);
    matchers.emplace_back(c, sv::MatcherBackend::kBruteForce);
  }
  std::cerr << "clouds:";
  for (std::size_t i = 0; i < src->clouds().size(); ++i)
    std::cerr << " " << src->cloud_names()[i] << "=" << src->clouds()[i].size();
  std::cerr << "\n";
  if (pair.size() == 2) {
    const OfficeView v = src->view(pair[0], pair[1], false);
    sv::BlurPrior sharp;
    sharp.exact = true;
    const sv::FeatureSet fs = extractor.extract(v.frame.image, cv::Mat(), exact_prior ? &sharp : nullptr);
    std::vector<int> on;
    for (std::size_t i = 0; i < fs.keypoints.size(); ++i)
      if (inside(v.outline, fs.keypoints[i].pt, 2.0)) on.push_back(static_cast<int>(i));
    cv::Mat q;
    for (int i : on) q.push_back(fs.descriptors.row(i));
    q.convertTo(q, CV_32F);
    std::printf("frame: %zu features, %zu on the object, distance %.2f m\n", fs.size(), on.size(), v.distance_m);
    const auto refs = src->reference_images(pair[0]);
    {
      const cv::Rect b = (cv::boundingRect(v.outline) + cv::Size(20, 20) - cv::Point(10, 10)) & cv::Rect(0, 0, 640, 480);
      cv::Mat big;
      cv::resize(v.frame.image(b), big, cv::Size(), 4, 4, cv::INTER_NEAREST);
      cv::imwrite("/tmp/hv-pair-frame.png", big);
      cv::Mat diff;
      cv::absdiff(refs[0], cv::Scalar(128, 128, 128), diff);
      cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
      const cv::Rect rb = (cv::boundingRect(diff > 8) + cv::Size(20, 20) - cv::Point(10, 10)) & cv::Rect(0, 0, 640, 480);
      cv::resize(refs[0](rb), big, cv::Size(), 4, 4, cv::INTER_NEAREST);
      cv::imwrite("/tmp/hv-pair-ref.png", big);
    }
    cv::BFMatcher bf(cv::NORM_L2);
    for (std::size_t r = 0; r < refs.size(); ++r) {
      cv::Mat diff, mask;
      cv::absdiff(refs[r], cv::Scalar(128, 128, 128), diff);
      std::vector<cv::Mat> ch;
      cv::split(diff, ch);
      mask = (ch[0] > 8) | (ch[1] > 8) | (ch[2] > 8);
      const sv::FeatureSet rf = extractor.extract_reference(refs[r], unmasked ? cv::Mat() : mask).front();
      cv::Mat t;
      rf.descriptors.convertTo(t, CV_32F);
      std::vector<std::vector<cv::DMatch>> knn;
      bf.knnMatch(q, t, knn, 2);
      int good = 0, near = 0;
      for (const auto& m : knn) {
        if (m.size() < 2) continue;
        good += m[0].distance * m[0].distance < 0.49 * m[1].distance * m[1].distance;
        near += m[0].distance < 200;
      }
      std::printf("ref %2zu: %3zu features, ratio-pass %3d, d1<200 %3d\n", r, rf.size(), good, near);
    }
    return 0;
  }
  if (!dump.empty())
    for (int t = 0; t < static_cast<int>(src->targets().size()); ++t) {
      const auto refs = src->reference_images(t);
      for (std::size_t i = 0; i < refs.size(); ++i)
        cv::imwrite(dump + "/ref_" + src->targets()[static_cast<std::size_t>(t)].name + "_" + std::to_string(i) + ".png", refs[i]);
    }
  if (detail)
    std::cerr << "target,view,motion,distance_m,offset_deg,width_px,features,features_on,matches_on,correspondences,"
                 "inliers,present,correct,false_clouds,estimated_distance_m\n";  // floor distance, camera to axis

  std::map<std::pair<int, int>, Tally> tally;  // (target, turning)
  const auto& targets = src->targets();
  for (int t = 0; t < static_cast<int>(targets.size()); ++t) {
    for (int k = 0; k < views; ++k) {
      for (int turning = 0; turning <= (no_blur ? 0 : 1); ++turning) {
        const OfficeView v = src->view(t, k, turning != 0);
        if (!v.valid) {
          std::cerr << targets[static_cast<std::size_t>(t)].name << ": no free viewpoint for view " << k << "\n";
          continue;
        }
        const sv::BlurPrior prior = sv::blur_prior_from_motion(v.frame.intrinsics, v.exposure_s, v.omega_rad_s);
        const sv::FeatureSet fs = extractor.extract(v.frame.image, cv::Mat(), &prior);
        Tally& ty = tally[{t, turning}];
        ++ty.views;
        ty.width += v.width_px;
        int on = 0;
        for (const auto& kp : fs.keypoints) on += inside(v.outline, kp.pt, 2.0);
        ty.features_on += on;
        std::string false_clouds;
        bool present = false, correct = false;
        int inl = 0, corr = 0, matches_on = 0;
        double estimated_distance = 0;
        cv::Mat canvas;
        if (!dump.empty()) {
          canvas = v.frame.image.clone();
          std::vector<std::vector<cv::Point>> poly(1);
          for (const auto& p : v.outline) poly[0].emplace_back(cvRound(p.x), cvRound(p.y));
          cv::polylines(canvas, poly, true, {0, 255, 0}, 1);
        }
        for (std::size_t c = 0; c < recognisers.size(); ++c) {
          const sv::Recognition r = recognisers[c].recognise(fs, v.frame.intrinsics);
          const bool own = targets[static_cast<std::size_t>(t)].cloud == static_cast<int>(c);
          if (own) {
            present = r.present;
            correct = r.present && inside(v.outline, r.centre, 8.0);
            inl = r.inliers;
            corr = r.correspondences;
            if (r.present) {  // the floor distance from the camera that the mission derives
              smartobj::core::robot::CameraMount2D at_camera;
              at_camera.x_m = 0.0;
              at_camera.pitch_rad = v.camera_pitch_rad;
              const auto p = smartobj::core::robot::sighted_position({0.0, 0.0, 0.0}, at_camera, r, v.frame.intrinsics);
              estimated_distance = std::hypot(p.x, p.y);
            }
            for (const auto& m : matchers[c].match(fs, rp.match))
              matches_on += inside(v.outline, fs.keypoints[static_cast<std::size_t>(m.query)].pt, 2.0);
            ty.recognised += correct;
            ty.wrong_place += r.present && !correct;
            ty.inliers += r.inliers;
            ty.matches_on += matches_on;
          } else if (r.present && inside(v.cloud_outlines[c], r.centre, 8.0)) {
            ++ty.others_seen;  // that object is in view too, and found where it is
          } else {
            ++ty.fp_tests;
            if (r.present) {
              ++ty.fp;
              false_clouds += (false_clouds.empty() ? "" : ";") + src->cloud_names()[c] + "(" + std::to_string(r.inliers) + ")";
            }
          }
          if (!canvas.empty() && r.present) {
            cv::rectangle(canvas, r.box, own ? cv::Scalar(255, 0, 0) : cv::Scalar(0, 0, 255), 1);
            for (const auto& p : r.inlier_points) cv::circle(canvas, p, 2, own ? cv::Scalar(255, 0, 0) : cv::Scalar(0, 0, 255));
          }
        }
        if (!canvas.empty()) {
          char name[256];
          std::snprintf(name, sizeof name, "%s/%s_%02d_%s.png", dump.c_str(), targets[static_cast<std::size_t>(t)].name.c_str(),
                        k, turning ? "turn" : "still");
          cv::imwrite(name, canvas);
        }
        if (detail) {
          std::fprintf(stderr, "%s,%d,%s,%.2f,%.1f,%.0f,%zu,%d,%d,%d,%d,%d,%d,%s,%.3f\n",
                       targets[static_cast<std::size_t>(t)].name.c_str(), k, turning ? "turn" : "still", v.distance_m,
                       v.yaw_offset_rad * 180.0 / 3.14159265358979, v.width_px, fs.size(), on, matches_on, corr, inl,
                       present ? 1 : 0, correct ? 1 : 0, false_clouds.c_str(), estimated_distance);
        }
      }
    }
  }

  std::printf("target,kind,motion,views,recognition_rate,wrong_place,false_positives,fp_tests,others_seen,"
              "mean_width_px,mean_features_on,mean_matches_on,mean_inliers\n");
  Tally smart_still, smart_turn, all;
  for (const auto& [key, ty] : tally) {
    const auto& tg = targets[static_cast<std::size_t>(key.first)];
    const double n = std::max(ty.views, 1);
    std::printf("%s,%s,%s,%d,%s,%d,%d,%d,%d,%.0f,%.1f,%.1f,%.1f\n", tg.name.c_str(), tg.smart ? "smart" : "lookalike",
                key.second ? "turn" : "still", ty.views,
                tg.smart ? cv::format("%.3f", ty.recognised / n).c_str() : "", ty.wrong_place, ty.fp, ty.fp_tests, ty.others_seen,
                ty.width / n, ty.features_on / n, ty.matches_on / n, ty.inliers / n);
    Tally& agg = key.second ? smart_turn : smart_still;
    if (tg.smart) {
      agg.views += ty.views;
      agg.recognised += ty.recognised;
    }
    all.fp += ty.fp;
    all.fp_tests += ty.fp_tests;
    all.wrong_place += ty.wrong_place;
    all.others_seen += ty.others_seen;
  }
  std::printf("ALL,smart,still,%d,%.3f,,,,,,,,\n", smart_still.views, smart_still.recognised / std::max(1.0, 1.0 * smart_still.views));
  if (smart_turn.views > 0)
    std::printf("ALL,smart,turn,%d,%.3f,,,,,,,,\n", smart_turn.views, smart_turn.recognised / std::max(1.0, 1.0 * smart_turn.views));
  std::printf("ALL,all,all,,,%d,%d,%d,%d,,,,\n", all.wrong_place, all.fp, all.fp_tests, all.others_seen);
  return 0;
}
