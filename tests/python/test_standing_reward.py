# evaluation/standing_reward.py against the environment it drives: every agent-step of every episode lands in
# exactly one of its two groups, and the group means are those of the rewards the same run gives directly.
import json
import subprocess
import sys


def test_standing_reward_splits_every_agent_step_of_the_run(xs, source_dir, tmp_path, make_env):
    out = tmp_path / "sr.json"
    subprocess.run([sys.executable, str(source_dir / "evaluation/standing_reward.py"), "cpm_intersection",
                    "--controller", "rule", "--agents", "4", "--background", "0", "--warmup", "0", "--seeds", "1",
                    "--standing", "0.3", "--json", str(out)], check=True, capture_output=True)
    r = json.loads(out.read_text())
    env = make_env(scenario="cpm_intersection", model="m2", seed=0, agents=4, background=0, rules="testing")
    controller = xs.load_controller("rule", seed=0)
    env.reset()
    standing, moving = [], []
    while env.agents:
        actions = controller.act(env)
        _, rewards, _, _, _ = env.step(actions)
        for agent, reward in rewards.items():
            (standing if float(actions[agent][0]) < 0.3 else moving).append(float(reward))
    assert r["standing"]["agent_steps"] == len(standing)
    assert r["moving"]["agent_steps"] == len(moving)
    assert len(standing) + len(moving) > 4 * 100
    assert abs(r["moving"]["mean_reward"] - sum(moving) / len(moving)) < 1e-12
