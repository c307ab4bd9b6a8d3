#!/usr/bin/env bash
# Runs the real rigidbatch binary: exit codes, stdout, stderr and the files it writes.
#   cli_test.sh BINARY DATA_DIR CASE      CASE: usage | convert | transform | velocity | bad_input | cloud | real_data
set -uo pipefail
bin=$1 data=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect CODE CMD...: runs CMD, stdout in $work/out, stderr in $work/err, checks the exit code.
expect() {
  local want=$1; shift
  "$@" > "$work/out" 2> "$work/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "exit $got (want $want): $* -- stderr: $(head -c 400 "$work/err")"
}
contains() { grep -qF -- "$2" "$1" || fail "$1 lacks '$2': $(head -c 400 "$1")"; }
# close A B TOL: the numbers of two files agree to TOL (absolute), comments skipped.
close() {
  python3 - "$1" "$2" "$3" <<'PY' || fail "$1 and $2 differ by more than $3"
import sys
def nums(p):
    out = []
    for line in open(p):
        line = line.split('#')[0].replace(',', ' ')
        out += [float(x) for x in line.split()]
    return out
a, b, tol = nums(sys.argv[1]), nums(sys.argv[2]), float(sys.argv[3])
sys.exit(0 if len(a) == len(b) and all(abs(x - y) <= tol for x, y in zip(a, b)) else 1)
PY
}

small="$work/small.txt"
cat > "$small" <<'TXT'
# t tx ty tz qx qy qz qw
1.0 0 0 0 0 0 0 1
1.5 0.5 0.25 -1 0.0998334166 0 0 0.995004165
2.0 1 0.5 -2 0.1986693308 0 0 0.9800665778
2.5 1.5 0.75 -3 0.2955202067 0 0 0.9553364891
TXT

case $case in
usage)
  expect 0 "$bin" --help
  for c in convert transform transform-cloud relative resample velocity ape rpe info demo; do contains "$work/out" "$c"; done
  expect 0 "$bin" ape --help
  contains "$work/out" "--align"
  expect 2 "$bin"
  expect 2 "$bin" frobnicate
  expect 2 "$bin" ape "$small"
  contains "$work/err" "estimate is required"
  expect 2 "$bin" ape "$small" "$small" --align affine
  expect 2 "$bin" rpe "$small" "$small" --delta 0
  expect 2 "$bin" transform "$small" "$work/o.txt"
  contains "$work/err" "give --left, --right or --invert"
  expect 2 "$bin" transform "$small" "$work/o.txt" --left "1 2 3"
  contains "$work/err" "--left: expected 7 numbers"
  expect 2 "$bin" --arch nosuchisa info "$small"
  [ ! -e "$work/o.txt" ] || fail "a usage error wrote a file"
  ;;
convert)
  # TUM -> .npy -> TUM gives the same text; TUM -> KITTI -> TUM the same poses to rounding.
  expect 0 "$bin" convert "$small" "$work/a.npy"
  expect 0 "$bin" convert "$work/a.npy" "$work/b.txt"
  expect 0 "$bin" convert "$work/b.txt" "$work/c.txt"
  cmp -s "$work/b.txt" "$work/c.txt" || fail "TUM -> TUM is not the same text"
  close "$small" "$work/b.txt" 0
  expect 0 "$bin" convert "$small" "$work/a.kitti" --out-times "$work/times.txt"
  [ "$(grep -c . "$work/a.kitti")" -eq 4 ] || fail "KITTI file has not 4 lines"
  expect 0 "$bin" convert "$work/a.kitti" "$work/d.txt" --in-times "$work/times.txt"
  close "$small" "$work/d.txt" 1e-9
  expect 0 "$bin" convert "$small" "$work/e.csv"
  contains "$work/e.csv" "#timestamp [ns]"
  contains "$work/e.csv" "1500000000,0.5,0.25,-1,"
  for rot in quat_xyzw rotvec matrix euler_xyz euler_zyx; do
    expect 0 "$bin" convert "$small" "$work/r_$rot.csv" --out-format csv --out-rotation $rot
    expect 0 "$bin" convert "$work/r_$rot.csv" "$work/r_$rot.txt" --in-format csv --in-rotation $rot
    close "$small" "$work/r_$rot.txt" 1e-9
  done
  contains "$work/r_rotvec.csv" "#t,tx,ty,tz,rx,ry,rz"
  contains "$work/r_rotvec.csv" "1.5,0.5,0.25,-1,0.199999999"  # 0.2 rad about x, to the input's 10 digits
  expect 0 "$bin" info "$work/e.csv"
  contains "$work/out" "format      euroc"
  contains "$work/out" "poses       4"
  ;;
