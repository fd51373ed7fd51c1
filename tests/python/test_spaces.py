# Spaces, shapes and the ParallelEnv API surface.
import numpy as np


def test_m1_spaces_and_shapes(xs, make_env):
    env = make_env(scenario="cpm_intersection", model="m1", seed=0)
    assert env.possible_agents == ["agent_0", "agent_1", "agent_2", "agent_3"]
    assert env.agents == []
    obs_space = env.observation_space("agent_0")
    act_space = env.action_space("agent_2")
    assert obs_space.shape == (36,) and obs_space.dtype == np.float32
    assert act_space.shape == (2,) and act_space.dtype == np.float32
    np.testing.assert_allclose(act_space.high, [1.0, np.deg2rad(35)], rtol=1e-6)
    np.testing.assert_allclose(act_space.low, -act_space.high)
    assert act_space.contains(act_space.sample())
    observations, infos = env.reset(seed=0)
    assert env.agents == env.possible_agents
    assert set(observations) == set(infos) == set(env.possible_agents)
    for agent, obs in observations.items():
        assert obs.dtype == np.float32 and obs.shape == (36,)
        assert obs_space.contains(obs)
        np.testing.assert_array_equal(obs[32:], 0.0)  # action slots: nobody has acted yet
        assert len(infos[agent]["neighbours"]) == 2
    actions = {a: env.action_space(a).sample() for a in env.agents}
    observations, rewards, terminations, truncations, infos = env.step(actions)
    for mapping in (observations, rewards, terminations, truncations, infos):
        assert set(mapping) == set(env.possible_agents)
    assert all(isinstance(r, float) for r in rewards.values())
    assert env.render() is None
    assert env.metadata["name"] == "xpmarl_sumo_v0"
    env.close()


def test_m2_observations_have_32_values(xs, make_env):
    env = make_env(scenario="cpm_intersection", model="m2", seed=0, agents=3)
    assert env.observation_space("agent_0").shape == (32,)
    observations, _ = env.reset()
    assert len(observations) == 3
    assert all(o.shape == (32,) for o in observations.values())
    env.close()


def test_scenario_json_path(xs, source_dir, make_env):
    # A scenario JSON path works as the shipped names do.
    env = make_env(scenario=str(source_dir / "sumo_net/scenarios/cpm_merge_in.json"), model="m2", seed=1)
    observations, _ = env.reset()
    assert len(observations) == len(env.possible_agents) > 0
    env.close()


def test_generated_network_with_traffic(binary_dir, tmp_path, make_env):
    import subprocess
    out = tmp_path / "gen"
    subprocess.run([str(binary_dir / "xpmarl-generate"), "--type", "grid", "--size", "3", "--agents", "4",
                    "--routes", "8", "--route-length", "5", "--vehicles-per-km", "15", "--steps", "100", "--seed", "2",
                    "--name", "g", "--out", str(out)], check=True, capture_output=True)
    env = make_env(scenario=str(out / "g.json"), model="m2", seed=0)
    assert len(env.possible_agents) == 4
    env.reset()
    for _ in range(50):
        env.step({a: env.action_space(a).sample() for a in env.possible_agents})


def test_fcd_output_and_background_options(make_env, tmp_path):
    fcd = tmp_path / "run.fcd.xml"
    env = make_env(scenario="cpm_full", model="m2", seed=0, agents=5, background=3, fcd_output=str(fcd))
    assert len(env.possible_agents) == 5
    env.reset()
    for _ in range(30):
        env.step({a: np.array([0.5, 0.0]) for a in env.possible_agents})
    env.close()
    text = fcd.read_text()
    assert 'id="cav0.' in text and 'id="bg' in text
