"""Shared by the tests: the command line tool (for tests that compare the module with it) and a scratch directory."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs `roughcool ARGS... --json` and returns the parsed object; skips when the tool was not built."""
    exe = os.environ.get("ROUGHCOOL_EXE", "")
    if not exe or not os.path.exists(exe):
        pytest.skip("ROUGHCOOL_EXE not set: the command line tool is not built")

    def run(*args):
        out = subprocess.run([exe, *map(str, args)], check=True, capture_output=True, text=True).stdout
        return json.loads(out)

    def error(*args):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert p.returncode == 2, p
        return p.stderr.strip()

    run.error = error
    return run
