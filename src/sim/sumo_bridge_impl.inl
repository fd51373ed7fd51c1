// The SumoBridge implementation, written once for both SUMO client libraries. Included by
// sumo_bridge_libsumo.cpp and sumo_bridge_libtraci.cpp, which define namespace `sumo_api` as an alias of
// `libsumo` or `libtraci` (the two expose the same API) and XPMARL_BRIDGE_CLASS.
// Not a header: the two client libraries cannot share a translation unit.

namespace xpmarl {
namespace {

Vec2 toVec2(const libsumo::TraCIPosition& p) { return Vec2(p.x, p.y); }

class XPMARL_BRIDGE_CLASS final : public SumoBridge {
 public:
  XPMARL_BRIDGE_CLASS() = default;
  ~XPMARL_BRIDGE_CLASS() override { close(); }

  void markOpen() { open_ = true; }

  std::string version() override {
    return guard("Simulation.getVersion", "", [&] { return sumo_api::Simulation::getVersion().second; });
  }
  void step() override {
    guard("Simulation.step", "", [&] { sumo_api::Simulation::step(); });
  }
  double time() override {
    return guard("Simulation.getTime", "", [&] { return sumo_api::Simulation::getTime(); });
  }

  std::vector<LaneData> lanes() override {
    return guard("Lane", "", [&] {
      std::vector<LaneData> out;
      for (const std::string& id : sumo_api::Lane::getIDList()) {
        LaneData lane;
        lane.id = id;
        lane.edge_id = sumo_api::Lane::getEdgeID(id);
        lane.internal = !id.empty() && id[0] == ':';
        for (const auto& p : sumo_api::Lane::getShape(id).value) lane.shape_world.push_back(toVec2(p));
        lane.width = sumo_api::Lane::getWidth(id);
        lane.length = sumo_api::Lane::getLength(id);
        for (const auto& c : sumo_api::Lane::getLinks(id)) lane.links.push_back({c.approachedLane, c.approachedInternal});
        out.push_back(std::move(lane));
      }
      return out;
    });
  }
  std::string edgeParameter(const std::string& edge_id, const std::string& key) override {
    return guard("Edge.getParameter", edge_id, [&] { return sumo_api::Edge::getParameter(edge_id, key); });
  }
  std::vector<std::string> routeIds() override {
    return guard("Route.getIDList", "", [&] { return sumo_api::Route::getIDList(); });
  }
  std::vector<std::string> routeEdges(const std::string& route_id) override {
    return guard("Route.getEdges", route_id, [&] { return sumo_api::Route::getEdges(route_id); });
  }
  std::vector<std::string> vehicleTypeIds() override {
    return guard("VehicleType.getIDList", "", [&] { return sumo_api::VehicleType::getIDList(); });
  }

  std::vector<std::string> vehicleIds() override {
    return guard("Vehicle.getIDList", "", [&] { return sumo_api::Vehicle::getIDList(); });
  }
  VehicleData vehicle(const std::string& id) override {
    return guard("Vehicle.get*", id, [&] {
      VehicleData v;
      v.id = id;
      v.front_world = toVec2(sumo_api::Vehicle::getPosition(id));
      v.yaw = sumoAngleToYaw(sumo_api::Vehicle::getAngle(id));
      v.speed = sumo_api::Vehicle::getSpeed(id);
      v.length = sumo_api::Vehicle::getLength(id);
      v.width = sumo_api::Vehicle::getWidth(id);
      v.lane_id = sumo_api::Vehicle::getLaneID(id);
      return v;
    });
  }
  void addVehicle(const std::string& id, const std::string& route_id, const std::string& type_id,
                  const std::string& depart_pos, double depart_speed) override {
    guard("Vehicle.add", id, [&] {
      sumo_api::Vehicle::add(id, route_id, type_id, "now", "first", depart_pos, std::to_string(depart_speed));
    });
  }
  void addRoute(const std::string& route_id, const std::vector<std::string>& edges) override {
    guard("Route.add", route_id, [&] { sumo_api::Route::add(route_id, edges); });
  }
  void setRoute(const std::string& id, const std::vector<std::string>& edges) override {
    guard("Vehicle.setRoute", id, [&] { sumo_api::Vehicle::setRoute(id, edges); });
  }
  void removeVehicle(const std::string& id) override {
    guard("Vehicle.remove", id, [&] { sumo_api::Vehicle::remove(id); });
  }
  void detachFromSumoControl(const std::string& id) override {
    guard("Vehicle.setSpeedMode", id, [&] {
      sumo_api::Vehicle::setSpeedMode(id, 0);
      sumo_api::Vehicle::setLaneChangeMode(id, 0);
    });
  }
  void placeVehicle(const std::string& id, const std::string& edge_id, int lane_index, const Vec2& front_world,
                    double yaw, double speed) override {
    guard("Vehicle.moveToXY", id, [&] {
      // keepRoute 3 = bit 0 (map onto the vehicle's own route only, so direction and lane stay those of its
      // path) + bit 1 (keep the exact x,y even where it is off the lane centre or off the road).
      sumo_api::Vehicle::moveToXY(id, edge_id, lane_index, front_world.x(), front_world.y(), yawToSumoAngle(yaw),
                                  3, 1.0);
      sumo_api::Vehicle::setSpeed(id, std::max(0.0, speed));
    });
  }
  std::vector<SumoCollision> collisions() override {
    return guard("Simulation.getCollisions", "", [&] {
      std::vector<SumoCollision> out;
      for (const auto& c : sumo_api::Simulation::getCollisions()) out.push_back({c.collider, c.victim, c.type, c.lane});
      return out;
    });
  }
  std::vector<std::string> arrivedIds() override {
    return guard("Simulation.getArrivedIDList", "", [&] { return sumo_api::Simulation::getArrivedIDList(); });
  }

