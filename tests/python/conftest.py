# Shared fixtures of the Python module's tests. CTest sets PYTHONPATH (build/python), XPMARL_SOURCE_DIR and
# XPMARL_BINARY_DIR (tests/CMakeLists.txt).
import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(os.environ["XPMARL_SOURCE_DIR"])


@pytest.fixture(scope="session")
def binary_dir():
    return pathlib.Path(os.environ["XPMARL_BINARY_DIR"])


@pytest.fixture(scope="session")
def xs():
    import xpmarl_sumo
    return xpmarl_sumo


@pytest.fixture
def make_env(xs):
    """xs.parallel_env, closed at the end of the test even when it fails (libsumo runs one SUMO per process)."""
    made = []

    def make(**kwargs):
        env = xs.parallel_env(**kwargs)
        made.append(env)
        return env

    yield make
    for env in made:
        env.close()
