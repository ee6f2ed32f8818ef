#include "sim/batch/report.hpp"

#include "sim/batch/collect.hpp"
#include "sim/batch/plots.hpp"
#include "sim/batch/runs_table.hpp"
#include "sim/batch/summary.hpp"

namespace smartobj::sim::batch {

void summarise_folder(const std::filesystem::path& dir, std::ostream& out, std::ostream& warnings) {
  const std::vector<VariantData> data = collect(dir);
  const Summary summary = summarise(data);
  write_summary(dir, summary);
  write_runs_table(dir, data);
  const int pngs = make_plots(dir, data, summary, warnings, choose_python_from_environment());
  out << console_text(summary) << "\nSummary: " << (dir / "summary.md").string() << ", "
      << (dir / "summary.csv").string() << ", "
      << (dir / "runs.csv").string();
  if (pngs > 0) out << "; " << pngs << " plot(s) in " << (dir / "plots").string();
  out << "\n";
}

}  // namespace smartobj::sim::batch
