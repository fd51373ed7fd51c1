#pragma once
// The one door to SUMO: embedded libsumo (the default) or a TraCI connection through libtraci, behind one
// interface. libsumo holds one global simulation per process; SumoBridge::open is the only place that knows
// it and refuses a second embedded simulation while one is alive.
// Conventions at this boundary: positions in metres in the network's own coordinates; SUMO reports a
// vehicle's FRONT BUMPER, returned here as front_world; SUMO's navigation angle (degrees, 0 = north,
// clockwise) is converted to yaw (radians, counter-clockwise from +x). Every SUMO failure is rethrown as
// SumoError with the call and the object that failed.
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/vec2.h"
#include "map/lane_data.h"

namespace xpmarl {

struct SumoError : Error {
  using Error::Error;
};

struct SumoConnectionDef {
  enum class Mode { Embedded, Remote, Gui };
  Mode mode = Mode::Embedded;
  std::string host = "127.0.0.1";  // Remote: a SUMO server started with --remote-port
  int port = 0;                    // Remote: its port; Gui: 0 picks a free one
  int client_order = 0;            // Remote: > 0 sets our execution order among the server's clients
  std::string net_file;            // Embedded / Gui
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;
  double step_length = 0.05;
  int seed = 0;
  std::string fcd_output;          // empty: no FCD
  int fcd_precision = 6;           // decimals of positions in FCD (SUMO's default 2 is 1 cm)
  std::string log_file;            // SUMO's warnings and errors; empty: warnings off
  // Seconds a SUMO-driven vehicle may wait before SUMO teleports it; -1 (default): never. CAVs stand
  // still when their policy says so, and a teleported CAV would break the co-simulation.
  double time_to_teleport = -1;
  std::vector<std::string> extra_args;
};

struct VehicleData {
  std::string id;
  Vec2 front_world{0, 0};
  double yaw = 0;
  double speed = 0;
  double length = 0;
  double width = 0;
  std::string lane_id;
};

struct SumoColor {
  unsigned char r = 0, g = 0, b = 0, a = 255;
};

struct SumoCollision {
  std::string collider;
  std::string victim;
  std::string type;
  std::string lane;
};

class SumoBridge {
 public:
  static std::unique_ptr<SumoBridge> open(const SumoConnectionDef& def);
  virtual ~SumoBridge() = default;

  virtual std::string version() = 0;
  virtual void step() = 0;       // one simulation step of step_length
  virtual double time() = 0;     // seconds

  // Network, as loaded.
  virtual std::vector<LaneData> lanes() = 0;
  virtual std::string edgeParameter(const std::string& edge_id, const std::string& key) = 0;
  virtual std::vector<std::string> routeIds() = 0;
  virtual std::vector<std::string> routeEdges(const std::string& route_id) = 0;
  virtual std::vector<std::string> vehicleTypeIds() = 0;

  // Vehicles.
  virtual std::vector<std::string> vehicleIds() = 0;
  virtual VehicleData vehicle(const std::string& id) = 0;
  virtual void addVehicle(const std::string& id, const std::string& route_id, const std::string& type_id,
                          const std::string& depart_pos, double depart_speed) = 0;
  virtual void addRoute(const std::string& route_id, const std::vector<std::string>& edges) = 0;
  // Replaces a vehicle's route; the first edge must be the one it is on.
  virtual void setRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  virtual void removeVehicle(const std::string& id) = 0;
  // Takes the vehicle out of SUMO's car-following and lane changing for good: it moves only when placed.
  virtual void detachFromSumoControl(const std::string& id) = 0;
  // Puts the vehicle's front bumper exactly at front_world, heading yaw, on (edge_id, lane_index) of its
  // route; it stays on that lane in SUMO's bookkeeping so SUMO-driven followers react to it.
  virtual void placeVehicle(const std::string& id, const std::string& edge_id, int lane_index,
                            const Vec2& front_world, double yaw, double speed) = 0;
  virtual std::vector<SumoCollision> collisions() = 0;      // of the last step
  virtual std::vector<std::string> arrivedIds() = 0;        // in the last step

  // Drawing in sumo-gui (Mode::Gui; an embedded SUMO has no view, and these throw SumoError there).
  virtual void fitViewToNetwork() = 0;  // the whole network in the view, with a small margin
  virtual void setVehicleColor(const std::string& id, const SumoColor& color) = 0;
  // Draws (or moves and recolours) an open polyline; width in metres, layer above 0 draws over the roads.
  virtual void setPolyline(const std::string& id, const std::vector<Vec2>& points_world, const SumoColor& color,
                           double width, int layer) = 0;
  virtual void removePolyline(const std::string& id, int layer) = 0;
  // sumo-gui writes the PNG once it has drawn the next simulation step.
  virtual void screenshot(const std::string& png_file) = 0;

  virtual void close() = 0;
};

// SUMO angle (degrees, 0 = north, clockwise) <-> yaw (radians, 0 = +x, counter-clockwise).
double sumoAngleToYaw(double angle_deg);
double yawToSumoAngle(double yaw);

}  // namespace xpmarl