transform)
  # Inverting twice, and left-multiplying by A then by A^-1, give the poses back.
  expect 0 "$bin" transform "$small" "$work/i.txt" --invert
  expect 0 "$bin" transform "$work/i.txt" "$work/ii.txt" --invert
  close "$small" "$work/ii.txt" 1e-9
  expect 0 "$bin" transform "$small" "$work/l.txt" --left "1 2 3 0 0 0.6 0.8"
  expect 0 "$bin" transform "$work/l.txt" "$work/ll.txt" --left "-2.2 0.4 -3 0 0 -0.6 0.8"  # A^-1 = (R^T, -R^T t)
  close "$small" "$work/ll.txt" 1e-9
  # A pure translation on the right moves each pose along its own axes: pose 1 is the identity.
  expect 0 "$bin" transform "$small" "$work/r.txt" --right "0 0 1 0 0 0 1"
  head -2 "$work/r.txt" | tail -1 | grep -q "^1 0 0 1 0 0 0 1$" || fail "right translation: $(head -2 "$work/r.txt")"
  # Resampling at the input's own stamps gives its poses back; at 1.25 the rotation is half of
  # the turn about x between the poses at 1.0 and 1.5 (0.2 rad); 9 is outside the span.
  printf '1.0\n1.25\n1.5\n2.0\n9\n' > "$work/stamps.txt"
  expect 0 "$bin" resample "$small" "$work/res.txt" --times "$work/stamps.txt"
  contains "$work/err" "1 of 5 stamps were outside the input's time span"
  python3 - "$small" "$work/res.txt" <<'PY' || fail "resample: $(cat "$work/res.txt")"
import math, sys
src = [list(map(float, l.split())) for l in open(sys.argv[1]) if not l.startswith('#')]
out = [list(map(float, l.split())) for l in open(sys.argv[2]) if not l.startswith('#')]
assert len(out) == 4
for a, b in zip(src[:3], [out[0], out[2], out[3]]):
    assert all(abs(x - y) < 1e-9 for x, y in zip(a, b)), (a, b)
mid = out[1]
assert mid[0] == 1.25 and abs(mid[4] - math.sin(0.05)) < 1e-9 and abs(mid[7] - math.cos(0.05)) < 1e-9, mid
PY
  # TUM input is interpolated as t + q (tq_interpolate), .npy as 12-plane poses (se3_interpolate):
  # on a stream turning 0.45 to 2.9 rad per interval about changing axes, with quaternions of
  # either sign and not quite unit, both routes write the same poses.
  python3 - > "$work/spin.txt" <<'PY'
import math
for i in range(7):
    ang, ax = 0.9 * i * i / 2, (math.sin(i), math.cos(2 * i), 0.5)
    n = math.sqrt(sum(a * a for a in ax))
    q = [math.sin(ang / 2) * a / n for a in ax] + [math.cos(ang / 2)]
    s = (-1 if i % 3 == 1 else 1) * (1 + 3e-7)
    print(0.5 * i, 2 * math.cos(i), i * 0.7, -1.5 * i, *(s * c for c in q))
