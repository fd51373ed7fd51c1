#include "io/progress.h"

#include <cstdio>

namespace xpmarl {

ProgressLine::ProgressLine(std::ostream* out, std::int64_t total, std::string unit, double interval_s)
    : out_(out), total_(total), unit_(std::move(unit)), interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(std::int64_t done) {
  if (!out_) return;
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  print(done);
}

void ProgressLine::finish(std::int64_t done) {
  if (!out_) return;
  print(done);
  *out_ << "\n";
  out_->flush();
}

void ProgressLine::print(std::int64_t done) {
  const double t = elapsedSeconds();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "\r%lld/%lld %s  %.0f %s/s  elapsed %.1f s  ETA %.1f s   ",
                static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(), rate, unit_.c_str(), t,
                eta);
  *out_ << line;
  out_->flush();
}

}  // namespace xpmarl
