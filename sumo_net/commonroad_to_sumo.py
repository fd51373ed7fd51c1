#!/usr/bin/python3
"""Convert the CPM Lab CommonRoad map (cpm.xml) into a SUMO network plus route files.

One lanelet becomes one single-lane SUMO edge "L<id>", except the lanelets inside the
intersection element, which become the internal lanes of junction "J105" (one connection per
incoming->outgoing pair, with the inner lanelets' centre line as the connection shape).
SigmaRL's hard-coded data (road groups, loops, paths, intersection sets) is read from the
conversion recipe (cpm_recipe.json next to this script).

Usage:
  commonroad_to_sumo.py --input ../shared/maps/cpm.xml --out-dir sumo_net
  commonroad_to_sumo.py --input ../shared/maps/cpm.xml --check [--net sumo_net/cpm.net.xml]

Exit codes: 0 ok, 1 fidelity check failed / netconvert failed, 2 bad input.
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from xml.sax.saxutils import quoteattr

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_RECIPE = os.path.join(HERE, "cpm_recipe.json")
SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")

DUP_EPS = 1e-4          # consecutive centre points closer than this are one point (SPEC 1.5)
NODE_EPS = 1e-3         # lanelet end points closer than this meet at one node
NODE_HALF = 5e-5        # half size of the custom (tiny) shape of ordinary nodes
MIN_INTERNAL_LENGTH = 0.001  # length given to the zero-length internal lanes of ordinary nodes [m]
TOLERANCE = 0.002       # fidelity bound [m]
SAMPLE_STEP = 0.005     # fidelity sampling step [m]

# Fixed netconvert options (see docs/MAP.md for the reasons).
NETCONVERT_OPTIONS = [
    "--offset.disable-normalization", "true",
    "--geometry.remove", "false",
    "--geometry.min-dist", "0",
    "--geometry.max-segment-length", "0",
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "0",
    "--junctions.internal-link-detail", "2",
    "--junctions.limit-turn-speed", "-1",
    "--default.junctions.radius", "0",
    "--junctions.small-radius", "0",
    "--rectangular-lane-cut", "true",
    "--check-lane-foes.all", "true",
    "--default.lanewidth", "0.15",
    "--tls.guess", "false",
    "--edges.join", "false",
    "--junctions.join", "false",
    "--plain.extend-edge-shape", "false",
    "--output.original-names", "false",
    "--precision", "6",
    "--geometry.min-radius", "0",
]


class InputError(Exception):
    pass


# ----------------------------------------------------------------------------- input

def read_recipe(path):
    try:
        with open(path, encoding="utf-8") as f:
            recipe = json.load(f)
    except OSError as e:
        raise InputError("%s: cannot read recipe (%s)" % (path, e.strerror))
    except ValueError as e:
        raise InputError("%s: malformed recipe JSON (%s)" % (path, e))
    for key in ("road_groups", "loops", "loop_paths", "intersection_paths", "merge_in_paths",
                "merge_out_paths", "intersection", "lane_width", "expected_lanelet_count"):
        if key not in recipe:
            raise InputError("%s: recipe lacks key '%s'" % (path, key))
    return recipe


def _points(bound, path, lid, side):
    pts = []
    for p in bound.findall("point"):
        try:
            pts.append((float(p.find("x").text), float(p.find("y").text)))
        except (AttributeError, TypeError, ValueError):
            raise InputError("%s: lanelet %s %s has a point without numeric x/y" % (path, lid, side))
    return pts


def read_commonroad(path, recipe):
    """Return {lanelet id: dict(centre, left, right, succ, pred)} and the intersection element."""
    if not os.path.isfile(path):
        raise InputError("%s: input file not found" % path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise InputError("%s: malformed XML (%s)" % (path, e))
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    if root.tag != "commonRoad":
        raise InputError("%s: not a CommonRoad file (root element <%s>)" % (path, root.tag))
    lanelets = {}
    for el in root.findall("lanelet"):
        try:
            lid = int(el.get("id"))
        except (TypeError, ValueError):
            raise InputError("%s: lanelet with missing or non-integer id" % path)
        lb, rb = el.find("leftBound"), el.find("rightBound")
        if lb is None or rb is None:
            raise InputError("%s: lanelet %d lacks leftBound/rightBound" % (path, lid))
        left, right = _points(lb, path, lid, "leftBound"), _points(rb, path, lid, "rightBound")
        if len(left) != len(right) or len(left) < 2:
            raise InputError("%s: lanelet %d has bounds of %d and %d points" % (path, lid, len(left), len(right)))
        centre = []
        for a, b in zip(left, right):
            c = ((a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0)
            if centre and math.dist(centre[-1], c) < DUP_EPS:
                continue
            centre.append(c)
        lanelets[lid] = {
            "centre": centre,
            "succ": [int(s.get("ref")) for s in el.findall("successor")],
            "pred": [int(s.get("ref")) for s in el.findall("predecessor")],
        }
    n = recipe["expected_lanelet_count"]
    if sorted(lanelets) != list(range(1, n + 1)):
        raise InputError("%s: expected lanelets 1..%d, found %d lanelets" % (path, n, len(lanelets)))
    for lid, ll in lanelets.items():
        for s in ll["succ"] + ll["pred"]:
            if s not in lanelets:
                raise InputError("%s: lanelet %d references unknown lanelet %d" % (path, lid, s))
    inter = None
    want = str(recipe["intersection"]["id"])
    for el in root.findall("intersection"):
        if el.get("id") == want:
            inter = el
    if inter is None:
        raise InputError("%s: intersection element id=%s not found" % (path, want))
    incoming = sorted(int(i.find("incomingLanelet").get("ref")) for i in inter.findall("incoming"))
    if incoming != sorted(recipe["intersection"]["incoming"]):
        raise InputError("%s: intersection %s incoming lanelets %s differ from the recipe" % (path, want, incoming))
    return lanelets


# ----------------------------------------------------------------------------- geometry

def polyline_length(pts):
    return sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))


def concat(polylines):
    out = []
    for pl in polylines:
        for p in pl:
            if out and math.dist(out[-1], p) < DUP_EPS:
                continue
            out.append(p)
    return out


def sample(pts, step):
    out = [pts[0]]
    for i in range(len(pts) - 1):
        a, b = pts[i], pts[i + 1]
        d = math.dist(a, b)
        n = max(1, int(math.ceil(d / step)))
        for k in range(1, n + 1):
            t = k / n
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


def point_segment(p, a, b):
    """Distance from p to segment ab and the parameter t in [0, 1]."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy), t


