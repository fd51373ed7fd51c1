# Every error arrives as a Python exception carrying the C++ message; none aborts the interpreter.
import numpy as np
import pytest


@pytest.fixture
def env(xs, make_env):
    e = make_env(scenario="cpm_intersection", model="m1", seed=0)
    e.reset()
    yield e
    e.close()


def zero_actions(env):
    return {a: np.zeros(2) for a in env.possible_agents}


def test_bad_scenario_file(xs, tmp_path, make_env):
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "agents": "many"}')
    with pytest.raises(xs.ConfigError, match="bad.json"):
        make_env(scenario=str(bad))
    with pytest.raises(xs.ConfigError, match="no_such_scenario"):
        make_env(scenario="no_such_scenario")


def test_bad_options(xs, make_env):
    with pytest.raises(xs.ConfigError, match="unknown option 'agnets'"):
        make_env(agnets=3)
    with pytest.raises(xs.ConfigError, match="model: unknown controller 'm9'"):
        make_env(model="m9")
    with pytest.raises(xs.ConfigError, match="rules"):
        make_env(rules="sometimes")
    with pytest.raises(xs.ConfigError, match="fcd"):
        make_env(fcd_output="/nonexistent-dir/run.fcd.xml")


def test_wrong_action_shape(env):
    actions = zero_actions(env)
    actions["agent_1"] = np.zeros(3)
    with pytest.raises(ValueError, match=r"action of agent_1: expected shape \(2,\).*got \(3,\)"):
        env.step(actions)


def test_nan_action(xs, env):
    actions = zero_actions(env)
    actions["agent_2"] = np.array([np.nan, 0.0])
    with pytest.raises(xs.Error, match="non-finite action"):
        env.step(actions)


def test_unknown_and_missing_agent(env):
    actions = zero_actions(env)
    actions["agent_99"] = np.zeros(2)
    with pytest.raises(KeyError, match="unknown agent 'agent_99'"):
        env.step(actions)
    del actions["agent_99"], actions["agent_0"]
    with pytest.raises(KeyError, match="no action for agent_0"):
        env.step(actions)
    with pytest.raises(KeyError, match="unknown agent"):
        env.action_space("nobody")


def test_step_before_reset(xs, make_env):
    e = make_env(scenario="cpm_intersection", model="m2")
    with pytest.raises(xs.Error, match="call reset"):
        e.step({})
    e.close()


def test_sumo_error(xs, tmp_path, source_dir, make_env):
    net = tmp_path / "broken.net.xml"
    net.write_text("<net><edge id='a'></net>")
    with pytest.raises(xs.Error, match="broken.net.xml"):
        make_env(scenario="", net=str(net), routes=[str(source_dir / "sumo_net/cpm_loops.rou.xml")])


def test_controller_errors(xs, tmp_path, source_dir):
    with pytest.raises(xs.Error, match="reads 36 values, M2 MAPPO needs 32"):
        xs.load_controller("m2", policy=str(source_dir / "models/m1.pt"))
    with pytest.raises(xs.Error, match="nothing.pt"):
        xs.load_controller("m1", policy=str(tmp_path / "nothing.pt"))
    with pytest.raises(xs.ConfigError, match="unknown controller 'm7'"):
        xs.load_controller("m7")
    with pytest.raises(xs.ConfigError, match="no trained policy"):
        xs.load_controller("m3")


def test_the_interpreter_survives(xs, make_env):
    # After every error above, the module still works in this process.
    e = make_env(scenario="cpm_intersection", model="m2", seed=1)
    observations, _ = e.reset()
    assert len(observations) == 4
    e.close()