PY
  expect 0 "$bin" convert "$work/spin.txt" "$work/spin.npy"
  expect 0 "$bin" resample "$work/spin.txt" "$work/spin_tq.txt" --rate 7
  expect 0 "$bin" resample "$work/spin.npy" "$work/spin_se3.txt" --rate 7
  [ "$(grep -vc '^#' "$work/spin_tq.txt")" -eq 22 ] || fail "resample --rate 7 over 3 s: not 22 poses"
  close "$work/spin_tq.txt" "$work/spin_se3.txt" 1e-9
  # relative likewise: tq_relative for TUM, se3_relative for .npy, the same deltas.
  expect 0 "$bin" relative "$work/spin.txt" "$work/rel_tq.txt" --delta 2
  expect 0 "$bin" relative "$work/spin.npy" "$work/rel_se3.txt" --delta 2
  [ "$(grep -vc '^#' "$work/rel_tq.txt")" -eq 5 ] || fail "relative --delta 2 of 7 poses: not 5 deltas"
  close "$work/rel_tq.txt" "$work/rel_se3.txt" 1e-9
  expect 0 "$bin" resample "$small" "$work/res2.txt" --rate 4
  [ "$(grep -vc '^#' "$work/res2.txt")" -eq 7 ] || fail "resample --rate 4 over 1.5 s: not 7 poses"
  expect 2 "$bin" resample "$small" "$work/res3.txt"
  expect 0 "$bin" relative "$small" "$work/rel.txt"
  [ "$(grep -vc '^#' "$work/rel.txt")" -eq 3 ] || fail "relative: not 3 deltas"
  ;;
velocity)
  # 2 m/s along x with a yaw rate of 0.5 rad/s: body twist (2, 0, 0, 0, 0, 0.5) on every interval.
  python3 - > "$work/v.txt" <<'PY'
import math
for i in range(6):
    t = 0.1 * i
    print(t, 2 * t, 0, 0, 0, 0, math.sin(0.25 * t), math.cos(0.25 * t))
PY
  expect 0 "$bin" velocity "$work/v.txt" "$work/tw.txt"
  python3 - "$work/tw.txt" <<'PY' || fail "velocity: $(cat "$work/tw.txt")"
import sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if not l.startswith('#')]
assert len(rows) == 5
for r in rows:
    # the body sees the world move along x rotated by the yaw: over one step the chord of the arc
    v = r[1:4]; w = r[4:7]
    assert abs(w[2] - 0.5) < 1e-9 and abs(w[0]) < 1e-12 and abs(w[1]) < 1e-12, r
    assert abs((v[0] ** 2 + v[1] ** 2) ** 0.5 - 2) < 1e-2, r
PY
  # Stamps that do not increase: an error with the line, and no output file.
  printf '1 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n' > "$work/dup.txt"
  expect 1 "$bin" velocity "$work/dup.txt" "$work/tw2.txt"
  contains "$work/err" "dup.txt:2: field 1 (t): timestamps must increase"
  [ ! -e "$work/tw2.txt" ] || fail "velocity wrote a file for bad input"
  ;;
bad_input)
  cp "$small" "$work/bad.txt"
  echo "3.0 2 1 nan 0 0 0 1" >> "$work/bad.txt"
  echo "old" > "$work/out.txt"
  expect 1 "$bin" convert "$work/bad.txt" "$work/out.txt"
  contains "$work/err" "bad.txt:6: field 4 (tz): expected a finite number, found 'nan'"
  [ "$(cat "$work/out.txt")" = old ] || fail "a failed convert changed the existing output"
  expect 1 "$bin" convert "$work/bad.txt" "$work/new.txt"
  [ ! -e "$work/new.txt" ] || fail "a failed convert left a file"
  ls "$work" | grep -q tmp && fail "a temporary file was left: $(ls "$work")"
  printf '1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0\n' > "$work/short.txt"
  expect 1 "$bin" info "$work/short.txt"
  contains "$work/err" "short.txt:2: expected 8 fields"
  printf '1 0 0 0 0 0 0 0\n' > "$work/zero.txt"
  expect 1 "$bin" ape "$small" "$work/zero.txt"
  contains "$work/err" "zero.txt:1: fields 5-8 (qx qy qz qw): the quaternion is zero"
  expect 1 "$bin" info "$work/missing.txt"
  contains "$work/err" "cannot open for reading"
  expect 1 "$bin" convert "$small" "$work/no/such/dir/out.txt"
  printf '100 0 0 0 0 0 0 1\n' > "$work/far.txt"
  expect 1 "$bin" ape "$small" "$work/far.txt"
  contains "$work/err" "no pair of stamps"
  ;;
cloud)
  # Point clouds (transform-cloud): files made with numpy, results checked against numpy's R p + t.
  py=/usr/bin/python3  # Debian's, which has numpy
  "$py" - "$work" <<'PY'