class SegmentGrid:
    """Uniform grid over polyline segments for nearest-distance queries."""

    def __init__(self, polylines, cell=0.05):
        self.cell = cell
        self.cells = {}
        self.segs = []
        for pid, pl in enumerate(polylines):
            for i in range(len(pl) - 1):
                a, b = pl[i], pl[i + 1]
                sid = len(self.segs)
                self.segs.append((a, b, pid))
                x0, x1 = sorted((a[0], b[0]))
                y0, y1 = sorted((a[1], b[1]))
                for gx in range(int(math.floor(x0 / cell)), int(math.floor(x1 / cell)) + 1):
                    for gy in range(int(math.floor(y0 / cell)), int(math.floor(y1 / cell)) + 1):
                        self.cells.setdefault((gx, gy), []).append(sid)

    def nearest(self, p, radius=1):
        gx, gy = int(math.floor(p[0] / self.cell)), int(math.floor(p[1] / self.cell))
        best = float("inf")
        for r in range(radius, 40):
            for x in range(gx - r, gx + r + 1):
                for y in range(gy - r, gy + r + 1):
                    for sid in self.cells.get((x, y), ()):
                        a, b, _ = self.segs[sid]
                        best = min(best, point_segment(p, a, b)[0])
            if best <= (r) * self.cell:
                return best
        return best


def project(pts, p):
    """Offset along polyline pts of the point closest to p."""
    best, off, acc = float("inf"), 0.0, 0.0
    for i in range(len(pts) - 1):
        d, t = point_segment(p, pts[i], pts[i + 1])
        seg = math.dist(pts[i], pts[i + 1])
        if d < best - 1e-12:
            best, off = d, acc + t * seg
        acc += seg
    return off


# ----------------------------------------------------------------------------- topology

