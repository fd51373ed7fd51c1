# Stepping: 1,000 random steps, determinism, and step-by-step equivalence with the C++ environment.
import json
import subprocess

import numpy as np
import pytest


def random_actions(rng, agents):
    return {a: np.array([rng.uniform(-1, 1), rng.uniform(-0.61, 0.61)]) for a in agents}


def test_thousand_random_steps_with_resets(xs, make_env):
    env = make_env(scenario="cpm_intersection", model="m1", seed=3, rules="training")
    rng = np.random.default_rng(0)
    observations, _ = env.reset()
    episodes = 1
    for _ in range(1000):
        observations, rewards, terminations, truncations, infos = env.step(random_actions(rng, env.agents))
        assert all(np.isfinite(o).all() for o in observations.values())
        assert all(np.isfinite(r) for r in rewards.values())
        if any(terminations.values()) or any(truncations.values()):
            assert env.agents == []
            observations, _ = env.reset()
            episodes += 1
    assert episodes > 1  # training rules with random actions: collisions end episodes
    assert env.metrics()["steps"] == 1000
    env.close()


def trace(make_env, seed, steps, action_seed, **options):
    env = make_env(scenario="cpm_full", model="m2", seed=seed, **options)
    rng = np.random.default_rng(action_seed)
    observations, _ = env.reset()
    states = [(np.stack(list(observations.values())), None)]
    for _ in range(steps):
        observations, rewards, *_ = env.step(random_actions(rng, env.possible_agents))
        states.append((np.stack(list(observations.values())), np.array(list(rewards.values()))))
    env.close()
    return states


def test_same_seed_same_observations(make_env):
    a = trace(make_env, seed=5, steps=100, action_seed=1)
    b = trace(make_env, seed=5, steps=100, action_seed=1)
    for (oa, ra), (ob, rb) in zip(a, b):
        np.testing.assert_array_equal(oa, ob)
        if ra is not None:
            np.testing.assert_array_equal(ra, rb)
    c = trace(make_env, seed=6, steps=0, action_seed=1)
    assert not np.array_equal(a[0][0], c[0][0])


def test_step_by_step_equals_cpp_environment(xs, binary_dir, tmp_path, make_env):
    steps, seed = 300, 2
    rng = np.random.default_rng(7)
    env = make_env(scenario="cpm_full", model="m2", seed=seed)
    observations, _ = env.reset()
    python_states = [(np.stack(list(observations.values())), None)]
    lines = []
    for _ in range(steps):
        actions = random_actions(rng, env.possible_agents)
        lines.append(" ".join(f"{v:.17g}" for a in env.possible_agents for v in actions[a]))
        observations, rewards, terminations, truncations, _ = env.step(actions)
        python_states.append((np.stack(list(observations.values())), np.array(list(rewards.values()))))
    env.close()
    actions_file = tmp_path / "actions.txt"
    actions_file.write_text("\n".join(lines) + "\n")
    out = subprocess.run([str(binary_dir / "xpmarl-test-env-trace"), "cpm_full", str(seed), str(actions_file)],
                         check=True, capture_output=True, text=True).stdout
    cpp_states = [json.loads(line) for line in out.splitlines()]
    assert len(cpp_states) == steps + 1
    for (obs, rewards), cpp in zip(python_states, cpp_states):
        np.testing.assert_allclose(obs, np.array(cpp["observations"]), rtol=0, atol=1e-6)
        if rewards is not None:
            np.testing.assert_allclose(rewards, np.array(cpp["rewards"]), rtol=0, atol=1e-6)


def test_steps_option_truncates_and_reset_moves_to_the_next_episode(xs):
    with xs.parallel_env(scenario="cpm_intersection", model="m2", seed=9, steps=10, rules="testing") as env:
        first, _ = env.reset()
        for t in range(10):
            _, _, terminations, truncations, _ = env.step({a: np.zeros(2) for a in env.agents})
            assert all(truncations.values()) == (t == 9) and not any(terminations.values())
        assert env.agents == []
        with pytest.raises(xs.Error, match="call reset"):
            env.step({})
        second, _ = env.reset()  # seed None: the run's next episode seed, as xpmarl-sumo resets
        assert not np.array_equal(first["agent_0"], second["agent_0"])
        again, _ = env.reset(seed=9)
        np.testing.assert_array_equal(first["agent_0"], again["agent_0"])
