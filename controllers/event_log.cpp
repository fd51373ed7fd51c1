#include "event_log.h"

#include <iomanip>

#include "core/error.h"

namespace xpmarl {

EventLog::EventLog(const std::string& path) : path_(path), out_(path, std::ios::trunc) {
  if (!out_) throw Error("--events-output '" + path + "': cannot write");
  out_ << "step,episode_step,episode,event,agent,reason,aa,al,av,x,y,yaw,speed,path,spawn_point,spawn_reason,"
          "steps_since_spawn,closest_point,s_along_path,dist_left_min,dist_right_min,dist_ref_path,act_speed,"
          "act_steer,vehicle,contact\n";
  out_ << std::setprecision(6) << std::fixed;
}

void EventLog::spawns(const XpEnv& env, const std::vector<SpawnRecord>& records, int step, int episode_step,
                      int episode) {
  for (const SpawnRecord& s : records)
    out_ << step << ',' << episode_step << ',' << episode << ",spawn," << s.agent << ','
         << spawnReasonName(s.reason) << ",,,," << s.position_world.x() << ',' << s.position_world.y() << ','
         << s.yaw << ',' << s.speed << ',' << env.sim().paths()[s.path].name << ',' << s.point << ",,,,,,,,,,,\n";
}

void EventLog::reset(const XpEnv& env, int step, int episode) { spawns(env, env.last().spawns, step, 0, episode); }

void EventLog::step(const XpEnv& env, int step, int episode, const std::vector<CavCommand>& actions) {
  const EnvStep& s = env.last();
  for (const CollisionRecord& c : s.collision_records)
    out_ << step << ',' << s.step << ',' << episode << ",collision," << c.agent << ",," << c.agent_agent << ','
         << c.agent_lane << ',' << c.agent_vehicle << ',' << c.position_world.x() << ',' << c.position_world.y()
         << ',' << c.yaw << ',' << c.speed << ',' << env.sim().paths()[c.path].name << ',' << c.spawn_point << ','
         << spawnReasonName(c.spawn_reason) << ',' << c.steps_since_spawn << ',' << c.closest_index << ','
         << c.s_along_path << ',' << c.bounds.left << ',' << c.bounds.right << ',' << c.center_distance << ','
         << actions[c.agent].speed << ',' << actions[c.agent].steering << ',' << c.vehicle_id << ','
         << (c.agent_vehicle ? contactKindName(c.contact) : "") << '\n';
  spawns(env, s.spawns, step, s.step, episode);
  if (!out_) throw Error("--events-output '" + path_ + "': write failed");
}

void EventLog::close(int steps) { finish(std::to_string(steps - 1) + ",,,end,,,,,,,,,,,,,,,,,,,,,,\n"); }

void EventLog::fail(int step) { finish(std::to_string(step) + ",,,failed,,,,,,,,,,,,,,,,,,,,,,\n"); }

void EventLog::finish(const std::string& row) {
  out_ << row;
  out_.flush();
  if (!out_) throw Error("--events-output '" + path_ + "': write failed");
  out_.close();
}

}  // namespace xpmarl
