# Sourced by the bench_*.sh scripts: builds the des command and the family generator in
# Release (BUILD_DIR, default build), sets $des, $generate and $repeat (REPEAT, default 3),
# makes a scratch folder $work under TMPDIR that is removed on exit, and defines field.
build=${BUILD_DIR:-build}
repeat=${REPEAT:-3}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target des_cli des_bench_generate >/dev/null
des=$build/bin/des
generate=$build/bin/des_bench_generate
work=$(mktemp -d "${TMPDIR:-/tmp}/des-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

# One field (number or lower-case string) of the flat JSON line a `--stats` run prints.
field() { sed -n "s/.*\"$1\":\(\"[a-z]*\"\|[-0-9.e+]*\).*/\1/p" <<<"$2" | tr -d '"'; }