class Topology:
    """Nodes, edges and connections derived from the lanelets and the recipe."""

    def __init__(self, lanelets, recipe):
        self.lanelets = lanelets
        self.recipe = recipe
        inter = recipe["intersection"]
        self.jid = inter["junction_id"]
        self.inside = set(inter["inside"])
        self.incoming = list(inter["incoming"])
        self.outgoing = list(inter["outgoing"])
        self.ordinary = [lid for lid in sorted(lanelets) if lid not in self.inside]
        self.group_of = {}
        for gi, grp in enumerate(recipe["road_groups"]):
            for lid in grp:
                self.group_of[lid] = gi
        # nodes: cluster lanelet end points (ordinary lanelets only)
        self.nodes = []          # [id, (x, y)]
        self.from_node, self.to_node = {}, {}
        ends = []
        for lid in self.ordinary:
            c = lanelets[lid]["centre"]
            ends.append((lid, "from", c[0]))
            ends.append((lid, "to", c[-1]))
        for lid, kind, p in ends:
            if (kind == "to" and lid in self.incoming) or (kind == "from" and lid in self.outgoing):
                nid = self.jid
                if not any(n[0] == nid for n in self.nodes):
                    self.nodes.append([nid, None])
            else:
                nid = None
                for n in self.nodes:
                    if n[1] is not None and math.dist(n[1], p) < NODE_EPS:
                        nid = n[0]
                if nid is None:
                    nid = "N%d" % (sum(1 for n in self.nodes if n[0] != self.jid) + 1)
                    self.nodes.append([nid, p])
            (self.from_node if kind == "from" else self.to_node)[lid] = nid
        # J105 sits at the centre of the inside lanelets' bounding box
        xs = [p[0] for lid in self.inside for p in lanelets[lid]["centre"]]
        ys = [p[1] for lid in self.inside for p in lanelets[lid]["centre"]]
        for n in self.nodes:
            if n[0] == self.jid:
                n[1] = ((min(xs) + max(xs)) / 2.0, (min(ys) + max(ys)) / 2.0)
        # connections: ordinary successor pairs, plus one per path through the intersection
        self.connections = []    # (from lanelet, to lanelet, [inside lanelets])
        for lid in self.ordinary:
            if lid in self.incoming:
                for chain in self._inside_chains(lid):
                    self.connections.append((lid, chain[-1], chain[:-1]))
            else:
                for s in lanelets[lid]["succ"]:
                    if s in self.inside:
                        raise InputError("lanelet %d leads into the intersection but is not incoming" % lid)
                    self.connections.append((lid, s, []))

    def _inside_chains(self, start):
        chains = []
        stack = [[s] for s in self.lanelets[start]["succ"]]
        while stack:
            ch = stack.pop(0)
            last = ch[-1]
            if last not in self.inside:
                chains.append(ch)
                continue
            for s in self.lanelets[last]["succ"]:
                stack.append(ch + [s])
        return chains

    def node_pos(self, nid):
        for n in self.nodes:
            if n[0] == nid:
                return n[1]
        raise KeyError(nid)


# ----------------------------------------------------------------------------- writing

def fmt(v):
    s = "%.9f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def shape_str(pts):
    return " ".join("%s,%s" % (fmt(x), fmt(y)) for x, y in pts)


def square(c, h):
    return [(c[0] - h, c[1] - h), (c[0] + h, c[1] - h), (c[0] + h, c[1] + h), (c[0] - h, c[1] + h)]


def node_type(topo, nid):
    """SUMO junction type of an ordinary (point-sized) node.

    At these point-sized nodes a 'priority' junction leaves a lone vehicle on the minor approach
    waiting forever (measured with SUMO 1.15). Plain merges (2 in, 1 out) become 'zipper'
    junctions; zipper does not support the merge-and-split nodes (2 in, 2 out: "more than two
    conflicting lanes"), which become 'right_before_left'.
    """
    n_in = sum(1 for lid in topo.ordinary if topo.to_node[lid] == nid)
    n_out = sum(1 for lid in topo.ordinary if topo.from_node[lid] == nid)
    if n_in < 2:
        return "priority"
    return "zipper" if n_out == 1 else "right_before_left"


