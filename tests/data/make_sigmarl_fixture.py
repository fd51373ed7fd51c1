#!/usr/bin/python3
"""Writes SigmaRL-style checkpoint folders with random weights for tests/import_sigmarl_test.cpp.

usage: make_sigmarl_fixture.py DIR

DIR/xp/         reward12.50_{policy,priority_policy,critic}.pth and reward12.50_data.json: the best checkpoint;
                reward9.80_{policy,priority_policy}.pth: other weights, which the importer must not pick (9.80
                sorts after 12.50 as text, before it as a number)
DIR/wrong_key/  reward1.00_policy.pth whose output layer has a key torchrl's MultiAgentMLP does not write
DIR/no_policy/  a critic only
DIR/expected.json  random observations and what the best checkpoint's actors do with them, by a plain
                PyTorch forward: decision mode actions [speed m/s, steering rad] = tanh(loc) * (1, 35 deg),
                priority scores = tanh(loc); loc is the first half of the last layer's outputs.
"""
import json
import math
import os
import sys

import torch

PREFIX = "module.0.module.0.agent_networks.0."


def mlp(inputs, outputs):
    net = torch.nn.Sequential(torch.nn.Linear(inputs, 256), torch.nn.Tanh(), torch.nn.Linear(256, 256),
                              torch.nn.Tanh(), torch.nn.Linear(256, outputs))
    with torch.no_grad():
        net[4].weight.mul_(8.0)  # PyTorch's init gives |loc| < 0.5: widen it so tanh's curved range is tested
    return net


def state_dict(net):
    return {PREFIX + k: v for k, v in net.state_dict().items()}


def save(folder, name, obj):
    os.makedirs(folder, exist_ok=True)
    torch.save(obj, os.path.join(folder, name))


def mode(net, obs, half_width):
    with torch.no_grad():
        loc = net(obs).chunk(2, dim=-1)[0]
        return torch.tanh(loc) * torch.tensor(half_width)


def main(out):
    torch.manual_seed(7)
    decision, priority = mlp(36, 4), mlp(32, 2)
    xp = os.path.join(out, "xp")
    save(xp, "reward12.50_policy.pth", state_dict(decision))
    save(xp, "reward12.50_priority_policy.pth", state_dict(priority))
    save(xp, "reward12.50_critic.pth", state_dict(mlp(4 * 36, 1)))
    with open(os.path.join(xp, "reward12.50_data.json"), "w") as f:
        json.dump({"parameters": {"model_name": "reward12.50"}}, f)
    save(xp, "reward9.80_policy.pth", state_dict(mlp(36, 4)))
    save(xp, "reward9.80_priority_policy.pth", state_dict(mlp(32, 2)))

    wrong = state_dict(mlp(36, 4))
    wrong["module.0.module.0.agent_networks.0.4.weights"] = wrong.pop(PREFIX + "4.weight")
    save(os.path.join(out, "wrong_key"), "reward1.00_policy.pth", wrong)
    save(os.path.join(out, "no_policy"), "reward1.00_critic.pth", state_dict(mlp(4 * 32, 1)))

    decision_obs = torch.rand(6, 36) * 8 - 4
    priority_obs = torch.rand(6, 32) * 8 - 4
    expected = {
        "decision_obs": decision_obs.tolist(),
        "decision_actions": mode(decision, decision_obs, [1.0, math.radians(35.0)]).tolist(),
        "priority_obs": priority_obs.tolist(),
        "priority_scores": mode(priority, priority_obs, [1.0]).squeeze(-1).tolist(),
    }
    with open(os.path.join(out, "expected.json"), "w") as f:
        json.dump(expected, f)


if __name__ == "__main__":
    main(sys.argv[1])
