#pragma once
// Batch progress on stderr: a redrawn bar with ETA on a terminal, one plain line per finished run
// otherwise (logs, Slurm output files). Wall-clock only; never reaches any result file.
#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace smartobj::sim::batch {

class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, bool tty);
  void finished(const std::string& what, bool ok);  // one more run finished (ok or failed)
  void done();                                      // ends the bar's line

 private:
  std::string eta_text() const;
  std::ostream& out_;
  std::size_t total_, finished_ = 0, failed_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

std::string format_duration(double seconds);  // "1h02m", "3m05s", "12s"

}  // namespace smartobj::sim::batch
