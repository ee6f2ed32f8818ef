#include "sim/batch/progress.hpp"

#include <cmath>
#include <cstdio>

namespace smartobj::sim::batch {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

Progress::Progress(std::ostream& out, std::size_t total, bool tty)
    : out_(out), total_(total), tty_(tty), start_(std::chrono::steady_clock::now()) {
  if (tty_ && total_ > 0) finished_ = 0, out_ << "\r[" << std::string(30, ' ') << "] 0/" << total_ << std::flush;
}

std::string Progress::eta_text() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (finished_ == 0) return "elapsed " + format_duration(elapsed);
  const double eta = elapsed / static_cast<double>(finished_) * static_cast<double>(total_ - finished_);
  return "elapsed " + format_duration(elapsed) + ", ETA " + format_duration(eta);
}

void Progress::finished(const std::string& what, bool ok) {
  ++finished_;
  if (!ok) ++failed_;
  const std::string failed = failed_ ? ", " + std::to_string(failed_) + " failed" : "";
  if (tty_) {
    const std::size_t width = 30;
    const std::size_t filled = total_ ? finished_ * width / total_ : width;
    out_ << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << finished_ << "/" << total_
         << failed << "  " << eta_text() << "   " << std::flush;
  } else {
    out_ << "mc: " << finished_ << "/" << total_ << " " << (ok ? "done " : "FAILED ") << what << failed << " ("
         << eta_text() << ")\n"
         << std::flush;
  }
}

void Progress::done() {
  if (tty_ && total_ > 0) out_ << "\n" << std::flush;
}

}  // namespace smartobj::sim::batch