def write_plain(topo, tmp):
    recipe = topo.recipe
    lanelets = topo.lanelets
    width = recipe["lane_width"]
    speed = recipe.get("edge_speed", 1.0)
    inter = recipe["intersection"]
    major = set(inter.get("major_road_incoming", []))
    # junction outline of J105: bounding box of inside lanelets, which is where in/out lanes end
    xs = [p[0] for lid in topo.inside for p in lanelets[lid]["centre"]]
    ys = [p[1] for lid in topo.inside for p in lanelets[lid]["centre"]]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    box = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    with open(os.path.join(tmp, "cpm.nod.xml"), "w", encoding="utf-8") as f:
        f.write('<nodes version="1.9">\n')
        for nid, p in topo.nodes:
            if nid == topo.jid:
                f.write('    <node id="%s" x="%s" y="%s" type="priority" radius="0" shape="%s" keepClear="true"/>\n'
                        % (nid, fmt(p[0]), fmt(p[1]), shape_str(box)))
            else:
                f.write('    <node id="%s" x="%s" y="%s" type="%s" radius="0" shape="%s"/>\n'
                        % (nid, fmt(p[0]), fmt(p[1]), node_type(topo, nid), shape_str(square(p, NODE_HALF))))
        f.write('</nodes>\n')
    with open(os.path.join(tmp, "cpm.edg.xml"), "w", encoding="utf-8") as f:
        f.write('<edges version="1.9">\n')
        for lid in topo.ordinary:
            prio = 1
            if lid in topo.incoming:
                prio = 2 if lid in major else 1
            f.write('    <edge id="L%d" from="%s" to="%s" priority="%d" numLanes="1" spreadType="center" speed="%s" width="%s" shape="%s">\n'
                    % (lid, topo.from_node[lid], topo.to_node[lid], prio, fmt(speed), fmt(width),
                       shape_str(lanelets[lid]["centre"])))
            f.write('        <param key="xpmarl.lanelet" value="%d"/>\n' % lid)
            if lid in topo.group_of:
                f.write('        <param key="xpmarl.road_group" value="%d"/>\n' % topo.group_of[lid])
            f.write('    </edge>\n')
        f.write('</edges>\n')
    with open(os.path.join(tmp, "cpm.con.xml"), "w", encoding="utf-8") as f:
        f.write('<connections version="1.9">\n')
        for a, b, inside in topo.connections:
            if inside:
                shp = concat([lanelets[i]["centre"] for i in inside])
                f.write('    <connection from="L%d" to="L%d" fromLane="0" toLane="0" shape="%s"/>\n'
                        % (a, b, shape_str(shp)))
            else:
                f.write('    <connection from="L%d" to="L%d" fromLane="0" toLane="0"/>\n' % (a, b))
        f.write('</connections>\n')


def run_netconvert(tmp, net_path):
    # relative input names (cwd = tmp) keep the temporary directory out of the header comment
    cmd = ["netconvert",
           "--node-files", "cpm.nod.xml",
           "--edge-files", "cpm.edg.xml",
           "--connection-files", "cpm.con.xml",
           "--output-file", os.path.abspath(net_path)] + NETCONVERT_OPTIONS
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp)
    except OSError as e:
        raise RuntimeError("cannot run netconvert (%s)" % e.strerror)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout)
        raise RuntimeError("netconvert failed (exit %d)" % proc.returncode)
    return proc.stdout


def load_net(net_path):
    if not os.path.isfile(net_path):
        raise InputError("%s: net file not found" % net_path)
    sys.path.append(os.path.join(SUMO_HOME, "tools"))
    import sumolib  # noqa: E402
    try:
        return sumolib.net.readNet(net_path, withInternal=True)
    except Exception as e:  # sumolib raises whatever the XML parser raises
        raise InputError("%s: cannot read net (%s)" % (net_path, e))


def connection_lanes(net, topo):
    """{(from lanelet, to lanelet): [internal lane ids in driving order]}."""
    out = {}
    for a, b, _ in topo.connections:
        e = net.getEdge("L%d" % a)
        lanes = None
        for c in e.getOutgoing().get(net.getEdge("L%d" % b), []):
            via = c.getViaLaneID()
            lanes = []
            while via:
                lanes.append(via)
                lane = net.getLane(via)
                nxt = [cc for cc in lane.getOutgoing() if cc.getViaLaneID() or True]
                via = None
                for cc in nxt:
                    if cc.getToLane().getID().startswith(":"):
                        via = cc.getToLane().getID()
                    elif cc.getViaLaneID():
                        via = cc.getViaLaneID()
        if lanes is None:
            raise InputError("connection L%d->L%d missing in the net" % (a, b))
        out[(a, b)] = lanes
    return out


