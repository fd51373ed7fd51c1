#!/usr/bin/python3
"""What a policy commands, and what it saw and did before it ran into a SUMO vehicle (issues 15 and 16,
docs/RESULTS.md "Waiting against crashing"). Reads xpmarl-sumo's --obs-output of one or more runs, and with
--events and --fcd (one run's --events-output and --fcd-output) its contacts:

  evaluation/contact_analysis.py OBS.jsonl [OBS.jsonl ...] [--events EVENTS.csv --fcd FCD.xml] [--before 10]
                                 [--length 0.16] [--standing 0.05] [--tight -0.3] [--json OUT]

Over all agent-steps of the runs: percentiles of the commanded speed and the share of steps commanding less than
--standing m/s (does the policy ever stop?); and in tight right turns (the steps commanding a steering angle
below --tight rad) the distance from the body to the right bound (SPEC 4.4 feature 9): its mean, its minimum
and the share of those steps within 2 mm (issue 16, docs/RESULTS.md "A teacher that keeps off the inner bound"). With --events and --fcd, for every `cav_into_vehicle` contact: over
the --before steps before it, whether the struck vehicle was one of the agent's two observed neighbours (its
centre-to-centre distance, from the FCD, at most the larger of the two observed distances, SPEC 4.4 features 20
and 31), whether it stood (below --standing m/s) at the step before, and the agent's commanded speed then.

Alignment (measured on the files themselves, not assumed by xpmarl-sumo's docs): an events row of step s is the
state of FCD timestep s; an observation row of step s was computed from FCD timestep s - 1 (it is what the
agent acted on in step s). FCD positions are front bumpers; centres are --length / 2 behind along the heading.
An agent's FCD id is cav<agent>.<life>; the life that collided is the one at the contact."""
import csv
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser, write_json_atomically  # noqa: E402

fail = failer("contact_analysis: error")
OneLineParser = one_line_parser(fail)
OBS_SCALE = 0.45  # SPEC 4.2: distances in the observation are divided by 0.45 m
NB_DISTANCE = (20, 31)  # SPEC 4.4: centre-to-centre distance of neighbour 1 and 2
RIGHT_BOUND = 9  # SPEC 4.4: distance to the right bound
NEAR_BOUND = 0.002  # m: "within 2 mm" of the right bound


def read_fcd(path, half_length):
    """{timestep: {id: (x, y, speed)}} with centre positions."""
    frames = {}
    try:
        for _, el in ET.iterparse(path, events=("end",)):
            if el.tag != "timestep":
                continue
            t = round(float(el.get("time")) / 0.05)
            frame = {}
            for v in el.iter("vehicle"):
                a = math.radians(float(v.get("angle")))  # SUMO: 0 = north, clockwise
                frame[v.get("id")] = (float(v.get("x")) - half_length * math.sin(a),
                                      float(v.get("y")) - half_length * math.cos(a), float(v.get("speed")))
            frames[t] = frame
            el.clear()
    except (OSError, ET.ParseError) as e:
        fail(f"'{path}': {e}")
    except (TypeError, ValueError) as e:
        fail(f"'{path}': not SUMO FCD output ({e})")
    if not frames:
        fail(f"'{path}': no timestep in it")
    return frames


def read_obs(path):
    """{(step, agent): (d1, d2, commanded speed, commanded steering, distance to the right bound)}"""
    obs = {}
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                try:
                    r = json.loads(line)
                    o = r["observation"]
                    obs[(int(r["step"]), int(r["agent"]))] = (o[NB_DISTANCE[0]] * OBS_SCALE,
                                                              o[NB_DISTANCE[1]] * OBS_SCALE, float(r["action"][0]),
                                                              float(r["action"][1]), o[RIGHT_BOUND] * OBS_SCALE)
                except (ValueError, KeyError, IndexError, TypeError) as e:
                    fail(f"'{path}' line {n}: not an xpmarl-sumo --obs-output row ({e.__class__.__name__}: {e})")
    except OSError as e:
        fail(f"'{path}': {e.strerror}")
    if not obs:
        fail(f"'{path}': no observation rows in it")
    return obs


def read_contacts(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"'{path}': {e.strerror}")
    need = {"step", "event", "agent", "vehicle", "contact"}
    if not rows or not need <= set(rows[0].keys()):
        fail(f"'{path}': not an xpmarl-sumo --events-output CSV (needs columns {', '.join(sorted(need))})")
    try:
        return [(int(r["step"]), int(r["agent"]), r["vehicle"]) for r in rows
                if r["event"] == "collision" and r["contact"] == "cav_into_vehicle"]
    except ValueError as e:
        fail(f"'{path}': {e}")


