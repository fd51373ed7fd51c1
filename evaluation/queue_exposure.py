#!/usr/bin/python3
"""How often a CAV has a standing or slower SUMO-driven vehicle just ahead of it (issue 16: the learned policies
drive into standing SUMO vehicles; a training mixture has to show them that situation). Reads SUMO FCD output
(xpmarl-sumo --fcd-output); CAVs are the vehicles whose id starts with "cav". A SUMO vehicle is "ahead" of a CAV
when its FCD position lies within --ahead metres along the CAV's heading and --side metres across it; it
"stands" below --standing m/s and is "slower" when at least --slower m/s slower than the CAV.

  evaluation/queue_exposure.py FCD.xml [FCD.xml ...] [--ahead 0.8] [--side 0.15] [--standing 0.05]
                               [--slower 0.2] [--json OUT]

Prints one line per file: CAV-steps, the share of them with a standing vehicle ahead, with a slower one ahead,
and the mean number of SUMO vehicles per step."""
import math
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser, write_json_atomically  # noqa: E402

fail = failer("queue_exposure: error")
OneLineParser = one_line_parser(fail)


def exposure(path, ahead, side, standing, slower):
    cav_steps = behind_standing = behind_slower = 0
    vehicle_steps = steps = 0
    try:
        for _, elem in ET.iterparse(path, events=("end",)):
            if elem.tag != "timestep":
                continue
            cavs, others = [], []
            for v in elem.iter("vehicle"):
                rec = (float(v.get("x")), float(v.get("y")), float(v.get("angle")), float(v.get("speed")))
                (cavs if v.get("id", "").startswith("cav") else others).append(rec)
            steps += 1
            vehicle_steps += len(others)
            for x, y, angle, speed in cavs:
                hx, hy = math.sin(math.radians(angle)), math.cos(math.radians(angle))  # SUMO: 0 = north, clockwise
                stand = slow = False
                for ox, oy, _, ospeed in others:
                    dx, dy = ox - x, oy - y
                    along, across = dx * hx + dy * hy, -dx * hy + dy * hx
                    if 0.0 <= along <= ahead and abs(across) <= side:
                        stand |= ospeed < standing
                        slow |= ospeed <= speed - slower
                cav_steps += 1
                behind_standing += stand
                behind_slower += slow
            elem.clear()
    except (OSError, ET.ParseError) as e:
        fail(f"'{path}': {e}")
    except (TypeError, ValueError) as e:  # a <vehicle> without x, y, angle or speed
        fail(f"'{path}': not SUMO FCD output ({e})")
    if cav_steps == 0:
        fail(f"'{path}': no CAV (a vehicle whose id starts with 'cav') in it")
    return {"file": path, "cav_steps": cav_steps, "standing_ahead_share": behind_standing / cav_steps,
            "slower_ahead_share": behind_slower / cav_steps, "sumo_vehicles_per_step": vehicle_steps / steps}


def main():
    p = OneLineParser(description=__doc__.split("\n\n")[0])
    p.add_argument("fcd", nargs="+")
    p.add_argument("--ahead", type=float, default=0.8)
    p.add_argument("--side", type=float, default=0.15)
    p.add_argument("--standing", type=float, default=0.05)
    p.add_argument("--slower", type=float, default=0.2)
    p.add_argument("--json")
    a = p.parse_args()
    for name in ("ahead", "side", "standing", "slower"):
        if not getattr(a, name) > 0:
            p.error(f"--{name} must be positive")
    rows = [exposure(f, a.ahead, a.side, a.standing, a.slower) for f in a.fcd]
    for r in rows:
        print(f"{r['file']}: {r['cav_steps']} CAV-steps, standing ahead {100 * r['standing_ahead_share']:.2f} %, "
              f"slower ahead {100 * r['slower_ahead_share']:.2f} %, {r['sumo_vehicles_per_step']:.1f} SUMO vehicles")
    if a.json:
        write_json_atomically(a.json, rows, fail)


if __name__ == "__main__":
    sys.exit(main())
