"""rigidbatch.trajectory: files to arrays and back in every format, errors with the library's
message, and APE/RPE against evo's values on the real TUM RGB-D trajectories."""

import os
import threading
from pathlib import Path

import numpy as np
import pytest

import rigidbatch as rb
from rigidbatch import trajectory as rt

from conftest import random_quats

SOURCE = Path(os.environ.get("RIGIDBATCH_SOURCE_DIR", Path(__file__).parents[2]))
DATA = Path(os.environ.get("RIGIDBATCH_TRAJECTORY_DATA", SOURCE.parent / "shared/data/trajectories"))

STAT_KEYS = {"pairs", "rmse", "mean", "median", "std", "min", "max"}


def stamped(rng, n, dtype, scalar_first=False):
    t = 1305031102.175304 + np.cumsum(rng.uniform(0.01, 0.05, n))
    p = (rng.normal(size=(n, 3)) * 3).astype(dtype)
    q = random_quats(rng, n, np.float64)
    q[q[:, 3] < 0] *= -1  # w >= 0: the sign a pose written as a matrix and read back has
    q = q.astype(dtype)
    if scalar_first:
        q = np.ascontiguousarray(q[:, [3, 0, 1, 2]])
    return t, p, q


def poses_of(t, p, q):
    """(N, 4, 4) from translations and quaternions x y z w, by the package's kernel."""
    return rb.pose_from_translation_quat(p, q)


@pytest.mark.parametrize("scalar_first", [False, True], ids=["xyzw", "wxyz"])
@pytest.mark.parametrize("fmt,name", [("tum", "a.txt"), ("npy", "a.npy"), ("csv", "a.csv"), ("euroc", "a.csv")])
def test_quaternion_formats_round_trip_exactly(tmp_path, rng, dtype, scalar_first, fmt, name):
    t, p, q = stamped(rng, 257, dtype, scalar_first)
    ns = None
    if fmt == "euroc":
        ns = np.int64(1403636579758555392) + np.cumsum(rng.integers(1, 10**8, len(t)))
    path = tmp_path / name
    rt.write(path, rt.Trajectory(t, p, q, timestamps_ns=ns, scalar_first=scalar_first), format=fmt)
    back = rt.read(path, format=fmt, scalar_first=scalar_first, dtype=dtype)
    assert back.format == fmt
    assert back.translations.dtype == dtype and back.quaternions.dtype == dtype
    assert back.poses is None
    np.testing.assert_array_equal(back.translations, p)
    np.testing.assert_array_equal(back.quaternions, q)
    if fmt == "euroc":
        np.testing.assert_array_equal(back.timestamps_ns, ns)
        np.testing.assert_array_equal(back.timestamps, ns.astype(np.float64) / 1e9)  # as the reader divides
    else:
        assert back.timestamps_ns is None
        np.testing.assert_array_equal(back.timestamps, t)


def test_text_values_are_the_printed_digits(tmp_path, dtype):
    # What the file says is what the arrays hold (the dtype's nearest value to the digits), and a
    # file written from them reads back as the same numbers.
    lines = ["# timestamp tx ty tz qx qy qz qw", "1305031102.175304 1.2334 -0.0113 1.6941 0.1 -0.7 0.1 0.7",
             "1305031102.211214  1.2321 -0.0115 1.6951\t0 0.28 -0.96 0", "",
             "1305031102.27521 1e-3 -2.5E+1 0 0.6 0 0 -0.8  # a comment"]
    src = tmp_path / "src.txt"
    src.write_text("\n".join(lines) + "\n")
    a = rt.read(src, dtype=dtype)
    assert a.format == "tum"
    rows = [line.split("#")[0].split() for line in lines[1:] if line.split("#")[0].strip()]
    want = np.array([[float(x) for x in r] for r in rows])
    np.testing.assert_array_equal(a.timestamps, want[:, 0])
    np.testing.assert_array_equal(a.translations, want[:, 1:4].astype(dtype))
    # The quaternions of the file are unit (to rounding), so they are kept as written.
    np.testing.assert_array_equal(a.quaternions, want[:, 4:8].astype(dtype))
    rt.write(tmp_path / "out.txt", a)
    b = rt.read(tmp_path / "out.txt", dtype=dtype)
    np.testing.assert_array_equal(b.translations, a.translations)
    np.testing.assert_array_equal(b.quaternions, a.quaternions)
    np.testing.assert_array_equal(b.timestamps, a.timestamps)


