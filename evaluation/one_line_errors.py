"""The bad-input contract of the project's Python tools: one line on stderr, "<prefix>: <message>", and exit
code 2, also for a bad command-line argument (argparse's own usage block would be several lines).
tests/tool_bad_input_test.cpp checks every tool against it."""
import argparse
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
