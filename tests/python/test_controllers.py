# The controllers from Python (the one controller factory) and XP-MARL's two stages.
import json
import os
import re
import subprocess
import sys

import numpy as np


def test_m1_from_python_chooses_the_actions_of_xpmarl_sumo(xs, binary_dir, source_dir, tmp_path, make_env):
    steps = 60
    obs_file = tmp_path / "obs.jsonl"
    subprocess.run([str(binary_dir / "xpmarl-sumo"), "--scenario", "cpm_full", "--controller", "m1", "--steps",
                    str(steps), "--seed", "4", "--quiet", "--obs-output", str(obs_file)], check=True,
                   capture_output=True)
    reference = [json.loads(line) for line in obs_file.read_text().splitlines()]
    env = make_env(scenario="cpm_full", model="m1", seed=4)
    controller = xs.load_controller("m1", policy=str(source_dir / "models/m1.pt"), seed=4)
    assert controller.is_learned and "M1" in controller.name
    observations, infos = env.reset()
    n = len(env.possible_agents)
    assert len(reference) == steps * n
    for t in range(steps):
        actions = controller.act(observations, infos)
        rows = reference[t * n:(t + 1) * n]
        for row in rows:
            agent = f"agent_{row['agent']}"
            np.testing.assert_allclose(actions[agent], row["action"], rtol=0, atol=1e-9)
            assert controller.last_rank.index(row["agent"]) == row["rank"]
        observations, _, _, _, infos = env.step(actions)
    env.close()


def test_act_on_dicts_equals_act_on_env(xs, make_env):
    env = make_env(scenario="cpm_intersection", model="m1", seed=1)
    a = xs.load_controller("m1")  # the shipped models/m1.pt
    b = xs.load_controller("m1")
    observations, infos = env.reset()
    for _ in range(20):
        from_dicts = a.act(observations, infos)
        from_env = b.act(env)
        for agent in env.possible_agents:
            np.testing.assert_array_equal(from_dicts[agent], from_env[agent])
        observations, _, _, _, infos = env.step(from_dicts)
    env.close()


def test_rule_and_m2_controllers(xs, make_env):
    env = make_env(scenario="cpm_intersection", model="m2", seed=0)
    env.reset()
    rule = xs.load_controller("rule")
    assert not rule.is_learned
    assert set(rule.act(env)) == set(env.possible_agents)
    m2 = xs.load_controller("m2", policy="random", seed=3)
    assert not m2.is_learned
    observations, infos = env.reset()
    assert set(m2.act(observations, infos)) == set(env.possible_agents)
    env.close()


def linear_policy(rows, agents):
    # Depends on its own row only (the DecisionPolicy contract), and reads the action slots.
    rows = np.asarray(rows, dtype=np.float64)
    speed = 0.3 + 0.1 * np.tanh(rows[:, :32].sum(axis=1)) + 0.2 * rows[:, 32] + 0.1 * rows[:, 34]
    steering = 0.05 * np.tanh(rows[:, 1]) + 0.1 * rows[:, 33]
    return np.stack([speed, steering], axis=1)


def test_two_stages_rank_and_propagated_slots(xs, make_env):
    env = make_env(scenario="cpm_full", model="m1", seed=2)
    observations, infos = env.reset()
    agents = env.possible_agents
    scores = {a: float(np.sin(3.0 * i)) for i, a in enumerate(agents)}
    result = env.propagate(scores, linear_policy)
    expected_rank = [agents[i] for i in xs.rank_by_priority([scores[a] for a in agents])]
    assert result["rank"] == expected_rank == sorted(agents, key=lambda a: -scores[a])
    position = {a: k for k, a in enumerate(result["rank"])}
    neighbours = env.neighbour_agents()
    for a in agents:
        seen = result["observations"][a]
        np.testing.assert_array_equal(seen[:32], observations[a][:32])
        for k, nb in enumerate(neighbours[a]):
            slot = seen[32 + 2 * k:34 + 2 * k]
            if nb is not None and position[nb] < position[a]:
                np.testing.assert_allclose(slot, result["actions"][nb], rtol=1e-6)  # float32 rows
            else:
                np.testing.assert_array_equal(slot, 0.0)
        np.testing.assert_allclose(result["actions"][a], linear_policy(seen[None, :], [a])[0], rtol=1e-12)
    sequential = env.propagate(scores, linear_policy, sequential=True)
    for a in agents:
        np.testing.assert_array_equal(sequential["actions"][a], result["actions"][a])
    # The array form of the same stage.
    n = len(agents)
    base = np.stack([observations[a] for a in agents])
    nb_index = np.array([[agents.index(x) if x is not None else -1 for x in neighbours[a]] for a in agents])
    actions, seen = xs.propagate(base, nb_index, xs.rank_by_priority([scores[a] for a in agents]), linear_policy)
    assert actions.shape == (n, 2) and seen.shape == (n, 36)
    np.testing.assert_array_equal(actions, np.stack([result["actions"][a] for a in agents]))
    env.close()


def test_readme_example_prints_the_collision_rate_of_xpmarl_sumo(source_dir, binary_dir):
    readme = (source_dir / "README.md").read_text()
    example = next(block.split("```")[0] for block in readme.split("```python\n")[1:] if "load_controller" in block)
    assert len(example.strip().splitlines()) <= 10
    env = dict(os.environ, PYTHONPATH=str(binary_dir / "python"))
    printed = subprocess.run([sys.executable, "-c", example], cwd=source_dir, env=env, check=True,
                             capture_output=True, text=True).stdout
    summary = subprocess.run([str(binary_dir / "xpmarl-sumo"), "--scenario", "cpm_full", "--quiet"], check=True,
                             capture_output=True, text=True).stdout
    total = re.search(r"total ([0-9.]+) %", summary).group(1)
    assert printed.strip() == f"collision rate {total} %"