def test_kitti_round_trips_exactly_with_and_without_times(tmp_path, rng, dtype):
    t, p, q = stamped(rng, 100, np.float64)
    g = poses_of(t, p, q).astype(dtype)
    rt.write(tmp_path / "a.kitti", rt.Trajectory(None, poses=g[:, :3, :]))
    back = rt.read(tmp_path / "a.kitti", format="kitti", poses=True, dtype=dtype)
    assert back.format == "kitti" and back.timestamps is None and back.poses.shape == (100, 4, 4)
    np.testing.assert_array_equal(back.poses, g)
    # With a times file the stamps come back too; the file's content is also readable as
    # quaternions (converted from the matrices, so to rounding).
    rt.write(tmp_path / "b.txt", rt.Trajectory(t, poses=g), format="kitti", times=tmp_path / "times.txt")
    back = rt.read(tmp_path / "b.txt", poses=True, times=tmp_path / "times.txt", dtype=dtype)
    assert back.format == "kitti"
    np.testing.assert_array_equal(back.timestamps, t)
    np.testing.assert_array_equal(back.poses, g)
    as_q = rt.read(tmp_path / "b.txt", dtype=dtype)
    tol = 1e-6 if dtype == np.float32 else 1e-14
    np.testing.assert_array_equal(as_q.translations, g[:, :3, 3])
    np.testing.assert_allclose(np.abs(np.sum(as_q.quaternions * q.astype(dtype), axis=1)), 1, atol=tol)


def test_npy_of_poses_and_csv_rotations(tmp_path, rng, dtype):
    t, p, q = stamped(rng, 64, np.float64)
    g = poses_of(t, p, q).astype(dtype)
    # (N, 12) .npy from the matrix form: exact poses, the index as stamps.
    rt.write(tmp_path / "g.npy", rt.Trajectory(t, poses=g))
    back = rt.read(tmp_path / "g.npy", poses=True, dtype=dtype)
    np.testing.assert_array_equal(back.poses, g)
    np.testing.assert_array_equal(np.load(tmp_path / "g.npy")[:, :12], g[:, :3, :].reshape(-1, 12).astype(np.float64))
    # csv with row-major matrices is exact; rotation vectors and Euler angles are a conversion.
    rt.write(tmp_path / "m.csv", rt.Trajectory(t, poses=g), format="csv", csv_rotation="matrix")
    m = rt.read(tmp_path / "m.csv", format="csv", csv_rotation="matrix", poses=True, dtype=dtype)
    np.testing.assert_array_equal(m.poses, g)
    np.testing.assert_array_equal(m.timestamps, t)
    tol = 1e-5 if dtype == np.float32 else 1e-13
    for rot in ("rotvec", "euler_xyz", "euler_zyx", "quat_xyzw"):
        traj = rt.Trajectory(t, p.astype(dtype), q.astype(dtype))
        rt.write(tmp_path / f"{rot}.csv", traj, format="csv", csv_rotation=rot)
        r = rt.read(tmp_path / f"{rot}.csv", format="csv", csv_rotation=rot, dtype=dtype)
        np.testing.assert_array_equal(r.translations, p.astype(dtype))
        np.testing.assert_allclose(np.abs(np.sum(r.quaternions * q, axis=1)), 1, atol=tol, err_msg=rot)