import numpy as np, sys
w = sys.argv[1]
rng = np.random.default_rng(5)
p = rng.normal(0, 10, (2500, 4))
np.save(f"{w}/d3.npy", p[:, :3])
np.save(f"{w}/f3.npy", p[:, :3].astype(np.float32))
np.save(f"{w}/d4.npy", p)
np.save(f"{w}/f4.npy", p.astype(np.float32))
# PLY: float x y z with a colour and an intensity after them (records of 19 bytes), then faces.
rec = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("red", "u1"), ("green", "u1"), ("blue", "u1"),
                ("intensity", "<f4")])
v = np.zeros(2500, rec)
for k, c in enumerate("xyz"): v[c] = p[:, k]
v["red"] = np.arange(2500) % 256; v["intensity"] = p[:, 3]
head = ("ply\nformat binary_little_endian 1.0\ncomment test cloud\nelement vertex 2500\nproperty float x\n"
        "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "property float intensity\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n")
open(f"{w}/c.ply", "wb").write(head.encode() + v.tobytes() + bytes([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]))
with open(f"{w}/c.xyz", "w") as f:
    f.write("# x y z r g b\n")
    for i, r in enumerate(p):
        f.write(f"{r[0]!r}\t{r[1]!r}  {r[2]!r} {i % 7} 0 1\n")
PY
  # Round trips: the identity gives every binary file back byte for byte; xyz the same numbers
  # (written with single blanks between x y z), and byte for byte from then on.
  for f in d3.npy f3.npy d4.npy f4.npy c.ply; do
    expect 0 "$bin" transform-cloud "$work/$f" "$work/id_$f" --pose "0 0 0 0 0 0 1"
    cmp -s "$work/$f" "$work/id_$f" || fail "the identity changed $f"
  done
  expect 0 "$bin" transform-cloud "$work/c.xyz" "$work/id_c.xyz" --pose "0 0 0 0 0 0 1"
  close "$work/c.xyz" "$work/id_c.xyz" 0
  expect 0 "$bin" transform-cloud "$work/id_c.xyz" "$work/id2_c.xyz" --pose "0 0 0 0 0 0 1"
  cmp -s "$work/id_c.xyz" "$work/id2_c.xyz" || fail "the identity changed a written .xyz"
  contains "$work/id_c.xyz" "# x y z r g b"
  # A pose, then its inverse: the points back to rounding; R p + t as numpy computes it.
  pose="1 -2 0.5 0.1 0.2 0.3 0.927361849549570"  # a unit quaternion (x y z w)
  for f in d3.npy f3.npy d4.npy f4.npy c.ply c.xyz; do
    expect 0 "$bin" transform-cloud "$work/$f" "$work/g_$f" --pose "$pose"
    expect 0 "$bin" transform-cloud "$work/g_$f" "$work/gi_$f" --pose "$pose" --invert
  done
  "$py" - "$work" <<'PY' || fail "transform-cloud does not give R p + t"
import numpy as np, sys
w = sys.argv[1]
x, y, z, qw = 0.1, 0.2, 0.3, 0.927361849549570
R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - qw * z), 2 * (x * z + qw * y)],
              [2 * (x * y + qw * z), 1 - 2 * (x * x + z * z), 2 * (y * z - qw * x)],
              [2 * (x * z - qw * y), 2 * (y * z + qw * x), 1 - 2 * (x * x + y * y)]])
t = np.array([1, -2, 0.5])
def ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    rec = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "u1", 3), ("intensity", "<f4")])
    return data[:end], np.frombuffer(data[end:end + 2500 * 19], rec), data[end + 2500 * 19:]
def xyz(path):
    rows = [l.split() for l in open(path) if not l.startswith("#")]
    return np.array([[float(v) for v in r[:3]] for r in rows]), [r[3:] for r in rows]
for f, tol in [("d3.npy", 1e-13), ("f3.npy", 1e-5), ("d4.npy", 1e-13), ("f4.npy", 1e-5)]:
    p, g, gi = (np.load(f"{w}/{n}") for n in (f, "g_" + f, "gi_" + f))
    assert g.dtype == p.dtype and g.shape == p.shape, f
    want = p[:, :3].astype(np.float64) @ R.T + t
    assert np.allclose(g[:, :3], want, rtol=tol, atol=tol * 30), (f, np.abs(g[:, :3] - want).max())
    assert np.allclose(gi, p, rtol=tol, atol=tol * 30), f
    if p.shape[1] == 4: assert (g[:, 3] == p[:, 3]).all(), f