def lane_map(net, topo):
    """{lanelet: [(lane id, start offset, end offset)]} and the lane shapes used."""
    conns = connection_lanes(net, topo)
    shapes = {}
    mapping = {}
    for lid in topo.ordinary:
        lane = net.getLane("L%d_0" % lid)
        shapes[lane.getID()] = lane.getShape()
        mapping[lid] = [(lane.getID(), 0.0, polyline_length(lane.getShape()))]
    for a, b, inside in topo.connections:
        for lid in conns[(a, b)]:
            shapes[lid] = net.getLane(lid).getShape()
        if not inside:
            continue
        lanes = conns[(a, b)]
        # offsets of each inside lanelet along the concatenation of the connection's lanes
        pieces, acc = [], 0.0
        for lid in lanes:
            ln = polyline_length(shapes[lid])
            pieces.append((lid, acc, acc + ln))
            acc += ln
        full = concat([shapes[lid] for lid in lanes])
        for il in inside:
            c = topo.lanelets[il]["centre"]
            s0, s1 = project(full, c[0]), project(full, c[-1])
            if il == inside[0]:
                s0 = 0.0
            if il == inside[-1]:
                s1 = acc
            segs = []
            for lid, p0, p1 in pieces:
                lo, hi = max(s0, p0), min(s1, p1)
                if hi - lo > 1e-6:
                    segs.append((lid, lo - p0, hi - p0))
            mapping[il] = segs
    return mapping, shapes, conns


def measure(topo, net):
    mapping, shapes, _ = lane_map(net, topo)
    # (a) lanelet centre -> mapped lanes (whole lanes, plus the connection lanes at both ends)
    worst_a = (0.0, None)
    for lid, segs in sorted(mapping.items()):
        polys = [shapes[l] for l, _, _ in segs]
        grid = SegmentGrid(polys)
        for p in sample(topo.lanelets[lid]["centre"], SAMPLE_STEP):
            d = grid.nearest(p)
            if d > worst_a[0]:
                worst_a = (d, "lanelet %d at (%.4f, %.4f)" % (lid, p[0], p[1]))
    # (b) every lane shape point -> nearest lanelet centre line
    grid = SegmentGrid([topo.lanelets[lid]["centre"] for lid in sorted(topo.lanelets)])
    worst_b = (0.0, None)
    for lane_id in sorted(shapes):
        for p in sample(shapes[lane_id], SAMPLE_STEP):
            d = grid.nearest(p)
            if d > worst_b[0]:
                worst_b = (d, "lane %s at (%.4f, %.4f)" % (lane_id, p[0], p[1]))
    return worst_a, worst_b, len(shapes)


def check(topo, net_path):
    net = load_net(net_path)
    (da, wa), (db, wb), nlanes = measure(topo, net)
    print("lanelet->lane max deviation: %.3f mm (%s)" % (da * 1000, wa))
    print("lane->lanelet max deviation: %.3f mm (%s)" % (db * 1000, wb))
    ok = da <= TOLERANCE and db <= TOLERANCE
    print("fidelity %s (tolerance %.1f mm, %d lanes checked)" % ("OK" if ok else "FAILED", TOLERANCE * 1000, nlanes))
    return 0 if ok else 1


# ----------------------------------------------------------------------------- exact geometry

LANE_RE = re.compile(r'^(\s*<lane id=")([^"]+)(".*)$')
EDGE_RE = re.compile(r'^(\s*<edge id=")([^"]+)(".*)$')
CONN_RE = re.compile(r'^(\s*<connection from=")([^"]+)(" to=")([^"]+)(".*)$')


def _set_attr(line, key, value):
    new, n = re.subn(r' %s="[^"]*"' % key, ' %s="%s"' % (key, value), line, count=1)
    if n != 1:
        raise RuntimeError("net line lacks %s: %s" % (key, line.strip()))
    return new