def test_malformed_files_raise_with_file_line_and_field(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("# header\n1.0 0 0 0 0 0 0 1\n\n1.1 0 0 nan 0 0 0 1\n")
    assert repr(rt.FileError) == "<class 'rigidbatch.trajectory.FileError'>"
    with pytest.raises(rt.FileError, match=r"bad\.txt:4: field 4 \(tz\): expected a finite number, found 'nan'"):
        rt.read(bad)
    with pytest.raises(ValueError, match=r"bad\.txt:4"):  # a FileError is a ValueError ...
        rt.ape(bad, bad)
    with pytest.raises(OSError, match="cannot open for reading"):  # ... and an OSError
        rt.read(tmp_path / "missing.txt")
    short = tmp_path / "short.txt"
    short.write_text("1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 1\n")
    with pytest.raises(rt.FileError, match=r"short\.txt:2"):
        rt.read(short, format="tum")
    # Writing where no file can be made is a FileError too, and leaves nothing behind.
    with pytest.raises(rt.FileError, match="no_such_dir"):
        rt.write(tmp_path / "no_such_dir" / "x.txt", rt.Trajectory([0.0], [[0, 0, 0]], [[0, 0, 0, 1]]))


def test_bad_arguments_name_themselves(tmp_path):
    with pytest.raises(ValueError, match="`quaternions` must have shape"):
        rt.Trajectory([0.0], [[0, 0, 0]], [[0, 0, 1]])
    with pytest.raises(TypeError, match="`quaternions` is float32 but `translations` is float64"):
        rt.Trajectory([0.0], np.zeros((1, 3)), np.array([[0, 0, 0, 1]], np.float32))
    with pytest.raises(ValueError, match="`timestamps` must be"):
        rt.Trajectory([0.0, 1.0], [[0, 0, 0]], [[0, 0, 0, 1]])
    with pytest.raises(ValueError, match="zero quaternion"):
        rt.Trajectory([0.0], [[0, 0, 0]], [[0, 0, 0, 0]])
    with pytest.raises(ValueError, match="`poses` must have shape"):
        rt.Trajectory([0.0], poses=np.eye(3)[None])
    traj = rt.Trajectory(np.arange(5.0), np.zeros((5, 3)), np.tile([0.0, 0, 0, 1], (5, 1)))
    with pytest.raises(ValueError, match="align must be"):
        rt.ape(traj, traj, align="se2")
    with pytest.raises(ValueError, match="relation must be"):
        rt.rpe(traj, traj, relation="angle")
    with pytest.raises(ValueError, match="delta must be a positive integer"):
        rt.rpe(traj, traj, delta=0)
    with pytest.raises(ValueError, match="max_diff must be a non-negative"):
        rt.ape(traj, traj, max_diff=-1)
    with pytest.raises(ValueError, match="`ref` as a tuple"):
        rt.ape((np.arange(5.0),), traj)
    with pytest.raises(ValueError, match="tsv"):
        rt.read(tmp_path / "x.txt", format="tsv")
    with pytest.raises(TypeError, match="must be a Trajectory"):
        rt.write(tmp_path / "x.txt", np.zeros((3, 8)))


def test_non_unit_quaternions_are_normalised_with_a_warning(tmp_path):
    f = tmp_path / "q.txt"
    f.write_text("0 1 2 3 0 0 0 2\n1 1 2 3 0 0.6 0 0.8\n")
    with pytest.warns(UserWarning, match="q.txt: 1 of 2 quaternions were not of unit norm and were normalised"):
        a = rt.read(f)
    np.testing.assert_array_equal(a.quaternions, [[0, 0, 0, 1], [0, 0.6, 0, 0.8]])


def test_metrics_on_arrays_known_answers():
    # est = ref moved 0.5 along x at frame 5: APE sees it at one pose, RPE at delta 1 in the two
    # frame pairs around it; a rigid motion of the whole estimate vanishes after SE(3) alignment.
    n = 11
    t = np.arange(n) * 0.1
    p = np.stack([np.arange(n) * 0.3, np.sin(np.arange(n)), np.zeros(n)], axis=1)
    q = np.tile([0.0, 0.0, 0.0, 1.0], (n, 1))
    p_est = p.copy()
    p_est[5, 0] += 0.5
    s = rt.ape((t, p, q), (t, p_est, q))
    assert set(s) == STAT_KEYS and s["pairs"] == n
    assert s["max"] == pytest.approx(0.5, abs=1e-15) and s["min"] == 0 and s["median"] == 0
    assert s["rmse"] == pytest.approx(np.sqrt(0.25 / n), rel=1e-14)
    assert s["mean"] == pytest.approx(0.5 / n, rel=1e-14)
    r = rt.rpe((t, p, q), (t, p_est, q), delta=1)
    assert set(r) == STAT_KEYS and r["pairs"] == n - 1
    assert r["max"] == pytest.approx(0.5, abs=1e-12) and r["rmse"] == pytest.approx(np.sqrt(0.5 / (n - 1)), rel=1e-12)
    assert rt.rpe((t, p, q), (t, p_est, q), delta=2)["max"] < 1e-12  # odd frames are not compared
    # A rigid motion: 90 degrees about z (x y z w quaternion), shifted.
    c = np.sqrt(0.5)
    moved_p = p @ np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]]).T + [1, 2, 3]
    moved_q = np.tile([0, 0, c, c], (n, 1))
    assert rt.ape((t, p, q), (t, moved_p, moved_q))["rmse"] > 1
    assert rt.ape((t, p, q), (t, moved_p, moved_q), align="se3")["max"] < 1e-12
    assert rt.rpe((t, p, q), (t, moved_p, moved_q), relation="angle_rad")["max"] < 1e-12
    # scalar_first applies to tuples; timestamps None pairs by index.
    wxyz = np.ascontiguousarray(moved_q[:, [3, 0, 1, 2]])
    assert rt.ape((None, p, q), (None, moved_p, wxyz), align="se3", scalar_first=True)["max"] < 1e-12
    # Poses as (N, 4, 4) and (N, 3, 4) give the same numbers as translations + quaternions.
    g = rb.pose_from_translation_quat(moved_p, moved_q)
    want = rt.ape((t, p, q), (t, moved_p, moved_q), align="sim3")
    assert rt.ape((t, p, q), (t, g), align="sim3") == want
    assert rt.ape((t, p, q), (t, g[:, :3]), align="sim3") == want


