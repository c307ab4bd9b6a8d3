#!/usr/bin/env bash
# bench/compare.py on two small Google Benchmark JSON files: an unchanged row passes, a row 30%
# slower is flagged (exit 1), and --normalise cancels a machine that is uniformly slower.
set -euo pipefail
compare=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() { printf '{"name": "%s", "run_type": "iteration", "real_time": %s, "time_unit": "ns"}' "$1" "$2"; }
run() {  # triad_ns kernel_ns
  printf '{"benchmarks": [%s, %s]}\n' "$(row triad/stream/-/f32/1024 "$1")" \
    "$(row so3_exp/rigidbatch/avx2/f32/1024 "$2")"
}
run 100 1000 > "$tmp/base.json"
run 100 1000 > "$tmp/same.json"
run 100 1300 > "$tmp/slower.json"
run 200 2000 > "$tmp/slow_machine.json"

/usr/bin/python3 "$compare" "$tmp/base.json" "$tmp/same.json" > "$tmp/out1" || { cat "$tmp/out1"; echo "FAIL: unchanged run flagged"; exit 1; }
if /usr/bin/python3 "$compare" "$tmp/base.json" "$tmp/slower.json" > "$tmp/out2"; then
  cat "$tmp/out2"; echo "FAIL: 30% slower row not flagged"; exit 1
fi
grep -q "REGRESSION" "$tmp/out2" || { cat "$tmp/out2"; echo "FAIL: no REGRESSION marker"; exit 1; }
/usr/bin/python3 "$compare" "$tmp/base.json" "$tmp/slow_machine.json" --normalise > "$tmp/out3" ||
  { cat "$tmp/out3"; echo "FAIL: --normalise did not cancel a uniformly slower machine"; exit 1; }
echo "compare.py: unchanged passes, regression flagged, normalisation works"