  void fitViewToNetwork() override {
    guard("GUI.setBoundary", kView, [&] {
      const auto bounds = sumo_api::Simulation::getNetBoundary().value;
      if (bounds.size() < 2) return;
      const double margin = 0.02 * std::max(bounds[1].x - bounds[0].x, bounds[1].y - bounds[0].y);
      sumo_api::GUI::setBoundary(kView, bounds[0].x - margin, bounds[0].y - margin, bounds[1].x + margin,
                                 bounds[1].y + margin);
    });
  }
  void setVehicleColor(const std::string& id, const SumoColor& c) override {
    guard("Vehicle.setColor", id, [&] { sumo_api::Vehicle::setColor(id, libsumo::TraCIColor(c.r, c.g, c.b, c.a)); });
  }
  void setPolyline(const std::string& id, const std::vector<Vec2>& points_world, const SumoColor& c, double width,
                   int layer) override {
    guard("Polygon", id, [&] {
      libsumo::TraCIPositionVector shape;
      for (const Vec2& p : points_world) {
        libsumo::TraCIPosition q;
        q.x = p.x();
        q.y = p.y();
        shape.value.push_back(q);
      }
      const libsumo::TraCIColor color(c.r, c.g, c.b, c.a);
      if (polylines_.insert(id).second) {
        sumo_api::Polygon::add(id, shape, color, false, "xpmarl", layer, width);
      } else {
        sumo_api::Polygon::setShape(id, shape);
        sumo_api::Polygon::setColor(id, color);
      }
    });
  }
  void removePolyline(const std::string& id, int layer) override {
    if (polylines_.erase(id) == 0) return;
    guard("Polygon.remove", id, [&] { sumo_api::Polygon::remove(id, layer); });
  }
  void screenshot(const std::string& png_file) override {
    guard("GUI.screenshot", png_file, [&] { sumo_api::GUI::screenshot(kView, png_file); });
  }

  void close() override {
    if (!open_) return;
    polylines_.clear();
    open_ = false;
    try {
      sumo_api::Simulation::close();
    } catch (const std::exception&) {
      // Closing a connection whose server already went away: nothing is left to release.
    }
    onClosed();
  }

 private:
  template <class F>
  auto guard(const char* call, const std::string& object, F&& f) -> decltype(f()) {
    if (!open_) throw SumoError(std::string("SUMO ") + call + ": the simulation is closed");
    const auto named = [&] { return std::string("SUMO ") + call + (object.empty() ? "" : " '" + object + "'") + ": "; };
    try {
      return f();
    } catch (const libsumo::TraCIException& e) {
      throw SumoError(named() + e.what());
    } catch (const libsumo::FatalTraCIError& e) {
      open_ = false;
      onClosed();
      throw SumoError(std::string("SUMO connection lost in ") + call + ": " + e.what());
    } catch (const std::exception& e) {
      // SUMO's own errors (ProcessError: a vehicle it cannot insert as its route file says, a failed internal
      // check) pass through libsumo as plain exceptions.
      throw SumoError(named() + e.what());
    }
  }
  void onClosed();

  static constexpr const char* kView = "View #0";  // sumo-gui's first (default) view
  bool open_ = false;
  std::set<std::string> polylines_;  // drawn by setPolyline and not removed
};

}  // namespace
}  // namespace xpmarl