def test_stamp_association_follows_max_diff():
    ref_t = np.arange(20) * 0.1
    est_t = ref_t[::2] + 0.004
    p = np.zeros((20, 3))
    q = np.tile([0.0, 0, 0, 1], (20, 1))
    assert rt.ape((ref_t, p, q), (est_t, p[::2], q[::2]))["pairs"] == 10
    assert rt.ape((ref_t, p, q), (est_t, p[::2], q[::2]), max_diff=0.005)["pairs"] == 10
    with pytest.raises(ValueError, match="pair"):
        rt.ape((ref_t, p, q), (est_t, p[::2], q[::2]), max_diff=0.003)


def test_gil_is_released_while_files_and_metrics_run(tmp_path):
    rng = np.random.default_rng(3)
    t, p, q = stamped(rng, 400_000, np.float64)
    traj = rt.Trajectory(t, p, q)
    path = tmp_path / "big.txt"
    started = threading.Event()
    errors = []

    def work():
        started.set()
        try:
            rt.write(path, traj)
            back = rt.read(path)
            rt.ape(traj, back, align="se3")
        except Exception as e:  # reported in the main thread
            errors.append(e)

    th = threading.Thread(target=work)
    th.start()
    started.wait()
    count = 0
    while th.is_alive():
        count += 1
    th.join()
    assert not errors, errors
    assert count > 100, f"the main thread ran only {count} iterations while the trajectory calls ran"


# ---- the real trajectories: evo's values (tests/trajectory_metrics_test.cpp), --max-diff 0.01 ----

REAL = [
    # ref, est, pairs, APE se3 rmse, mean, max, APE none rmse, RPE trans rmse, RPE angle_deg rmse, APE sim3 rmse
    ("fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt", 2174, 0.00811897756, 0.00749177687, 0.0242995937, 3.17399354,
     0.00349032137, 0.280519226, 0.00612316303),
    ("freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-rgbdslam.txt", 785, 0.0134700888, 0.0120244987, 0.0347595459,
     0.0200794184, 0.00576437085, 0.353613161, None),
]