h0, v0, f0 = ply(f"{w}/c.ply"); h1, v1, f1 = ply(f"{w}/g_c.ply")
assert h0 == h1 and f0 == f1 and (v0["rgb"] == v1["rgb"]).all() and (v0["intensity"] == v1["intensity"]).all()
p0 = np.stack([v0[c] for c in "xyz"], 1).astype(np.float64)
p1 = np.stack([v1[c] for c in "xyz"], 1)
assert np.allclose(p1, p0 @ R.T + t, rtol=1e-5, atol=3e-4), np.abs(p1 - (p0 @ R.T + t)).max()
(p0, e0), (p1, e1), (p2, _) = xyz(f"{w}/c.xyz"), xyz(f"{w}/g_c.xyz"), xyz(f"{w}/gi_c.xyz")
assert e0 == e1 and np.allclose(p1, p0 @ R.T + t, rtol=1e-13, atol=1e-12) and np.allclose(p2, p0, rtol=1e-13, atol=1e-12)
PY
  # Streaming: 2500 points in chunks of 100 give the same file as in one chunk.
  for f in d4.npy f3.npy c.ply c.xyz; do
    expect 0 "$bin" transform-cloud "$work/$f" "$work/s_$f" --pose "$pose" --chunk-points 100 --timing
    contains "$work/err" "2500 points"
    contains "$work/err" "in 25 chunks"
    cmp -s "$work/g_$f" "$work/s_$f" || fail "chunks of 100 changed $f"
  done
  # The format named, whatever the extensions.
  cp "$work/c.ply" "$work/c.bin"
  expect 0 "$bin" transform-cloud "$work/c.bin" "$work/g_c.dat" --pose "$pose" --format ply
  cmp -s "$work/g_c.ply" "$work/g_c.dat" || fail "--format ply differs from .ply"
  # Bad usage: exit 2 and nothing written.
  expect 2 "$bin" transform-cloud "$work/c.xyz" "$work/u1.xyz"
  contains "$work/err" "--pose is required"
  expect 2 "$bin" transform-cloud "$work/c.xyz" "$work/u2.xyz" --pose "1 2 3"
  contains "$work/err" "--pose: expected 7 numbers (tx ty tz qx qy qz qw) or 12"
  expect 2 "$bin" transform-cloud "$work/c.xyz" "$work/u3.xyz" --pose "0 0 0 0 0 0 0"
  contains "$work/err" "--pose: the quaternion is zero"
  expect 2 "$bin" transform-cloud "$work/c.bin" "$work/u4.ply" --pose "$pose"
  contains "$work/err" "cannot tell the format of $work/c.bin from its extension"
  expect 2 "$bin" transform-cloud "$work/c.ply" "$work/u5.xyz" --pose "$pose"
  contains "$work/err" "transform-cloud writes the format it reads: $work/c.ply is ply, $work/u5.xyz is named as xyz"
  expect 2 "$bin" transform-cloud "$work/c.ply" "$work/u6.ply" --pose "$pose" --format pcd
  expect 2 "$bin" transform-cloud "$work/c.ply" "$work/u7.ply" --pose "$pose" --chunk-points 0
  for u in 1 2 3 5 6 7; do ls "$work"/u$u* > /dev/null 2>&1 && fail "usage error $u wrote a file"; done
  # Bad data: exit 1, the file, line and field named, the old output kept, no temporary left.
  bad() {  # NAME CONTENT MESSAGE
    printf "$2" > "$work/$1"
    echo old > "$work/out_$1"
    expect 1 "$bin" transform-cloud "$work/$1" "$work/out_$1" --pose "$pose" --chunk-points 1
    contains "$work/err" "rigidbatch: error: $work/$1$3"
    [ "$(cat "$work/out_$1")" = old ] || fail "a failed transform-cloud of $1 changed the existing output"
  }
  bad b1.xyz '# c\n1 2 3\n\n4 5\n' ":4: expected 3 fields (x y z), found 2"
  bad b2.xyz '1 2 3\n4 5 nan\n' ":2: field 3 (z): expected a finite number, found 'nan'"
  bad b3.xyz '1 2 3\r\n1 2 3\r\n1 2e 3\r\n' ":3: field 2 (y): expected a number, found '2e'"
  bad b4.xyz '1e400 2 3\n' ":1: field 1 (x): the number '1e400' is out of range"
  bad b5.ply 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n' \
      ": PLY header line 2: format ascii 1.0 is not supported"
  bad b6.ply 'ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n' \
      ": PLY header line 3: the vertex element has no property 'z'"
  head -c 2000 "$work/c.ply" > "$work/b7.ply"; echo old > "$work/out_b7.ply"
  expect 1 "$bin" transform-cloud "$work/b7.ply" "$work/out_b7.ply" --pose "$pose" --chunk-points 10
  contains "$work/err" "b7.ply: truncated: the header declares 2500 points of 19 bytes, the data ends after 90 of them"
  [ "$(cat "$work/out_b7.ply")" = old ] || fail "a truncated PLY changed the existing output"
  head -c 1000 "$work/f3.npy" > "$work/b8.npy"
  expect 1 "$bin" transform-cloud "$work/b8.npy" "$work/out_b8.npy" --pose "$pose"
  contains "$work/err" "b8.npy: truncated: the header declares 2500 points of 12 bytes, the data ends after 72 of them"
  [ ! -e "$work/out_b8.npy" ] || fail "a failed transform-cloud left a file"
  "$py" -c "import numpy as np; np.save('$work/b9.npy', np.zeros((4, 2)))"
  expect 1 "$bin" transform-cloud "$work/b9.npy" "$work/out_b9.npy" --pose "$pose"
  contains "$work/err" "b9.npy: .npy header: expected shape (N, 3) (x y z) or (N, 4) (x y z and one more), found (4, 2)"
  expect 1 "$bin" transform-cloud "$work/missing.xyz" "$work/out_m.xyz" --pose "$pose"
  contains "$work/err" "missing.xyz: cannot open for reading"
  ls "$work" | grep -q tmp && fail "a temporary file was left: $(ls "$work" | grep tmp)"
  ;;
