#include "sim/sumo_bridge.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/sumo_bridge_backends.h"

namespace xpmarl {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::string step_text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

std::vector<std::string> commandLine(const SumoConnectionDef& def, const std::string& binary) {
  std::vector<std::string> args{binary, "--net-file", def.net_file};
  if (!def.route_files.empty()) args.insert(args.end(), {"--route-files", joined(def.route_files)});
  if (!def.additional_files.empty()) args.insert(args.end(), {"--additional-files", joined(def.additional_files)});
  args.insert(args.end(), {"--step-length", step_text(def.step_length), "--seed", std::to_string(def.seed),
                           // SUMO's own collision bookkeeping, recorded next to ours: warn and keep going.
                           "--collision.action", "warn", "--collision.check-junctions", "true",
                           "--collision.mingap-factor", "0", "--no-step-log", "true",
                           "--duration-log.disable", "true", "--time-to-teleport", step_text(def.time_to_teleport)});
  if (def.log_file.empty())
    args.insert(args.end(), {"--no-warnings", "true"});
  else
    args.insert(args.end(), {"--error-log", def.log_file});
  if (!def.fcd_output.empty())
    args.insert(args.end(), {"--fcd-output", def.fcd_output, "--precision", std::to_string(def.fcd_precision)});
  args.insert(args.end(), def.extra_args.begin(), def.extra_args.end());
  return args;
}

// SUMO prints load errors on stderr (several lines) before libsumo throws a bare "Process Error". This
// captures them so the caller gets one line naming the file and the problem.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    char path[] = "/tmp/xpmarl-sumo-stderr-XXXXXX";
    fd_ = mkstemp(path);
    if (fd_ < 0) return;
    unlink(path);
    saved_ = dup(STDERR_FILENO);
    dup2(fd_, STDERR_FILENO);
  }
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    if (fd_ < 0) return "";
    std::string out;
    lseek(fd_, 0, SEEK_SET);
    char buf[4096];
    for (ssize_t n; (n = read(fd_, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
    close(fd_);
    fd_ = -1;
    return out;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  int fd_ = -1;
  int saved_ = -1;
};

}  // namespace

std::unique_ptr<SumoBridge> SumoBridge::open(const SumoConnectionDef& def) {
  if (!(def.step_length > 0)) throw SumoError("SUMO step length must be positive");
  switch (def.mode) {
    case SumoConnectionDef::Mode::Remote:
      return connectLibtraci(def.host, def.port, def.client_order);
    case SumoConnectionDef::Mode::Gui: {
      const char* display = std::getenv("DISPLAY");
      const char* wayland = std::getenv("WAYLAND_DISPLAY");
      if ((!display || !*display) && (!wayland || !*wayland))
        throw SumoError("--gui needs a display: DISPLAY is not set (run without --gui, or under X/Xvfb)");
      // Run at once and close the window at the end instead of waiting for the user's start button.
      std::vector<std::string> args = commandLine(def, "sumo-gui");
      args.insert(args.end(), {"--start", "true", "--quit-on-end", "true", "--window-size", "1280,960"});
      return startLibtraci(args, def.port);
    }
    case SumoConnectionDef::Mode::Embedded:
      break;
  }
  StderrCapture capture;
  try {
    auto bridge = openLibsumo(commandLine(def, "sumo"));
    std::string noise = capture.text();
    if (!noise.empty()) std::fputs(noise.c_str(), stderr);
    return bridge;
  } catch (const SumoError& e) {
    std::string said = oneLine(capture.text());
    if (said.empty()) said = oneLine(e.what());
    std::string files = "net " + def.net_file;
    if (!def.route_files.empty()) files += ", routes " + joined(def.route_files);
    if (!def.additional_files.empty()) files += ", additional " + joined(def.additional_files);
    throw SumoError("SUMO could not load the simulation (" + files + "): " + said);
  }
}

double sumoAngleToYaw(double angle_deg) { return (90.0 - angle_deg) * M_PI / 180.0; }
double yawToSumoAngle(double yaw) {
  double a = 90.0 - yaw * 180.0 / M_PI;
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

}  // namespace xpmarl