def relative(got, want, rel):
    assert abs(got - want) <= rel * want, f"{got!r} vs {want!r}"


# The TUM files give quaternions to 4 digits: the reader normalises most of them and says so.
@pytest.mark.filterwarnings("ignore:.*were not of unit norm and were normalised")
@pytest.mark.parametrize("case", REAL, ids=["fr2_desk", "freiburg1_xyz"])
def test_real_data_matches_evo(case):
    ref_name, est_name, pairs, se3_rmse, se3_mean, se3_max, none_rmse, rpe_t, rpe_deg, sim3_rmse = case
    if not (DATA / ref_name).exists():
        pytest.skip(f"no trajectory data at {DATA}: skipped")
    ref, est = DATA / ref_name, DATA / est_name
    # The values are given to 9 significant digits: 1e-8 relative (the angles 1e-7, as in the C++ test).
    se3 = rt.ape(ref, est, align="se3")
    assert set(se3) == STAT_KEYS and se3["pairs"] == pairs
    relative(se3["rmse"], se3_rmse, 1e-8)
    relative(se3["mean"], se3_mean, 1e-8)
    relative(se3["max"], se3_max, 1e-8)
    none = rt.ape(ref, est)
    assert none["pairs"] == pairs
    relative(none["rmse"], none_rmse, 1e-8)
    if sim3_rmse is not None:
        relative(rt.ape(ref, est, align="sim3")["rmse"], sim3_rmse, 1e-8)
    relative(rt.rpe(ref, est)["rmse"], rpe_t, 1e-8)
    relative(rt.rpe(ref, est, relation="angle_deg")["rmse"], rpe_deg, 1e-7)
    # The same files read into arrays give the same numbers (the in-memory path converts the
    # quaternions to matrices as the file reader does).
    r, e = rt.read(ref), rt.read(est)
    assert len(r) > pairs and len(e) >= pairs
    in_memory = rt.ape(r, e, align="se3")
    for key in STAT_KEYS - {"pairs"}:
        relative(in_memory[key], se3[key], 1e-12)
    assert in_memory["pairs"] == pairs
    relative(rt.rpe(r, e, relation="angle_deg")["rmse"], rpe_deg, 1e-7)


# ---- a pose applied to point-cloud files ------------------------------------------------------

def cloud_pose(rng):
    t, p, q = stamped(rng, 1, np.float64)
    return rb.pose_from_translation_quat(p, q)[0]


@pytest.mark.parametrize("columns", [3, 4])
def test_transform_cloud_npy_is_the_kernel_bit_for_bit(tmp_path, rng, dtype, columns):
    g = cloud_pose(rng)
    pts = (rng.normal(size=(5000, columns)) * 10).astype(dtype)
    np.save(tmp_path / "in.npy", pts)
    st = rt.transform_cloud(tmp_path / "in.npy", tmp_path / "out.npy", g, chunk_points=1000)
    assert st["format"] == "npy" and st["points"] == 5000 and st["chunks"] == 5
    assert st["float32"] == (dtype == np.float32)
    out = np.load(tmp_path / "out.npy")
    assert out.dtype == dtype and out.shape == pts.shape
    # float files in float, with the pose rounded to float: as the kernel does on the same numbers.
    want = rb.se3_transform_points(g.astype(dtype), np.ascontiguousarray(pts[:, :3]))
    np.testing.assert_array_equal(out[:, :3], want)
    if columns == 4:
        np.testing.assert_array_equal(out[:, 3], pts[:, 3])  # the fourth column is copied


