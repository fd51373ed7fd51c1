#!/usr/bin/python3
"""Converts a SigmaRL (XP-MARL reference) checkpoint folder into an xpmarl-sumo policy file.

    python3 training/import_sigmarl.py --folder DIR [--checkpoint best|final] --out FILE.pt [--model m1..m5]

Input: the folder SigmaRL saves a training run to. "best" takes reward<R>_policy.pth with the highest R (and
reward<R>_priority_policy.pth if there is one), "final" takes final_policy.pth (and
final_priority_policy.pth). Each is a torchrl ProbabilisticActor state dict whose only parameters are the
shared-parameter MultiAgentMLP: module.0.module.0.agent_networks.0.{0,2,4}.{weight,bias}.

Output: the policy file of src/rl/torch_policy.h, a torch.save zip of a plain dict {name: float32 tensor}
("decision.layers.<i>.weight|bias", "priority.layers.<i>...") that LibTorch's torch::pickle_load reads.
Written through a temporary file and os.replace, so FILE is never left half-written.

Accepted layout, exactly: Linear(in, 256)-Tanh-Linear(256, 256)-Tanh-Linear(256, 2 * d), the outputs being
(loc_1..loc_d, raw scale_1..raw scale_d) as NormalParamExtractor splits them; decision: in 32 (M2) or 36
(M1, M3, M4, M5), d = 2; priority: in 32, d = 1. Any other key, depth, width or shape is refused, since
xpmarl-sumo would run it as this layout. The activation and the scale mapping are not in a state dict: they
are those of SigmaRL's actors (Tanh; NormalParamExtractor's default biased_softplus_1.0 with scale_lb 1e-4;
TanhNormal over the action spec), which are xpmarl-sumo's (SPEC 7.1), so the file is run as trained.

Critics and the <name>_data.json training record are not converted: xpmarl-sumo only runs the actors.

Prints one line saying what was converted. Bad input (missing folder, no policy file, not a state dict,
unknown keys, wrong shapes, a layout that does not fit --model) is one line on stderr naming the file and
the problem, exit code 2.
"""
import argparse
import os
import re
import sys
import tempfile

PROG = "import_sigmarl"
HIDDEN = 256
MLP_PREFIX = "module.0.module.0.agent_networks.0."
LINEAR_LAYERS = (0, 2, 4)  # torch.nn.Sequential indices of the Linear layers; the Tanh layers hold nothing
REWARD_POLICY = re.compile(r"^reward(-?\d+(?:\.\d+)?)_policy\.pth$")
# --model: decision inputs and whether the model needs a learned priority policy (None: either).
MODEL_LAYOUTS = {"m1": (36, True), "m2": (32, False), "m3": (36, None), "m4": (36, None), "m5": (36, True)}


class BadInput(Exception):
    """One line for stderr: what is wrong and with which file."""


class Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's usage block would break the one-line error contract
        raise BadInput(message + " (see --help)")


def parse_args(argv):
    p = Parser(prog=PROG, description="Convert a SigmaRL checkpoint folder into an xpmarl-sumo policy file.")
    p.add_argument("--folder", required=True, help="SigmaRL checkpoint folder (reward*_policy.pth, final_*.pth)")
    p.add_argument("--checkpoint", choices=("best", "final"), default="best",
                   help="best: the reward<R>_* files with the highest R (default); final: final_*")
    p.add_argument("--out", required=True, help="policy file to write (e.g. m1.pt)")
    p.add_argument("--model", choices=sorted(MODEL_LAYOUTS), help="refuse unless the layout fits this model")
    return p.parse_args(argv)


def checkpoint_files(folder, checkpoint):
    """(stem, policy path, priority policy path or None) of the chosen checkpoint."""
    if not os.path.isdir(folder):
        raise BadInput(f"{folder}: no such folder")
    names = os.listdir(folder)
    if checkpoint == "final":
        stem = "final"
        if "final_policy.pth" not in names:
            raise BadInput(f"{folder}: no final_policy.pth in it")
    else:
        rewards = [(float(m.group(1)), m.group(1)) for m in map(REWARD_POLICY.match, names) if m]
        if not rewards:
            hint = " (it has final_policy.pth: use --checkpoint final)" if "final_policy.pth" in names else ""
            raise BadInput(f"{folder}: no reward<R>_policy.pth in it{hint}")
        stem = "reward" + max(rewards)[1]
    priority = stem + "_priority_policy.pth"
    return (stem, os.path.join(folder, stem + "_policy.pth"),
            os.path.join(folder, priority) if priority in names else None)


def load_state_dict(torch, path):
    try:
        # weights_only: a state dict needs no code to unpickle, and a foreign file must not run any.
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many types for a foreign or truncated file
        detail = (str(e).strip().splitlines() or [type(e).__name__])[0]
        raise BadInput(f"{path}: not a readable torch state dict ({detail})")
    if not isinstance(state, dict) or not all(isinstance(k, str) for k in state):
        raise BadInput(f"{path}: not a state dict (it holds a {type(state).__name__})")
    return state


