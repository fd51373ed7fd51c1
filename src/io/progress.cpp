#include "io/progress.h"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace xpmarl {

ProgressLine::ProgressLine(std::ostream* out, ProgressDef def)
    : out_(out), def_(std::move(def)), start_(std::chrono::steady_clock::now()), last_(start_) {
  if (def_.rate_unit.empty()) def_.rate_unit = def_.what;
  if (def_.eta_to <= 0) def_.eta_to = def_.total;
}

ProgressLine::~ProgressLine() {
  if (open_) *out_ << std::endl;
}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(std::int64_t done, const std::string& detail) {
  if (!out_) return;
  if (def_.redraw) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < def_.interval_s) return;
    last_ = now;
  }
  print(done, detail);
}

void ProgressLine::finish(std::int64_t done, const std::string& detail) {
  if (!out_) return;
  print(done, detail);
  if (def_.redraw) *out_ << std::endl;
  open_ = false;
}

void ProgressLine::print(std::int64_t done, const std::string& detail) {
  const double t = elapsedSeconds();
  const double items_per_s = t > 0 ? static_cast<double>(done - def_.first) / t : 0.0;
  const double eta = items_per_s > 0 ? static_cast<double>(def_.eta_to - done) / items_per_s : -1.0;
  char line[200];
  std::snprintf(line, sizeof line, "%s %lld/%lld  %.0f %s/s  elapsed %s  ETA %s", def_.what.c_str(),
                static_cast<long long>(done), static_cast<long long>(def_.total), items_per_s * def_.rate_per_item,
                def_.rate_unit.c_str(), formatDuration(t).c_str(), formatDuration(done >= def_.eta_to ? 0 : eta).c_str());
  std::string text = line;
  if (!detail.empty()) text += "  " + detail;
  if (def_.redraw) {
    *out_ << "\r" << text << "   " << std::flush;  // the blanks wipe the tail of a longer previous line
    open_ = true;
  } else {
    *out_ << text << std::endl;
  }
}

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
    return buf;
  }
  const long v = std::lround(s);
  if (v < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", v / 60, v % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", v / 3600, (v % 3600) / 60, v % 60);
  return buf;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace xpmarl
