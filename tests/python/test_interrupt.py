"""Ctrl-C during a long call of des: KeyboardInterrupt in the main thread, with a product
exploration stopped on the way rather than run to its end (see test_des.py for how
ctest runs this)."""

import os
import signal
import subprocess
import sys

# Nine independent cycles of eight states: 8^9 product states, far more than any run
# of the test finishes. max_states bounds the harm should the interrupt be missed: the
# call then ends in ResourceLimit, not KeyboardInterrupt.
CHILD = """
import des
cycles = [des.Automaton.from_dict({
    "name": f"C{k}", "events": [f"e{k}"], "states": [str(i) for i in range(8)],
    "initial": "0", "marked": ["0"],
    "transitions": [[str(i), f"e{k}", str((i + 1) % 8)] for i in range(8)]})
    for k in range(9)]
print("ready", flush=True)
try:
    des.compose(cycles, max_states=4_000_000)
    print("finished")
except des.ResourceLimit:
    print("not interrupted")
except KeyboardInterrupt:
    print("interrupted")
"""


def test_ctrl_c_stops_a_long_composition():
    child = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, text=True,
                             env=os.environ)
    try:
        assert child.stdout.readline() == "ready\n"
        # The composition starts at once; the signal comes while it explores.
        try:
            child.wait(timeout=0.3)
        except subprocess.TimeoutExpired:
            pass
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=120)
    finally:
        child.kill()
    assert out == "interrupted\n"
    assert child.returncode == 0