def sub_by_offsets(pts, s0, s1):
    """Part of polyline pts between offsets s0 and s1, keeping all original points inside."""
    out, acc = [], 0.0
    def at(i, s):
        a, b = pts[i], pts[i + 1]
        d = math.dist(a, b)
        t = 0.0 if d == 0 else min(1.0, max(0.0, (s - acc) / d))
        return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
    for i in range(len(pts) - 1):
        d = math.dist(pts[i], pts[i + 1])
        if acc + d >= s0 - 1e-12 and not out:
            out.append(at(i, s0))
        if out:
            if acc + d < s1 - 1e-7:
                if math.dist(out[-1], pts[i + 1]) >= 1e-6:
                    out.append(pts[i + 1])
            else:
                p = at(i, s1)
                if math.dist(out[-1], p) >= 1e-6 or len(out) < 2:
                    out.append(p)
                break
        acc += d
    if len(out) < 2:
        out.append(out[-1])
    return out


def exact_shapes(topo, net):
    """{lane id: exact shape} for every lane of the net, from the lanelet centre lines."""
    lanelets = topo.lanelets
    shapes = {}
    for lid in topo.ordinary:
        shapes["L%d_0" % lid] = lanelets[lid]["centre"]
    conns = connection_lanes(net, topo)
    conn_shapes = {}
    for a, b, inside in topo.connections:
        if inside:
            full = concat([lanelets[i]["centre"] for i in inside])
        else:
            full = [lanelets[a]["centre"][-1], lanelets[b]["centre"][0]]
        conn_shapes[(a, b)] = full
        lanes = conns[(a, b)]
        total = polyline_length(full)
        cuts = [0.0]
        for lane_id in lanes[:-1]:   # netconvert split a connection at an internal junction
            cuts.append(project(full, net.getLane(lane_id).getShape()[-1]))
        cuts.append(total)
        for k, lane_id in enumerate(lanes):
            shapes[lane_id] = sub_by_offsets(full, cuts[k], cuts[k + 1]) if len(lanes) > 1 else full
    return shapes, conn_shapes


