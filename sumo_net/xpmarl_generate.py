#!/usr/bin/python3
"""xpmarl-generate: a CPM-scale SUMO scenario in one command, on SUMO's own tools.

    xpmarl-generate --type grid|spider|random --out DIR [--name NAME] [--seed N] [--agents 30]
                    [--vehicles-per-km D | --vehicles-per-hour R] [--steps 1200] [options]

Writes into DIR (NAME defaults to the type):
  NAME.net.xml          netgenerate's network at CPM scale: 0.15 m lanes (2 per direction by default, so
                        a direction's corridor is 0.30 m as on the CPM map), 1 m/s, junction radius 0.6 m,
                        no U-turns, no traffic lights; every movement from every lane (lane k to lane k, as at
                        the CPM intersection); grids get attached border edges so no corner is a bare bend
  NAME.cav.rou.xml      named routes cav_0.. (the CAVs' reference paths): seeded random walks over the
                        network's lane connections, no junction twice, no two-road bend, at least
                        --route-length metres
  NAME.traffic.rou.xml  SUMO traffic (randomTrips.py + duarouter: vehicles with embedded routes), or none
  NAME.vtypes.add.xml   the cpm_lab vehicle type (0.16 m x 0.08 m), for CAVs and traffic
  NAME.json             the scenario: xpmarl-sumo --scenario DIR/NAME.json, xpmarl-eval --scenario ...
  NAME.generate.json    how it was made: every parameter, the seeds, the lane length, the drivability
                        check and the connections it removed

Drivability: the CPM vehicle (kinematic bicycle, wheelbase 0.16 m, CG in the middle, steering <= 35 deg) cannot
follow a curve tighter than sqrt(l_r^2 + (L / tan(delta_max))^2) = 0.242 m at its CG. Every internal lane's
curvature radius is measured (arc of at least 0.08 m over its heading change); connections whose lanes are
tighter are deleted from the network (the whole movement, every lane of it) and netconvert runs again, until
none is left. If that disconnects the
network so far that no CAV route of the asked length exists, it says so and exits 2.

Density: --vehicles-per-hour R inserts R SUMO vehicles per hour (randomTrips --insertion-rate);
--vehicles-per-km D aims at D vehicles per km of lane on average, converting with the trips' mean travel time
(rate = D * lane_km / mean_trip_seconds); NAME.generate.json states both numbers. Same arguments and seed give
the same files (netgenerate, randomTrips and the route walk are seeded).

Errors (bad arguments, SUMO tool failures, an undrivable result) are one line on stderr, exit 2.
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

PROG = "xpmarl-generate"
SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")
sys.path.insert(0, os.path.join(SUMO_HOME, "tools"))

VTYPES = """<?xml version="1.0" encoding="UTF-8"?>
<!-- written by xpmarl-generate: the CPM Lab vehicle, as sumo_net/cpm_vtypes.add.xml -->
<additional>
    <vType id="cpm_lab" vClass="passenger" length="0.16" width="0.08" height="0.1" minGap="0.05"
           maxSpeed="1.0" accel="2.0" decel="2.5" emergencyDecel="5.0" apparentDecel="2.5"
           sigma="0" tau="0.5" speedFactor="1" speedDev="0" carFollowModel="Krauss"
           laneChangeModel="LC2013" guiShape="passenger" color="0,0.6,1"/>
