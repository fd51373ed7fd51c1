#pragma once
// `xpmarl-sumo --events-output FILE`: one CSV row per spawn and per agent in a collision, with the columns
// the reference's event dumps have (../shared/reference-data/cpm_intersection_m2_training/), so that where
// and how episodes end can be compared event by event (evaluation/compare_events.py).
// Columns: step (0-based control step; -1 for the placements of the first reset), episode_step, episode,
// event (spawn | collision | end | failed: one last row; end: its step is the run's last; failed: its step is the
// one that failed, the rows before it are complete), agent, reason (spawns: reset, collision, entry, exit), aa, al, av (collision
// kinds, 0/1), x, y, yaw, speed, path (route name), spawn_point, spawn_reason, steps_since_spawn,
// closest_point, s_along_path, dist_left_min, dist_right_min, dist_ref_path, act_speed, act_steer, vehicle (the
// SUMO vehicle of an agent-vehicle collision), contact (cav_into_vehicle, vehicle_into_cav, crossing, lateral).
// World frame, metres, radians, m/s. Collision rows are read right after the step, before re-spawns.
#include <fstream>
#include <string>
#include <vector>

#include "env/xp_env.h"

namespace xpmarl {

class EventLog {
 public:
  explicit EventLog(const std::string& path);  // throws Error if the file cannot be written
  // The placements of a reset (step -1 for the first one).
  void reset(const XpEnv& env, int step, int episode);
  // The collisions and re-spawns of one step; actions are the commands of that step.
  void step(const XpEnv& env, int step, int episode, const std::vector<CavCommand>& actions);
  // Writes the end row (steps = control steps run) and flushes; throws Error if writing failed.
  void close(int steps);
  // For a run that failed at `step`: writes the failed row and flushes; throws Error if writing failed.
  void fail(int step);

 private:
  void finish(const std::string& row);
  void spawns(const XpEnv& env, const std::vector<SpawnRecord>& records, int step, int episode_step, int episode);
  std::string path_;
  std::ofstream out_;
};

}  // namespace xpmarl