def restore_exact_geometry(topo, net_path):
    """Put the lanelet centre-line points back into the net written by netconvert.

    netconvert drops every geometry point closer than POSITION_EPS (0.1 m, hard-coded) to its
    predecessor, both in edge geometries (NBEdge::init) and in custom connection shapes
    (push_back_noDoublePos). CPM lanelets have 0.08 m point spacing, so that thinning alone
    costs up to ~8 mm. Only shape and length attributes are rewritten; topology, right of way
    and internal junction positions stay as netconvert computed them.
    """
    net = load_net(net_path)
    shapes, conn_shapes = exact_shapes(topo, net)
    with open(net_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out = []
    seen = set()
    for line in lines:
        m = LANE_RE.match(line)
        if m and m.group(2) in shapes:
            lane_id = m.group(2)
            shp = shapes[lane_id]
            length = polyline_length(shp)
            if lane_id.startswith(":"):
                length = max(length, MIN_INTERNAL_LENGTH)
            line = _set_attr(_set_attr(line, "length", "%.6f" % length), "shape", shape_str6(shp))
            seen.add(lane_id)
        else:
            m = EDGE_RE.match(line)
            if m and m.group(2).startswith("L") and "shape=" in line:
                line = _set_attr(line, "shape", shape_str6(shapes[m.group(2) + "_0"]))
            else:
                m = CONN_RE.match(line)
                if m and ' shape="' in line and m.group(2).startswith("L"):
                    key = (int(m.group(2)[1:]), int(m.group(4)[1:]))
                    line = _set_attr(line, "shape", shape_str6(conn_shapes[key]))
        out.append(line)
    missing = sorted(set(shapes) - seen)
    if missing:
        raise RuntimeError("lanes not found in the net: %s" % " ".join(missing))
    with open(net_path, "w", encoding="utf-8") as f:
        f.write("\n".join(out))


def shape_str6(pts):
    return " ".join("%.6f,%.6f" % (x, y) for x, y in pts)


# ----------------------------------------------------------------------------- companion files

XML_HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n'
GENERATED = "<!-- generated by sumo_net/commonroad_to_sumo.py from cpm.xml and cpm_recipe.json; do not edit -->\n"


def rotate_loop(loop, start):
    if start not in loop:
        raise InputError("start lanelet %d is not on loop %s" % (start, loop))
    k = loop.index(start)
    return loop[k:] + loop[:k]


def route_xml(route_id, lanelet_seq, topo, extra=(), closing=None):
    edges = ["L%d" % l for l in lanelet_seq if l not in topo.inside]
    if closing is not None and (lanelet_seq[0] in topo.inside or lanelet_seq[-1] in topo.inside):
        # the loop starts or closes inside J105: drive on to the first ordinary edge after it, so the
        # connection covering the trailing inside lanelets is part of the route
        edges.append("L%d" % closing)
    edges = " ".join(edges)
    s = '    <route id="%s" edges="%s">\n' % (route_id, edges)
    s += '        <param key="xpmarl.lanelets" value="%s"/>\n' % " ".join(str(l) for l in lanelet_seq)
    for k, v in extra:
        s += '        <param key="%s" value="%s"/>\n' % (k, v)
    return s + '    </route>\n'


def check_sequence(topo, seq, what, closed=False):
    pairs = list(zip(seq, seq[1:])) + ([(seq[-1], seq[0])] if closed else [])
    for a, b in pairs:
        if b not in topo.lanelets[a]["succ"]:
            raise InputError("recipe %s: lanelet %d is not a predecessor of %d" % (what, a, b))


def route_files(topo):
    r = topo.recipe
    files = {}
    body = ""
    for k, (loop_no, start) in enumerate(r["loop_paths"], 1):
        loop = r["loops"][loop_no - 1]
        check_sequence(topo, loop, "loop %d" % loop_no, closed=True)
        seq = rotate_loop(loop, start)
        # a SUMO route cannot start on an internal lane: it starts at the first ordinary edge
        closing = [l for l in seq if l not in topo.inside][0]
        body += route_xml("path_%d" % k, seq, topo,
                          [("xpmarl.loop", loop_no), ("xpmarl.start_lanelet", start)], closing)
    files["cpm_loops.rou.xml"] = body
    for name, key, prefix in (("cpm_intersection.rou.xml", "intersection_paths", "intersection"),
                              ("cpm_merge_in.rou.xml", "merge_in_paths", "merge_in"),
                              ("cpm_merge_out.rou.xml", "merge_out_paths", "merge_out")):
        body = ""
        for k, seq in enumerate(r[key]):
            check_sequence(topo, seq, "%s %d" % (key, k))
            body += route_xml("%s_%d" % (prefix, k), seq, topo)
        files[name] = body
    return {name: XML_HEAD + GENERATED + "<routes>\n" + body + "</routes>\n" for name, body in files.items()}


VTYPES = XML_HEAD + GENERATED + """<additional>
    <!-- CPM Lab vehicle (SPEC 2.1): 0.16 m x 0.08 m, about 1 m/s. lcStrategic/lcCooperative/lcSpeedGain/
         lcKeepRight = 0 and lcLookaheadLeft: one-lane edges leave nothing to change to; see docs/MAP.md. -->
    <vType id="cpm_lab" vClass="passenger" length="0.16" width="0.08" height="0.1" minGap="0.05"
           maxSpeed="1.0" accel="2.0" decel="2.5" emergencyDecel="5.0" apparentDecel="2.5"
           sigma="0" tau="0.5" speedFactor="1" speedDev="0" carFollowModel="Krauss"
           laneChangeModel="LC2013" lcStrategic="0" lcCooperative="0" lcSpeedGain="0" lcKeepRight="0"
           guiShape="passenger" color="0,0.6,1"/>
</additional>
"""

SUMOCFG = XML_HEAD + GENERATED + """<configuration>
    <input>
        <net-file value="cpm.net.xml"/>
        <additional-files value="cpm_vtypes.add.xml"/>
    </input>
    <time>
        <step-length value="0.05"/>
    </time>
    <processing>
        <collision.check-junctions value="true"/>
        <collision.action value="warn"/>
    </processing>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
"""


def write_lanes_json(topo, net, out_dir):
    mapping, shapes, conns = lane_map(net, topo)
    lanelets = {}
    lanes = {}
    for lid in sorted(mapping):
        kind = "inside" if lid in topo.inside else ("incoming" if lid in topo.incoming else
                                                      ("outgoing" if lid in topo.outgoing else "ordinary"))
        segs = [{"lane": l, "start": round(s0, 6), "end": round(s1, 6)} for l, s0, s1 in mapping[lid]]
        entry = {"kind": kind, "lanes": segs, "length": round(polyline_length(topo.lanelets[lid]["centre"]), 6)}
        if lid in topo.group_of:
            entry["road_group"] = topo.group_of[lid]
        lanelets[str(lid)] = entry
        for sg in segs:
            lanes.setdefault(sg["lane"], []).append(lid)
    for lane_id in sorted(shapes):
        lanes.setdefault(lane_id, [])
    def lanes_of(ids):
        out = []
        for lid in ids:
            for sg in mapping[lid]:
                if sg[0] not in out:
                    out.append(sg[0])
        return out
    groups = [{"index": gi, "lanelets": grp, "lanes": lanes_of(grp)}
              for gi, grp in enumerate(topo.recipe["road_groups"])]
    connections = []
    for a, b, inside in topo.connections:
        if inside:
            connections.append({"from": "L%d_0" % a, "to": "L%d_0" % b, "lanelets": inside,
                                "lanes": conns[(a, b)]})
    inter = topo.recipe["intersection"]
    doc = {
        "comment": "generated by sumo_net/commonroad_to_sumo.py; offsets in metres along the SUMO lane shape",
        "net": "cpm.net.xml",
        "lane_width": topo.recipe["lane_width"],
        "lanelets": lanelets,
        "lanes": {k: lanes[k] for k in sorted(lanes)},
        "road_groups": groups,
        "intersection": {
            "id": inter["id"], "junction": topo.jid,
            "incoming": inter["incoming"], "inside": inter["inside"], "outgoing": inter["outgoing"],
            "incoming_lanes": ["L%d_0" % l for l in inter["incoming"]],
            "inside_lanes": lanes_of(inter["inside"]),
            "outgoing_lanes": ["L%d_0" % l for l in inter["outgoing"]],
            "connections": connections,
        },
    }
    with open(os.path.join(out_dir, "cpm.lanes.json"), "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--input", required=True, help="CommonRoad cpm.xml")
    ap.add_argument("--out-dir", default=HERE, help="output directory (default: this script's folder)")
    ap.add_argument("--recipe", default=DEFAULT_RECIPE)
    ap.add_argument("--check", action="store_true", help="measure fidelity of the net instead of converting")
    ap.add_argument("--net", help="net to check (default OUT_DIR/cpm.net.xml)")
    ap.add_argument("--verbose", action="store_true", help="show netconvert's log")
    ap.add_argument("--keep-plain", help="also copy the plain XML files to this directory")
    args = ap.parse_args(argv)
    try:
        recipe = read_recipe(args.recipe)
        lanelets = read_commonroad(args.input, recipe)
        topo = Topology(lanelets, recipe)
        routes = route_files(topo)
    except InputError as e:
        sys.stderr.write("commonroad_to_sumo: error: %s\n" % e)
        return 2
    if args.check:
        net_path = args.net or os.path.join(args.out_dir, "cpm.net.xml")
        try:
            return check(topo, net_path)
        except InputError as e:
            sys.stderr.write("commonroad_to_sumo: error: %s\n" % e)
            return 2
    try:
        convert(topo, routes, args)
    except (InputError, RuntimeError, OSError) as e:
        sys.stderr.write("commonroad_to_sumo: error: %s\n" % e)
        return 1
    return 0


def convert(topo, routes, args):
    os.makedirs(args.out_dir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="cpm_plain_")
    try:
        write_plain(topo, tmp)
        if args.keep_plain:
            os.makedirs(args.keep_plain, exist_ok=True)
            for fn in os.listdir(tmp):
                shutil.copy(os.path.join(tmp, fn), args.keep_plain)
        net_path = os.path.join(args.out_dir, "cpm.net.xml")
        log = run_netconvert(tmp, net_path)
        restore_exact_geometry(topo, net_path)
        write_lanes_json(topo, load_net(net_path), args.out_dir)
        for name in sorted(routes):
            with open(os.path.join(args.out_dir, name), "w", encoding="utf-8") as f:
                f.write(routes[name])
        with open(os.path.join(args.out_dir, "cpm_vtypes.add.xml"), "w", encoding="utf-8") as f:
            f.write(VTYPES)
        with open(os.path.join(args.out_dir, "cpm.sumocfg"), "w", encoding="utf-8") as f:
            f.write(SUMOCFG)
        if args.verbose and log.strip():
            sys.stderr.write(log)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
