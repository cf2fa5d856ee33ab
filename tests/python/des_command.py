"""The des command as the tests run it: DES_BINARY names it, DES_SOURCE_DIR the source tree."""

import os
import pathlib
import subprocess

DES_BINARY = os.environ["DES_BINARY"]
SOURCE_DIR = pathlib.Path(os.environ["DES_SOURCE_DIR"])


def run_des(*args, expect=0):
    """The des command's standard output; its exit code must be `expect`."""
    done = subprocess.run([DES_BINARY, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == expect, done.stderr
    return done.stdout
