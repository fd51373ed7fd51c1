"""The command-line contract of the project's Python tools: bad input is one line on stderr, "<prefix>: <message>",
and exit code 2, also for a bad command-line argument (argparse's own usage block would be several lines); an
output file is written whole or not at all. tests/tool_bad_input_test.cpp checks every tool against it."""
import argparse
import json
import os
import sys


def failer(prefix):
    """fail(message): print "<prefix>: <message>" to stderr and exit 2."""

    def fail(message):
        print(f"{prefix}: {message}", file=sys.stderr)
        sys.exit(2)

    return fail


def one_line_parser(fail, hint=" (see --help)"):
    """An ArgumentParser class whose argument errors go through fail(), with `hint` appended."""

    class OneLineParser(argparse.ArgumentParser):
        def error(self, message):
            fail(message + hint)

    return OneLineParser


def write_json_atomically(path, data, fail, what="--json"):
    """json.dump(data) to path through path.tmp and a rename; fail("<what> '<path>': ...") when it cannot."""
    try:
        with open(path + ".tmp", "w") as f:
            json.dump(data, f, indent=1)
        os.replace(path + ".tmp", path)
    except OSError as e:
        fail(f"{what} '{path}': cannot write it ({e.strerror})")
