#!/usr/bin/python3
"""What standing still is worth in SPEC 5's reward (issue 16, docs/RESULTS.md "Waiting against crashing"): drives a
controller in a scenario through the Python module xpmarl_sumo (the C++ environment) and splits the per-step
rewards of its agents into steps commanding less than --standing m/s ("standing") and the rest ("moving").

  evaluation/standing_reward.py SCENARIO --controller rule|m1..m5 [--policy FILE] [--agents 4] [--background 24]
                                [--warmup 300] [--seeds 4] [--standing 0.05] [--json OUT]

SCENARIO is a shipped name or a scenario JSON file (a training pool's network, say); each seed runs one episode of
its length (a pool network's is 128 steps: one training fragment) after --warmup steps of its SUMO traffic alone,
under testing rules (an agent in a collision is re-spawned and the episode goes on), seeds 0 .. --seeds - 1. Needs the module built (bash .ci/setup);
it is found in build/python of this checkout unless PYTHONPATH names another."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from tool_cli import failer, one_line_parser, write_json_atomically  # noqa: E402

fail = failer("standing_reward: error")
OneLineParser = one_line_parser(fail)


def main():
    p = OneLineParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario")
    p.add_argument("--controller", required=True, choices=["rule", "m1", "m2", "m3", "m4", "m5"])
    p.add_argument("--policy")
    p.add_argument("--agents", type=int, default=4)
    p.add_argument("--background", type=int, default=24)
    p.add_argument("--warmup", type=int, default=300)
    p.add_argument("--seeds", type=int, default=4)
    p.add_argument("--standing", type=float, default=0.05)
    p.add_argument("--json")
    a = p.parse_args()
    for name, low in (("agents", 1), ("background", 0), ("warmup", 0), ("seeds", 1)):
        if getattr(a, name) < low:
            p.error(f"--{name} must be at least {low}")
    if not a.standing > 0:
        p.error("--standing must be positive")
    if a.policy and a.controller == "rule":
        p.error("--policy is for m1 .. m5")
    if a.policy and not os.path.isfile(a.policy):
        fail(f"--policy '{a.policy}': no such file")
    sys.path.insert(0, os.path.join(HERE, "..", "build", "python"))
    os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
    try:
        import xpmarl_sumo
    except ImportError as e:
        fail(f"cannot import the Python module xpmarl_sumo ({e}); build it with bash .ci/setup")
    split = {"standing": [], "moving": []}
    try:
        for seed in range(a.seeds):
            env = xpmarl_sumo.parallel_env(scenario=a.scenario, model="m2" if a.controller == "rule" else a.controller,
                                           seed=seed, agents=a.agents, background=a.background, rules="testing",
                                           background_warmup=a.warmup)
            try:
                controller = xpmarl_sumo.load_controller(a.controller, policy=a.policy or "", seed=seed)
                observations, infos = env.reset()
                while env.agents:
                    actions = controller.act(env) if a.controller == "rule" else controller.act(observations, infos)
                    observations, rewards, _, _, infos = env.step(actions)
                    for agent, r in rewards.items():
                        split["standing" if float(actions[agent][0]) < a.standing else "moving"].append(float(r))
            finally:
                env.close()
    except (xpmarl_sumo.ConfigError, xpmarl_sumo.Error, OSError) as e:
        fail(str(e).splitlines()[0] if str(e) else e.__class__.__name__)
    out = {"scenario": a.scenario, "controller": a.controller, "policy": a.policy, "agents": a.agents,
           "background": a.background, "warmup": a.warmup, "seeds": a.seeds}
    for name, rewards in split.items():
        n = len(rewards)
        out[name] = {"agent_steps": n, "mean_reward": sum(rewards) / n if n else math.nan,
                     "negative_share": sum(r < -0.01 for r in rewards) / n if n else math.nan}
        print(f"{name}: {n} agent-steps, mean reward {out[name]['mean_reward']:.4f} per step, "
              f"below -0.01 in {100 * out[name]['negative_share']:.1f} %")
    if a.json:
        write_json_atomically(a.json, out, fail)


if __name__ == "__main__":
    sys.exit(main())
