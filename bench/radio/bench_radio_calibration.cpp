// Calibration as a user would do it on a deployment: walk away from a mote, stopping every 0.5 m from 0.5 m
// to 15 m, collect the RSSI of a few packets at each stop, then fit eq. (1)'s A and n_p and the shadowing
// sigma by least squares, and tabulate the per-packet range error at each distance (distance_m,sigma_m:
// the CSV core/ranging loads). Each walk passes a different mote (a new shadowing realisation); the
// channel is the full simulated one (shadowing, fading, PHY, RSSI register).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <vector>

#include "sim/radio/medium.hpp"

using namespace smartobj;
using core::common::Point2D;

int main(int argc, char** argv) {
  CLI::App app{"Simulated RSSI calibration walk: fit n_p and shadowing sigma, write distance_m,sigma_m"};
  double sigma_db = 4.0, n_p = 2.0, step = 0.5, max_d = 15.0;
  int walks = 500, packets = 10;
  std::uint64_t seed = 1;
  std::string out;
  app.add_option("--sigma-db", sigma_db, "configured shadowing sigma (dB)");
  app.add_option("--n-p", n_p, "configured path-loss exponent");
  app.add_option("--walks", walks, "number of walks (one mote each)");
  app.add_option("--packets", packets, "packets per stop");
  app.add_option("--step", step, "distance between stops (m)");
  app.add_option("--max-distance", max_d, "last stop (m)");
  app.add_option("--seed", seed, "master seed");
  app.add_option("--out", out, "write the calibration table CSV here");
  CLI11_PARSE(app, argc, argv);

  sim::radio::RadioConfig cfg;
  cfg.channel.shadowing_sigma_db = sigma_db;
  cfg.channel.path_loss_exponent = n_p;
  const double d0 = cfg.channel.reference_distance_m;
  const int stops = static_cast<int>(std::floor(max_d / step + 1e-9));

  // Per stop and walk: the received RSSI values in dBm.
  std::vector<std::vector<std::vector<double>>> rssi(stops, std::vector<std::vector<double>>(walks));
  for (int w = 0; w < walks; ++w) {
    sim::kernel::Simulator sim;
    sim::kernel::RandomStreams streams(seed);
    sim::radio::Medium medium(sim, cfg, streams);
    Point2D robot{};
    const double heading = 2.0 * std::numbers::pi * w / walks;
    auto& rx = medium.add_node(1, [&] { return robot; });
    auto& mote = medium.add_node(static_cast<std::uint16_t>(100 + w), [] { return Point2D{}; });
    int stop = 0;
    rx.set_receive_handler([&](const core::ports::ReceivedFrame& f) {
      rssi[stop][w].push_back(f.rssi_register + cfg.phy.rssi_offset_dbm);
    });
    for (stop = 0; stop < stops; ++stop) {
      const double d = step * (stop + 1);
      robot = {d * std::cos(heading), d * std::sin(heading)};
      for (int k = 0; k < packets; ++k) {
        mote.send(core::ports::RadioFrame{0, 0xFFFF, 0x51, std::vector<std::uint8_t>(12, 0)});
        sim.run();
      }
    }
  }

  // Least squares on stop means: P = A + n_p * x, x = -10 log10(d / d0).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  std::vector<std::pair<double, double>> points;
  for (int s = 0; s < stops; ++s)
    for (int w = 0; w < walks; ++w) {
      if (rssi[s][w].empty()) continue;
      double mean = 0;
      for (double v : rssi[s][w]) mean += v;
      mean /= static_cast<double>(rssi[s][w].size());
      const double x = -10.0 * std::log10(step * (s + 1) / d0);
      points.emplace_back(x, mean);
      sx += x, sy += mean, sxx += x * x, sxy += x * mean, ++n;
    }
  const double fit_np = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double fit_a = (sy - fit_np * sx) / n;
  double ss = 0;
  for (const auto& [x, y] : points) ss += (y - fit_a - fit_np * x) * (y - fit_a - fit_np * x);
  const double fit_sigma = std::sqrt(ss / (n - 2));

  const double err_np = 100.0 * (fit_np - n_p) / n_p;
  const double err_sigma = 100.0 * (fit_sigma - sigma_db) / sigma_db;
  std::printf("calibration: %d walks x %d stops x %d packets, seed %llu\n", walks, stops, packets,
              static_cast<unsigned long long>(seed));
  std::printf("fitted A       = %.2f dBm (configured %.2f; fading's mean dB offset lowers it slightly)\n", fit_a,
              cfg.channel.reference_power_dbm);
  std::printf("fitted n_p     = %.3f (configured %.3f, error %+.1f %%)\n", fit_np, n_p, err_np);
  std::printf("fitted sigma   = %.3f dB (configured %.3f, error %+.1f %%)\n", fit_sigma, sigma_db, err_sigma);

  // Per-packet range error through the fitted eq. (1), RMS over walks and packets at each distance.
  std::vector<std::pair<double, double>> table;
  std::printf("distance_m  sigma_m  analytic_m\n");
  for (int s = 0; s < stops; ++s) {
    const double d = step * (s + 1);
    double se = 0;
    int k = 0;
    for (int w = 0; w < walks; ++w)
      for (double p : rssi[s][w]) {
        const double est = d0 * std::pow(10.0, (fit_a - p) / (10.0 * fit_np));
        se += (est - d) * (est - d), ++k;
      }
    if (k == 0) continue;
    const double sigma_m = std::sqrt(se / k);
    table.emplace_back(d, sigma_m);
    std::printf("%10.2f  %7.3f  %9.3f\n", d, sigma_m, d * std::numbers::ln10 * fit_sigma / (10.0 * fit_np));
  }
  if (!out.empty()) {
    std::ofstream f(out);
    if (!f) {
      std::cerr << "bench_radio_calibration: cannot write '" << out << "'\n";
      return 2;
    }
    f << "distance_m,sigma_m\n";
    for (const auto& [d, s] : table) f << d << ',' << s << '\n';
    std::printf("wrote %s (%zu rows)\n", out.c_str(), table.size());
  }
  const bool ok = std::abs(err_np) <= 10.0 && std::abs(err_sigma) <= 10.0;
  std::printf("%s: n_p and sigma %s within 10 %% of the configured values\n", ok ? "PASS" : "FAIL",
              ok ? "recovered" : "NOT recovered");
  return ok ? 0 : 1;
}