def actor_layers(torch, path, state, inputs, action_dim):
    """The three (weight, bias) pairs of an actor, checked against the accepted layout."""
    keys = [f"{MLP_PREFIX}{layer}.{p}" for layer in LINEAR_LAYERS for p in ("weight", "bias")]
    unknown = sorted(set(state) - set(keys))
    if unknown:
        raise BadInput(f"{path}: unknown key '{unknown[0]}' ({len(unknown)} unknown in all); expected only the "
                       f"2 x {HIDDEN} MultiAgentMLP keys {MLP_PREFIX}{{0,2,4}}.{{weight,bias}}")
    missing = [k for k in keys if k not in state]
    if missing:
        raise BadInput(f"{path}: missing key '{missing[0]}' ({len(missing)} missing in all)")
    for key in keys:
        if not isinstance(state[key], torch.Tensor) or not state[key].is_floating_point():
            raise BadInput(f"{path}: '{key}' is not a floating-point tensor")
    first = state[keys[0]]
    if first.dim() != 2 or first.shape[1] not in inputs:
        raise BadInput(f"{path}: '{keys[0]}' has shape {list(first.shape)}, expected [{HIDDEN}, "
                       + " or ".join(map(str, inputs)) + "]")
    widths = (first.shape[1], HIDDEN, HIDDEN, 2 * action_dim)
    for i, layer in enumerate(LINEAR_LAYERS):
        for p, shape in (("weight", [widths[i + 1], widths[i]]), ("bias", [widths[i + 1]])):
            key = f"{MLP_PREFIX}{layer}.{p}"
            if list(state[key].shape) != shape:
                raise BadInput(f"{path}: '{key}' has shape {list(state[key].shape)}, expected {shape}")
            if not torch.isfinite(state[key]).all():
                raise BadInput(f"{path}: '{key}' has non-finite values")
    return [(state[f"{MLP_PREFIX}{layer}.weight"], state[f"{MLP_PREFIX}{layer}.bias"]) for layer in LINEAR_LAYERS]


def add_actor(out, prefix, layers):
    for layer, (w, b) in zip(LINEAR_LAYERS, layers):
        # Fresh float32 copies: a view would drag its whole source storage into the file.
        out[f"{prefix}layers.{layer}.weight"] = w.detach().float().contiguous().clone()
        out[f"{prefix}layers.{layer}.bias"] = b.detach().float().contiguous().clone()


def check_model(model, decision_inputs, has_priority, policy_path):
    inputs, priority = MODEL_LAYOUTS[model]
    if decision_inputs != inputs:
        raise BadInput(f"{policy_path}: the decision actor reads {decision_inputs} values, "
                       f"{model} needs {inputs}")
    if priority is not None and has_priority != priority:
        need = "needs a priority policy, the checkpoint has none" if priority else \
            "has no learned priority policy, the checkpoint has one (a different model?)"
        raise BadInput(f"{policy_path}: {model} {need}")


def write_atomically(torch, path, tensors):
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise BadInput(f"{path}: its folder does not exist")
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    except OSError as e:
        raise BadInput(f"{path}: cannot write there ({e.strerror})")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # mkstemp's 0600 would hide the policy from the other users of a run
        with os.fdopen(fd, "wb") as f:
            # The zip format (torch.save's default) is what torch::pickle_load reads; a plain dict, since
            # LibTorch's unpickler turns an OrderedDict (what state_dict() returns) into None.
            torch.save(tensors, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as e:
        raise BadInput(f"{path}: cannot write it ({e.strerror})")
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def layout_name(decision_inputs, has_priority):
    if decision_inputs == 32:
        return "32 decision inputs, the M2 layout"
    return "36 decision inputs, the " + ("M1/M5" if has_priority else "M3/M4") + " layout"


def convert(args):
    try:
        import torch
    except ImportError:
        raise BadInput("python3 cannot import torch (apt-get install python3-torch)")
    stem, policy_path, priority_path = checkpoint_files(args.folder, args.checkpoint)
    out = {}
    decision = actor_layers(torch, policy_path, load_state_dict(torch, policy_path), (32, 36), 2)
    decision_inputs = decision[0][0].shape[1]
    if args.model:
        check_model(args.model, decision_inputs, priority_path is not None, policy_path)
    add_actor(out, "decision.", decision)
    converted = f"{os.path.basename(policy_path)} (decision actor {decision_inputs}-256-256-4)"
    if priority_path:
        add_actor(out, "priority.", actor_layers(torch, priority_path, load_state_dict(torch, priority_path),
                                                 (32,), 1))
        converted += f" + {os.path.basename(priority_path)} (priority actor 32-256-256-2)"
    write_atomically(torch, args.out, out)
    rest = sorted(n for n in os.listdir(args.folder) if n.startswith(stem + "_"))
    critics = [n for n in rest if n.endswith("critic.pth")]
    records = [n for n in rest if n.endswith("_data.json")]
    skipped = ([", ".join(critics) + " (critics: xpmarl-sumo needs only the actors)"] if critics else []) + \
              ([", ".join(records) + " (training record)"] if records else [])
    layout = layout_name(decision_inputs, priority_path is not None)
    priority = "yes" if priority_path else "no"
    print(f"{PROG}: wrote {args.out} from {args.folder}: {converted}; {layout}, priority policy {priority}; "
          f"not converted: " + ("; ".join(skipped) or "nothing"))


def main(argv):
    try:
        convert(parse_args(argv))
    except BadInput as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
