#!/usr/bin/env python3
# Assembles the fuzz corpora (docs/fuzzing.md): per harness, the committed seeds and past
# findings of tests/fuzz, plus the models, problems (components inlined, as the harness
# has no files beside the problem) and scenarios of specs/, and the TCT and UMDES files
# of tests/data. Linear in their total size.
import json
import pathlib
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
HARNESSES = [
    "automaton_json", "gen_format", "tct_ads", "umdes_fsm", "synthesis_problem", "scenario"]
# The folders of tests/data whose files feed a harness.
DATA = {"tct": "tct_ads", "umdes": "umdes_fsm"}


def inlined(problem_path):
    problem = json.loads(problem_path.read_text())
    for key in ("plant", "spec"):
        components = []
        for component in problem.get(key, []):
            if isinstance(component, str) and component.endswith(".json"):
                component = json.loads((problem_path.parent / component).read_text())
            components.append(component)
        if key in problem:
            problem[key] = components
    return json.dumps(problem, indent=1)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: fuzz_seeds.py OUTPUT_DIR")
    out = pathlib.Path(sys.argv[1])
    for harness in HARNESSES:
        (out / harness).mkdir(parents=True, exist_ok=True)
        for folder in ("seeds", "regressions"):
            source = ROOT / "tests" / "fuzz" / folder / harness
            if source.is_dir():
                for f in sorted(source.iterdir()):
                    shutil.copyfile(f, out / harness / f"{folder}-{f.name}")
    for f in sorted((ROOT / "specs" / "des").glob("*/*.json")):
        stem = f"specs-{f.parent.name}-{f.name}"
        if "plant" in json.loads(f.read_text()):
            (out / "synthesis_problem" / stem).write_text(inlined(f))
        else:
            shutil.copyfile(f, out / "automaton_json" / stem)
    for f in sorted((ROOT / "specs" / "uav").glob("*.json")):
        shutil.copyfile(f, out / "scenario" / f"specs-{f.name}")
    for folder, harness in DATA.items():
        for f in sorted((ROOT / "tests" / "data" / folder).iterdir()):
            shutil.copyfile(f, out / harness / f"data-{f.name}")


if __name__ == "__main__":
    main()
