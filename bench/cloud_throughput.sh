#!/usr/bin/env bash
# End-to-end throughput of `rigidbatch transform-cloud` on large synthetic clouds: .npy (N, 3)
# float32 and float64, and binary PLY with float x y z plus an RGB colour (15-byte records,
# through the gather path) or float x y z only (the in-place kernel path).
#   bench/cloud_throughput.sh BINARY [POINTS=10000000] [DIR=a fresh temporary directory]
# Each file is transformed twice and the second run reported, so both read from the page cache.
set -euo pipefail
bin=$1 n=${2:-10000000}
dir=${3:-$(mktemp -d)}
py=/usr/bin/python3  # Debian's, which has numpy
"$py" - "$dir" "$n" <<'PY'
import numpy as np, sys
d, n = sys.argv[1], int(sys.argv[2])
p = np.random.default_rng(1).normal(0, 10, (n, 3))
np.save(f"{d}/f32.npy", p.astype(np.float32))
np.save(f"{d}/f64.npy", p)
def ply(name, rec, props):
    v = np.zeros(n, rec)
    for k, c in enumerate("xyz"): v[c] = p[:, k]
    head = f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\n" + "".join(
        f"property {t} {c}\n" for c, t in props) + "end_header\n"
    with open(f"{d}/{name}", "wb") as f:
        f.write(head.encode()); f.write(v.tobytes())
ply("xyz.ply", np.dtype([(c, "<f4") for c in "xyz"]), [(c, "float") for c in "xyz"])
ply("rgb.ply", np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("red", "u1"), ("green", "u1"), ("blue", "u1")]),
    [("x", "float"), ("y", "float"), ("z", "float"), ("red", "uchar"), ("green", "uchar"), ("blue", "uchar")])
PY
pose="0.5 -1 2 0.1 0.2 0.3 0.927361849549570"
for f in f32.npy f64.npy xyz.ply rgb.ply; do
  "$bin" transform-cloud "$dir/$f" "$dir/out_$f" --pose "$pose"
  "$bin" transform-cloud "$dir/$f" "$dir/out_$f" --pose "$pose" --timing
done
[ -n "${3:-}" ] || rm -rf "$dir"
