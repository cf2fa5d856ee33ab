# Sourced by the bench_*.sh scripts: builds the des command and the family generator in
# Release (BUILD_DIR, default build), sets $des, $generate and $repeat (REPEAT, default 3),
# makes a scratch folder $work under TMPDIR that is removed on exit, and defines field
# and fastest.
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

# Runs "$@" REPEAT times under /usr/bin/time -v and keeps the fastest run: sets best_out
# (its standard output), best_wall (seconds) and best_rss (KiB). Fails as the command does.
fastest() {
  best_wall="" best_out="" best_rss=""
  local out wall rss
  for _ in $(seq "$repeat"); do
    out=$(/usr/bin/time -v -o "$work/time.txt" "$@") || return
    wall=$(sed -n 's/.*Elapsed (wall clock) time.*: //p' "$work/time.txt" |
           awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s }')
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
    if [ -z "$best_wall" ] || awk -v a="$wall" -v b="$best_wall" 'BEGIN { exit !(a < b) }'; then
      best_wall=$wall best_out=$out best_rss=$rss
    fi
  done
}