</additional>
"""


class BadInput(Exception):
    """One line for stderr."""


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise BadInput(message + " (see --help)")


def positive(kind):
    def check(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a {kind.__name__}")
        if v <= 0:
            raise argparse.ArgumentTypeError(f"'{text}' must be > 0")
        return v
    return check


def seed_number(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer")
    if not 0 <= v < 2**31 - 2:  # netgenerate and randomTrips take 32-bit seeds; randomTrips gets seed + 2
        raise argparse.ArgumentTypeError(f"'{text}' must be in 0 .. 2147483644")
    return v


def non_negative(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if v < 0 or not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"'{text}' must be >= 0")
    return v


def parse_args(argv):
    p = Parser(prog=PROG, description=__doc__.split("\n")[0],
               epilog="Writes DIR/NAME.{net.xml,cav.rou.xml,traffic.rou.xml,vtypes.add.xml,json,generate.json}.")
    p.add_argument("--type", choices=("grid", "spider", "random"), required=True, help="netgenerate's network type")
    p.add_argument("--out", required=True, help="output directory (created)")
    p.add_argument("--name", help="file name stem (default: the type)")
    p.add_argument("--seed", type=seed_number, default=0, help="seed of netgenerate, randomTrips and the CAV routes")
    p.add_argument("--size", type=positive(int), default=4,
                   help="grid: junctions per side; spider: circles; random: 10 x size iterations (default 4)")
    p.add_argument("--spacing", type=positive(float), default=2.5, help="junction spacing in m (default 2.5)")
    p.add_argument("--lanes", type=positive(int), default=2, help="lanes per direction (default 2)")
    p.add_argument("--lane-width", type=positive(float), default=0.15, help="m (default 0.15, the CPM lane)")
    p.add_argument("--speed", type=positive(float), default=1.0, help="lane speed in m/s (default 1.0)")
    p.add_argument("--junction-radius", type=positive(float), default=0.6, help="m (default 0.6)")
    p.add_argument("--agents", type=positive(int), default=30, help="CAVs in the scenario (default 30)")
    p.add_argument("--routes", type=positive(int), default=40, help="CAV routes to write (default 40)")
    p.add_argument("--route-length", type=positive(float), default=8.0, help="metres per CAV route at least (default 8)")
    p.add_argument("--steps", type=positive(int), default=1200, help="episode steps of 50 ms (default 1200)")
    d = p.add_mutually_exclusive_group()
    d.add_argument("--vehicles-per-km", type=non_negative, default=None,
                   help="SUMO vehicles per km of lane, on average")
    d.add_argument("--vehicles-per-hour", type=non_negative, default=None, help="SUMO vehicles inserted per hour")
    p.add_argument("--wheelbase", type=positive(float), default=0.16, help="m, for the drivability check")
    p.add_argument("--max-steering-deg", type=positive(float), default=35.0, help="for the drivability check")
    return p.parse_args(argv)


def run(cmd, what):
    r = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, SUMO_HOME=SUMO_HOME))
    if r.returncode != 0:
        lines = (r.stderr or r.stdout).strip().splitlines()
        errors = [l for l in lines if l.startswith("Error:")]  # SUMO's tools end with "Quitting (on error)."
        raise BadInput(f"{what} failed: {(errors or lines or ['exit code ' + str(r.returncode)])[0]}")
    return r


def netgenerate_args(a, seed):
    common = ["--default.lanewidth", str(a.lane_width), "--default.lanenumber", str(a.lanes),
              "--default.speed", str(a.speed), "--default.junctions.radius", str(a.junction_radius),
              "--junctions.corner-detail", "10", "--junctions.internal-link-detail", "10",
              "--no-turnarounds", "true", "--tls.guess", "false", "--default-junction-type", "priority",
              "--seed", str(seed)]
    if a.type == "grid":
        return ["--grid", "--grid.number", str(a.size), "--grid.length", str(a.spacing),
                "--grid.attach-length", str(a.spacing)] + common
    if a.type == "spider":
        return ["--spider", "--spider.arm-number", "6", "--spider.circle-number", str(a.size),
                "--spider.space-radius", str(a.spacing), "--spider.omit-center", "true"] + common
    return ["--rand", "--rand.iterations", str(10 * a.size), "--rand.min-distance", str(a.spacing),
            "--rand.max-distance", str(2 * a.spacing), "--rand.min-angle", "60",
            # At most four roads per junction: with five or six, netconvert's internal lanes of one movement
            # stop running side by side, and a movement's corridor is no longer a road.
            "--rand.neighbor-dist5", "0", "--rand.neighbor-dist6", "0"] + common


def min_turn_radius(vehicle_wheelbase, max_steering_deg):
    to_axle = vehicle_wheelbase / math.tan(math.radians(max_steering_deg))
    return math.hypot(vehicle_wheelbase / 2, to_axle)


def lane_radius(shape, window=0.08):
    """Smallest arc / |heading change| over windows of at least `window` metres of the lane's shape."""
    segs = []
    for (x0, y0), (x1, y1) in zip(shape, shape[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        if length > 1e-9:
            segs.append((length, math.atan2(y1 - y0, x1 - x0)))
    best = math.inf
    for i in range(len(segs)):
        arc = 0.0
        for j in range(i + 1, len(segs)):
            arc += 0.5 * (segs[j - 1][0] + segs[j][0])
            if arc >= window:
                turn = abs((segs[j][1] - segs[i][1] + math.pi) % (2 * math.pi) - math.pi)
                if turn > 1e-9:
                    best = min(best, arc / turn)
                break
    return best


def tight_connections(net, r_min):
    """(from edge, to edge, from lane, to lane, radius) of every connection with an internal lane tighter than r_min."""
    out = []
    for edge in net.getEdges(withInternal=False):
        for conn in edge.getOutgoing().values():
            for c in conn:
                via = c.getViaLaneID()
                radius = math.inf
                while via:
                    lane = net.getLane(via)
                    radius = min(radius, lane_radius(lane.getShape()))
                    nxt = [o for o in lane.getOutgoing() if o.getViaLaneID()]
                    via = nxt[0].getViaLaneID() if nxt else ""
                if radius < r_min:
                    out.append((c.getFrom().getID(), c.getTo().getID(), c.getFromLane().getIndex(),
                                c.getToLane().getIndex(), radius))
    return out


def parallel_connections(net):
    """Every movement from every lane, lane k to lane k: as at the CPM intersection, where each of the two lanes
    turns right, goes straight and turns left (SPEC 1.3), so a movement's corridor is the whole road (two lanes)
    and not the one lane netconvert's defaults give a turn."""
    out = []
    for edge in sorted(net.getEdges(withInternal=False), key=lambda e: e.getID()):
        for to in sorted(edge.getOutgoing(), key=lambda e: e.getID()):
            for k in range(min(edge.getLaneNumber(), to.getLaneNumber())):
                out.append((edge.getID(), to.getID(), k, k))
    return out


def write_connections(path, keep, delete):
    with open(path, "w") as f:
        f.write("<connections>\n")
        for fr, to, fl, tl in keep:
            f.write(f'    <connection from="{fr}" to="{to}" fromLane="{fl}" toLane="{tl}"/>\n')
        for fr, to, fl, tl, _ in delete:
            f.write(f'    <delete from="{fr}" to="{to}" fromLane="{fl}" toLane="{tl}"/>\n')
        f.write("</connections>\n")


def build_net(a, tmp, net_file):
    """netgenerate; then netconvert with every movement from every lane, until no connection is left that the
    CPM vehicle cannot drive (those go)."""
    import sumolib
    raw = os.path.join(tmp, "raw")
    run(["netgenerate"] + netgenerate_args(a, a.seed) + ["-o", net_file, "--plain-output-prefix", raw],
        "netgenerate")
    r_min = min_turn_radius(a.wheelbase, a.max_steering_deg)
    movements = parallel_connections(sumolib.net.readNet(net_file))
    removed = []
    connections = os.path.join(tmp, "xpmarl.con.xml")
    for _ in range(10):
        gone = {r[:4] for r in removed}
        write_connections(connections, [m for m in movements if m not in gone], removed)
        run(["netconvert", "--node-files", raw + ".nod.xml", "--edge-files", raw + ".edg.xml",
             "--connection-files", connections, "--no-turnarounds", "true", "--junctions.corner-detail", "10",
             "--junctions.internal-link-detail", "10", "--default.junctions.radius", str(a.junction_radius),
             "--tls.guess", "false", "-o", net_file], "netconvert")
        net = sumolib.net.readNet(net_file, withInternal=True)
        tight = tight_connections(net, r_min)
        if not tight:
            return net, r_min, removed
        # The whole movement goes, every lane of it: one lane left of a two-lane turn would be a one-lane
        # corridor on a sharp turn (SPEC 1.4: the corridor is the road).
        pairs = {(fr, to) for fr, to, _, _, _ in tight}
        radius = {(fr, to, fl, tl): r for fr, to, fl, tl, r in tight}
        removed += [(fr, to, fl, tl, radius.get((fr, to, fl, tl), math.inf))
                    for fr, to, fl, tl in movements if (fr, to) in pairs and (fr, to, fl, tl) not in gone]
    raise BadInput(f"the network still has connections tighter than {r_min:.3f} m after removing {len(removed)}")


def is_bend(node):
    """A node where just two roads meet: netconvert makes its corner a junction of almost no length (it applies
    no turning radius there), whose corridor bounds cut across the road. CAV paths avoid them."""
    incoming = [e for e in node.getIncoming() if not e.getID().startswith(":")]
    outgoing = [e for e in node.getOutgoing() if not e.getID().startswith(":")]
    neighbours = {e.getFromNode().getID() for e in incoming} | {e.getToNode().getID() for e in outgoing}
    return len(neighbours) <= 2 and len(incoming) + len(outgoing) > 1


def cav_routes(net, a, rng):
    """Seeded random walks over lane connections: no junction twice, at least route_length metres."""
    edges = sorted((e for e in net.getEdges(withInternal=False) if e.getLength() > 0.3), key=lambda e: e.getID())
    routes, tries = [], 0
    while len(routes) < a.routes and tries < 200 * a.routes:
        tries += 1
        e = rng.choice(edges)
        # No junction twice: a path's corridor bounds are checked whole (SPEC 6.1), so a second pass through a
        # junction would cross the bounds of the first.
        walk, seen, length = [e], {e.getFromNode().getID(), e.getToNode().getID()}, e.getLength()
        reach = set(e.getLanes())  # a CAV follows lanes: only lanes it can reach without a lane change count
        while length < a.route_length and not is_bend(walk[-1].getToNode()):
            nxt = sorted({c.getTo() for conns in walk[-1].getOutgoing().values() for c in conns
                          if c.getTo().getToNode().getID() not in seen and c.getFromLane() in reach},
                         key=lambda x: x.getID())
            if not nxt:
                break
            walk.append(rng.choice(nxt))
            reach = {c.getToLane() for c in walk[-2].getOutgoing()[walk[-1]] if c.getFromLane() in reach}
            seen.add(walk[-1].getToNode().getID())
            length += walk[-1].getLength()
        if length >= a.route_length:
            routes.append(([x.getID() for x in walk], length))
    if len(routes) < a.routes:
        raise BadInput(f"found only {len(routes)} of {a.routes} CAV routes of {a.route_length} m on this network "
                       "(make it larger, or the routes shorter)")
    return routes


def traffic(a, tmp, net_file, out_file, lane_km, steps):
    """randomTrips + duarouter at the asked density; returns (rate per hour, mean trip s, expected per km)."""
    if not a.vehicles_per_km and not a.vehicles_per_hour:
        return None
    end = steps * 0.05
    probe = os.path.join(tmp, "probe.rou.xml")
    # The mean travel time of this network's trips converts a standing density into an insertion rate.
    run([sys.executable, os.path.join(SUMO_HOME, "tools", "randomTrips.py"), "-n", net_file, "-r", probe,
         "-o", os.path.join(tmp, "probe.trips.xml"), "--seed", str(a.seed + 1), "-b", "0", "-e", "100",
         "-p", "1", "--min-distance", str(2 * a.spacing), "--validate"], "randomTrips (probe)")
    import sumolib
    lengths = []
    net = sumolib.net.readNet(net_file)
    for v in sumolib.xml.parse(probe, "vehicle"):
        lengths.append(sum(net.getEdge(e).getLength() for e in v.route[0].edges.split()))
    if not lengths:
        raise BadInput("randomTrips found no valid trips on this network")
    mean_trip_s = sum(lengths) / len(lengths) / a.speed
    rate = a.vehicles_per_hour if a.vehicles_per_hour is not None else a.vehicles_per_km * lane_km * 3600 / mean_trip_s
    if rate <= 0:
        return None
    run([sys.executable, os.path.join(SUMO_HOME, "tools", "randomTrips.py"), "-n", net_file, "-r", out_file,
         "-o", os.path.join(tmp, "traffic.trips.xml"), "--seed", str(a.seed + 2), "-b", "0", "-e", str(end),
         "--insertion-rate", str(rate), "--min-distance", str(2 * a.spacing), "--validate",
         "--trip-attributes", 'type="cpm_lab" departLane="best" departSpeed="max"',
         "--additional-file", os.path.join(tmp, "vtypes.add.xml"), "--prefix", "traffic"], "randomTrips")
    # duarouter copies the vehicle type into its output; the scenario loads it once, from NAME.vtypes.add.xml.
    import xml.etree.ElementTree as ET
    tree = ET.parse(out_file)
    for vtype in tree.getroot().findall("vType"):
        tree.getroot().remove(vtype)
    tree.write(out_file, encoding="UTF-8", xml_declaration=True)
    return rate, mean_trip_s, rate * mean_trip_s / 3600 / lane_km


def main(argv):
    a = parse_args(argv)
    name = a.name or a.type
    os.makedirs(a.out, exist_ok=True)
    files = {k: os.path.join(a.out, f"{name}.{k}") for k in
             ("net.xml", "cav.rou.xml", "traffic.rou.xml", "vtypes.add.xml", "json", "generate.json")}
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "vtypes.add.xml"), "w") as f:
            f.write(VTYPES)
        net_tmp = os.path.join(tmp, "net.xml")
        net, r_min, removed = build_net(a, tmp, net_tmp)
        lane_km = sum(l.getLength() for e in net.getEdges(withInternal=False) for l in e.getLanes()) / 1000.0
        routes = cav_routes(net, a, random.Random(a.seed))
        traffic_tmp = os.path.join(tmp, "traffic.rou.xml")
        density = traffic(a, tmp, net_tmp, traffic_tmp, lane_km, a.steps)
        shutil.copyfile(net_tmp, files["net.xml"])
        shutil.copyfile(os.path.join(tmp, "vtypes.add.xml"), files["vtypes.add.xml"])
        with open(files["cav.rou.xml"], "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- written by xpmarl-generate: CAV reference paths -->\n'
                    "<routes>\n")
            for k, (edges, _) in enumerate(routes):
                f.write(f'    <route id="cav_{k}" edges="{" ".join(edges)}"/>\n')
            f.write("</routes>\n")
        route_files = [os.path.basename(files["cav.rou.xml"])]
        if density:
            shutil.copyfile(traffic_tmp, files["traffic.rou.xml"])
            route_files.append(os.path.basename(files["traffic.rou.xml"]))
        elif os.path.exists(files["traffic.rou.xml"]):
            os.remove(files["traffic.rou.xml"])
    scenario = {"name": name, "comment": f"written by xpmarl-generate ({a.type}, seed {a.seed}); see {name}.generate.json",
                "net": os.path.basename(files["net.xml"]), "routes": route_files,
                "additional": [os.path.basename(files["vtypes.add.xml"])], "agents": a.agents,
                "episode_steps": a.steps, "spawn": "away_from_ends", "rules": "testing"}
    record = {"arguments": vars(a), "lane_km": lane_km, "min_turn_radius_m": r_min,
              "removed_connections": [{"from": fr, "to": to, "from_lane": fl, "to_lane": tl, "radius_m": r}
                                      for fr, to, fl, tl, r in removed],
              "cav_routes": len(routes), "mean_cav_route_m": sum(l for _, l in routes) / len(routes),
              "traffic": None if not density else {"vehicles_per_hour": density[0], "mean_trip_s": density[1],
                                                   "expected_vehicles_per_km": density[2],
                                                   "expected_vehicles": density[2] * lane_km}}
    for key, obj in (("json", scenario), ("generate.json", record)):
        with open(files[key] + ".tmp", "w") as f:
            json.dump(obj, f, indent=1)
            f.write("\n")
        os.replace(files[key] + ".tmp", files[key])
    traffic_text = "no SUMO traffic" if not density else \
        f"{density[0]:.0f} SUMO vehicles/h (about {density[2] * lane_km:.0f} at a time, {density[2]:.0f}/km)"
    print(f"{PROG}: {files['json']}: {a.type}, {lane_km * 1000:.0f} m of lane, {len(routes)} CAV routes, "
          f"{a.agents} agents, {traffic_text}, {len(removed)} connections tighter than {r_min:.3f} m removed")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except BadInput as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        sys.exit(2)
    except OSError as e:
        print(f"{PROG}: error: {e.filename or ''}: {e.strerror}", file=sys.stderr)
        sys.exit(2)