def percentile(sorted_values, q):
    if not sorted_values:
        return float("nan")
    k = (len(sorted_values) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (k - lo)


def commanded(runs, standing, tight):
    commands = sorted(v[2] for obs in runs for v in obs.values())
    right = [v[4] for obs in runs for v in obs.values() if v[3] < tight]
    tight_turns = {"steering_below": tight, "agent_steps": len(right), "right_bound_mean": None,
                   "right_bound_min": None, "right_bound_within_2mm_share": None}  # null: no such step
    if right:
        tight_turns.update(right_bound_mean=sum(right) / len(right), right_bound_min=min(right),
                           right_bound_within_2mm_share=sum(d < NEAR_BOUND for d in right) / len(right))
    return {"agent_steps": len(commands),
            "commanded_speed_percentiles": {str(q): percentile(commands, q / 100) for q in (1, 5, 25, 50)},
            "commanded_below_standing_share": sum(c < standing for c in commands) / len(commands),
            "tight_right_turns": tight_turns}


def contacts_analysis(events_path, obs, fcd_path, before, length, standing):
    contacts = read_contacts(events_path)
    fcd = read_fcd(fcd_path, length / 2)
    seen = checked = standing_struck = 0
    commanded_before = []
    for step, agent, vehicle in contacts:
        frame = fcd.get(step, {})
        lives = [k for k in frame if re.fullmatch(rf"cav{agent}\.\d+", k)]
        if not lives or vehicle not in frame:
            fail(f"'{fcd_path}': timestep {step} lacks agent {agent} or vehicle '{vehicle}' of the contact in "
                 f"'{events_path}' (files of different runs?)")
        me = lives[0]
        for k in range(1, before + 1):
            row = obs.get((step - k + 1, agent))  # acted on in step s - k + 1: the state of timestep s - k
            state = fcd.get(step - k, {})
            if row is None or me not in state or vehicle not in state:
                break  # before this life's spawn, or the vehicle not yet inserted
            d = math.dist(state[me][:2], state[vehicle][:2])
            checked += 1
            seen += d <= max(row[0], row[1]) + 1e-6
            if k == 1:
                standing_struck += state[vehicle][2] < standing
                commanded_before.append(row[2])
    commanded_before.sort()
    return {
        "events": events_path, "contacts": len(contacts), "steps_checked": checked,
        "struck_observed_share": seen / checked if checked else float("nan"),
        "struck_standing_at_step_before": standing_struck,
        "commanded_speed_at_step_before_median": percentile(commanded_before, 0.5),
    }


def main():
    p = OneLineParser(description=__doc__.split("\n\n")[0])
    p.add_argument("obs", nargs="+")
    p.add_argument("--events")
    p.add_argument("--fcd")
    p.add_argument("--before", type=int, default=10)
    p.add_argument("--length", type=float, default=0.16)
    p.add_argument("--standing", type=float, default=0.05)
    p.add_argument("--tight", type=float, default=-0.3)
    p.add_argument("--json")
    a = p.parse_args()
    if a.before < 1:
        p.error("--before must be at least 1")
    for name in ("length", "standing"):
        if not getattr(a, name) > 0:
            p.error(f"--{name} must be positive")
    if not -0.61 < a.tight < 0:
        p.error("--tight must be a right-turn steering angle in (-0.61, 0) rad")
    if (a.events is None) != (a.fcd is None):
        p.error("--events and --fcd go together (the contacts of one run)")
    if a.events and len(a.obs) != 1:
        p.error("with --events and --fcd, give that run's one OBS.jsonl")
    r = {"obs": a.obs}
    runs = [read_obs(path) for path in a.obs]  # each file read once
    if a.events:
        r.update(contacts_analysis(a.events, runs[0], a.fcd, a.before, a.length, a.standing))
        print(f"{r['contacts']} cav_into_vehicle contacts; struck vehicle among the 2 observed neighbours in "
              f"{100 * r['struck_observed_share']:.1f} % of {r['steps_checked']} agent-steps before them; standing "
              f"at the step before in {r['struck_standing_at_step_before']}; commanded speed then (median) "
              f"{r['commanded_speed_at_step_before_median']:.2f} m/s")
    r.update(commanded(runs, a.standing, a.tight))
    pc = r["commanded_speed_percentiles"]
    print(f"commanded speed over {r['agent_steps']} agent-steps: percentiles 1/5/25/50 {pc['1']:.2f} / {pc['5']:.2f} / "
          f"{pc['25']:.2f} / {pc['50']:.2f} m/s; below {a.standing} m/s in "
          f"{100 * r['commanded_below_standing_share']:.2f} %")
    t = r["tight_right_turns"]
    if t["agent_steps"]:
        print(f"steering below {a.tight} rad in {t['agent_steps']} agent-steps: right bound at "
              f"{1000 * t['right_bound_mean']:.1f} mm on average, {1000 * t['right_bound_min']:.1f} mm at the closest, "
              f"within 2 mm in {100 * t['right_bound_within_2mm_share']:.1f} %")
    else:
        print(f"steering below {a.tight} rad in no agent-step")
    if a.json:
        write_json_atomically(a.json, r, fail)


if __name__ == "__main__":
    sys.exit(main())
