#pragma once
// Plots of a batch as PNG files in DIR/plots/, drawn by matplotlib: the batch writes the numbers
// (plot_data.json) and a small script (make_plots.py) and runs it with the Python of python_interpreter.hpp
// ($SMARTOBJ_PYTHON, else python3 on PATH). Only the plots whose data exist are drawn:
//   error_cdf.png         CDF per variant of every localised mote's error in every run (pooled), or when no
//                         mote is localised of the runs' odometry_final_error_m (one value per run)
//   mote_errors.png       mean error per mote with its 95 % CI, per variant
//   error_vs_sigma.png    mean error against a varied key whose name contains "sigma"
//   recognition_vs_blur.png  recognition rate against a varied key whose name contains "blur" or "exposure"
// A missing Python or matplotlib is a warning, never a failure of the batch.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sim/batch/collect.hpp"
#include "sim/batch/python_interpreter.hpp"
#include "sim/batch/summary.hpp"

namespace smartobj::sim::batch {

// The JSON the script reads (deterministic); exposed for tests.
std::string plot_data_json(const std::vector<VariantData>& data, const Summary& summary);
// Writes the data and script, runs the script with `python`; returns the number of PNG files made (0 on any
// problem, after a warning on `warn` that says what to do).
int make_plots(const std::filesystem::path& dir, const std::vector<VariantData>& data, const Summary& summary,
               std::ostream& warn, const PythonChoice& python);

}  // namespace smartobj::sim::batch