real_data)
  ref="$data/fr2_desk_groundtruth.txt" est="$data/fr2_desk_ORB.txt"
  if [ ! -e "$ref" ]; then echo "skipped: no trajectory data in $data"; exit 0; fi
  # evo's values (issue 11) to 1e-8 relative, through --json.
  check() {  # KEY WANT
    python3 -c "import json,sys; d=json.load(open('$work/out')); w=float('$2'); sys.exit(0 if abs(d['$1']-w) <= 1e-8*w else 1)" \
      || fail "$1 of '$(cat "$work/out")' is not $2"
  }
  expect 0 "$bin" ape "$ref" "$est" --align se3 --json
  check pairs 2174; check rmse 0.00811897756; check mean 0.00749177687; check max 0.0242995937
  expect 0 "$bin" ape "$ref" "$est" --json
  check rmse 3.17399354
  expect 0 "$bin" ape "$ref" "$est" --align sim3 --json
  check rmse 0.00612316303
  expect 0 "$bin" rpe "$ref" "$est" --delta 1 --json
  check rmse 0.00349032137
  expect 0 "$bin" rpe "$ref" "$est" --relation angle_deg --json
  check rmse 0.280519226
  contains "$work/err" "quaternions were not of unit norm and were normalised"
  ref="$data/freiburg1_xyz-groundtruth.txt" est="$data/freiburg1_xyz-rgbdslam.txt"
  expect 0 "$bin" ape "$ref" "$est" --align se3 --json
  check pairs 785; check rmse 0.0134700888; check mean 0.0120244987; check max 0.0347595459
  expect 0 "$bin" rpe "$ref" "$est" --json --max-diff 0.01
  check rmse 0.00576437085
  expect 0 "$bin" rpe "$ref" "$est" -r angle_deg --json
  check rmse 0.353613161
  ;;
*) echo "unknown case $case"; exit 2 ;;
esac
[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "ok: $case"