def test_transform_cloud_xyz_and_ply(tmp_path, rng):
    g = cloud_pose(rng)
    pts = rng.normal(size=(300, 3)) * 5
    lines = ["# a scan"] + [f"{x!r} {y!r}\t{z!r} 255 0 17" for x, y, z in pts]
    (tmp_path / "in.xyz").write_text("\n".join(lines) + "\n")
    st = rt.transform_cloud(tmp_path / "in.xyz", tmp_path / "out.xyz", g[:3])
    assert st["format"] == "xyz" and st["points"] == 300 and not st["float32"]
    out_lines = (tmp_path / "out.xyz").read_text().splitlines()
    assert out_lines[0] == "# a scan" and all(line.endswith(" 255 0 17") for line in out_lines[1:])
    got = np.array([[float(v) for v in line.split()[:3]] for line in out_lines[1:]])
    np.testing.assert_array_equal(got, rb.se3_transform_points(g, pts))  # shortest digits: exact
    # Binary PLY: float x y z and a colour byte, which is copied.
    rec = np.zeros(300, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("red", "u1")])
    rec["x"], rec["y"], rec["z"] = pts.T.astype(np.float32)
    rec["red"] = np.arange(300) % 256
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 300\nproperty float x\nproperty float y\n"
              "property float z\nproperty uchar red\nend_header\n").encode()
    (tmp_path / "in.ply").write_bytes(header + rec.tobytes())
    st = rt.transform_cloud(tmp_path / "in.ply", tmp_path / "out.ply", g)
    assert st["format"] == "ply" and st["float32"] and st["points"] == 300
    data = (tmp_path / "out.ply").read_bytes()
    assert data.startswith(header)
    out = np.frombuffer(data[len(header):], dtype=rec.dtype)
    np.testing.assert_array_equal(out["red"], rec["red"])
    want = rb.se3_transform_points(g.astype(np.float32), np.stack([rec["x"], rec["y"], rec["z"]], axis=1))
    np.testing.assert_array_equal(np.stack([out["x"], out["y"], out["z"]], axis=1), want)


def test_transform_cloud_errors(tmp_path):
    (tmp_path / "bad.xyz").write_text("1 2 3\n4 5 nan\n")
    with pytest.raises(rt.FileError, match=r"bad\.xyz:2: field 3 \(z\): expected a finite number, found 'nan'"):
        rt.transform_cloud(tmp_path / "bad.xyz", tmp_path / "out.xyz", np.eye(4))
    assert not (tmp_path / "out.xyz").exists()  # nothing written on an error
    (tmp_path / "a.ply").write_bytes(b"ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")
    with pytest.raises(rt.FileError, match="ascii"):
        rt.transform_cloud(tmp_path / "a.ply", tmp_path / "b.ply", np.eye(4))
    with pytest.raises(ValueError, match="`pose` must have shape"):
        rt.transform_cloud(tmp_path / "bad.xyz", tmp_path / "out.xyz", np.eye(3))
    with pytest.raises(ValueError, match="chunk_points"):
        rt.transform_cloud(tmp_path / "bad.xyz", tmp_path / "out.xyz", np.eye(4), chunk_points=0)


def test_metrics_are_the_command_line_tools(tmp_path, rng):
    # `rigidbatch ape|rpe --json` on the same files prints the same dict (its numbers in the
    # shortest form that reads back the same, so equal, not close). ctest gives the tool's path.
    cli = os.environ.get("RIGIDBATCH_CLI")
    if not cli or not Path(cli).exists():
        pytest.skip("no command-line tool given (RIGIDBATCH_CLI): skipped")
    import json
    import subprocess
    t, p, q = stamped(rng, 500, np.float64)
    rt.write(tmp_path / "ref.txt", rt.Trajectory(t, p, q))
    p_est = p + rng.normal(size=p.shape) * 0.01
    rt.write(tmp_path / "est.txt", rt.Trajectory(t[::2] + 0.003, p_est[::2] * 1.1, q[::2]))
    calls = [(["ape", "--align", "sim3"], lambda a, b: rt.ape(a, b, align="sim3")),
             (["ape"], lambda a, b: rt.ape(a, b)),
             (["rpe", "--delta", "3", "--relation", "angle_deg"], lambda a, b: rt.rpe(a, b, 3, "angle_deg"))]
    for args, ours in calls:
        out = subprocess.run([cli, args[0], str(tmp_path / "ref.txt"), str(tmp_path / "est.txt"), "--json"] + args[1:],
                             check=True, capture_output=True, text=True).stdout
        assert json.loads(out) == ours(tmp_path / "ref.txt", tmp_path / "est.txt"), args
