#!/usr/bin/python3
"""Writes the actors held by a checkpoint of ../shared/reftrain (the reference's training, ported) as a SigmaRL
checkpoint folder, so that training/import_sigmarl.py --checkpoint final converts them like the authors' files.

    . ../shared/reftrain/env.sh   # the checkpoint pickles the VMAS env and the port's classes: REFTRAIN, PYTHONPATH
    python3 training/export_reftrain_policy.py --checkpoint RUN/checkpoint.pkl --out-folder DIR

Input: RUN/checkpoint.pkl as run_train.py --ckpt-every writes it: {"state": {"iteration", "policy",
"prio_policy" (M1 only), ...}, ...}; "policy" / "prio_policy" are the state dicts of the port's Actor, whose
only parameters are its MLP: net.{0,2,4}.{weight,bias}.
Output: DIR/final_policy.pth (and DIR/final_priority_policy.pth for a run with a priority actor), the state
dicts in the reference's key layout (module.0.module.0.agent_networks.0.<i>.weight|bias, as the port's
ref_state_dict() writes them), and DIR/export.json with the run's iteration; each written through a
temporary file and os.replace. The decision actor holds the policy of the checkpoint's iteration: the last
multiple of --ckpt-every that the run reached, not the best one by reward.

Bad input (no such file, not a pickle, not a run_train.py checkpoint, unknown actor keys) is one line on
stderr naming the file, exit code 2.
"""
import argparse
import json
import os
import pickle
import sys
import tempfile

PROG = "export_reftrain_policy"
REF_PREFIX = "module.0.module.0.agent_networks.0."
ACTOR_KEYS = {f"net.{i}.{p}" for i in (0, 2, 4) for p in ("weight", "bias")}


class BadInput(Exception):
    """One line for stderr: what is wrong and with which file."""


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise BadInput(message + " (see --help)")


def reference_layout(state_dict, what, path):
    if not isinstance(state_dict, dict) or set(state_dict) != ACTOR_KEYS:
        keys = sorted(state_dict) if isinstance(state_dict, dict) else type(state_dict).__name__
        raise BadInput(f"'{path}': {what} is not the port's actor (keys {keys})")
    return {REF_PREFIX + k[len("net."):]: v for k, v in state_dict.items()}


def save_atomically(obj, path, saver):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="tmp-export-", suffix=".part", dir=folder)  # torch.save: no leading dot
    os.close(fd)
    try:
        saver(obj, tmp)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def write_json(obj, path):
    with open(path, "w") as f:
        f.write(json.dumps(obj, indent=1) + "\n")


def main(argv):
    p = Parser(prog=PROG, description="Write a reftrain checkpoint's actors as a SigmaRL checkpoint folder.")
    p.add_argument("--checkpoint", required=True, help="RUN/checkpoint.pkl of ../shared/reftrain/run_train.py")
    p.add_argument("--out-folder", required=True, help="folder for final_policy.pth (made if missing)")
    args = p.parse_args(argv)
    path = args.checkpoint
    reftrain = os.environ.get("REFTRAIN")
    if reftrain:  # the port's own modules (run_train.py beside env.sh, run_eval.py in ../refeval), as it imports them
        sys.path[:0] = [reftrain, os.path.join(reftrain, "..", "refeval")]
    try:
        with open(path, "rb") as f:
            blob = pickle.load(f)
    except OSError as e:
        raise BadInput(f"'{path}': {e.strerror}")
    except ModuleNotFoundError as e:
        raise BadInput(f"'{path}': needs module '{e.name}' (source ../shared/reftrain/env.sh first)")
    except Exception as e:  # pickle raises many kinds for a file that is not one
        raise BadInput(f"'{path}': not a pickle ({type(e).__name__}: {e})")
    state = blob.get("state") if isinstance(blob, dict) else None
    if not isinstance(state, dict) or "policy" not in state or "iteration" not in state:
        raise BadInput(f"'{path}': not a run_train.py checkpoint (no state.policy / state.iteration)")

    import torch  # after the checks: a bad file is refused without loading torch's import time

    outputs = {"final_policy.pth": reference_layout(state["policy"], "state.policy", path)}
    if "prio_policy" in state:
        outputs["final_priority_policy.pth"] = reference_layout(state["prio_policy"], "state.prio_policy", path)
    try:
        os.makedirs(args.out_folder, exist_ok=True)
        for name, sd in outputs.items():
            save_atomically(sd, os.path.join(args.out_folder, name), torch.save)
        record = {"checkpoint": os.path.abspath(path), "iteration": state["iteration"], "files": sorted(outputs)}
        save_atomically(record, os.path.join(args.out_folder, "export.json"), write_json)
    except OSError as e:
        raise BadInput(f"--out-folder '{args.out_folder}': {e.strerror}")
    print(f"{PROG}: iteration {state['iteration']}: {', '.join(sorted(outputs))} in {args.out_folder}")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except BadInput as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        sys.exit(2)
