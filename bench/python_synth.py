"""The Python module's overhead on synthesis (docs/benchmarks.md): des.synth against the
synthesis time des synth --stats reports (synthesis_ms), on the same problem, runs of
the two alternating so that the machine's drift falls on both alike.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_synth.py PROBLEM_DIR DES [REPEAT]
where PROBLEM_DIR holds a problem.json (des_bench_generate writes one) and DES is the
des command. Prints the fastest of REPEAT runs (default 5) of each, in ms, and their
ratio; exits 1 when the two supervisors differ in size.
"""

import json
import pathlib
import subprocess
import sys
import tempfile
import time

import des


def main():
    problem_dir, command = pathlib.Path(sys.argv[1]), sys.argv[2]
    repeat = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    problem = json.loads((problem_dir / "problem.json").read_text())
    plants = [des.read(problem_dir / p) for p in problem["plant"]]
    specs = [des.read(problem_dir / p) for p in problem["spec"]]
    python_ms, command_ms = [], []
    with tempfile.TemporaryDirectory() as scratch:
        for _ in range(repeat):
            start = time.perf_counter()
            supervisor, _ = des.synth(plants, specs)
            python_ms.append((time.perf_counter() - start) * 1000)
            size = (supervisor.num_states, supervisor.num_transitions)
            del supervisor  # its memory is back before the command runs
            done = subprocess.run([command, "synth", problem_dir / "problem.json", "-o",
                                   pathlib.Path(scratch) / "sup.json", "--stats"],
                                  check=True, capture_output=True, text=True)
            stats = json.loads(done.stdout)
            command_ms.append(stats["synthesis_ms"])
            if size != (stats["states"], stats["transitions"]):
                print(f"error: des.synth gave {size}, des synth "
                      f"{(stats['states'], stats['transitions'])}", file=sys.stderr)
                sys.exit(1)
    print(f"des.synth {min(python_ms):.0f} ms, des synth synthesis_ms "
          f"{min(command_ms):.0f} ms (fastest of {repeat}), ratio "
          f"{min(python_ms) / min(command_ms):.2f}")


if __name__ == "__main__":
    main()
