"""rigidbatch.trajectory: trajectory files as numpy arrays, and evo's APE and RPE.

The C++ layer rigidbatch::trajectory (README, "Trajectories") does the work, with the GIL released:

    traj = read("groundtruth.txt")            # TUM, KITTI, EuRoC, csv or .npy; the format from the
    traj.timestamps, traj.translations        # extension and the first line, or format="kitti", ...
    traj.quaternions                          # (N, 4) x y z w (scalar_first=True: w x y z)
    read("poses.txt", poses=True).poses       # (N, 4, 4) [[R, p], [0, 1]] instead
    write("out.csv", traj)                    # .npy, .csv (EuRoC), .kitti from the name, else TUM
    ape("gt.txt", "est.txt", align="se3")     # {'pairs', 'rmse', 'mean', 'median', 'std', 'min', 'max'}
    rpe(traj_gt, traj_est, delta=1, relation="angle_deg")
    transform_cloud("scan.ply", "moved.ply", pose)   # one (4, 4) pose applied to a .xyz/.npy/.ply file

The metrics take a file name or a Trajectory (also a tuple (timestamps, translations, quaternions)
or (timestamps, poses)) for either argument, and return what `rigidbatch ape|rpe --json` prints.
Pairs are associated by timestamp as the command-line tool does (max_diff seconds), or by index when
either side has no timestamps (a KITTI file without a times file, or timestamps=None).

Files with bad data raise FileError (an OSError and a ValueError) whose message is the library's:
file, line, field and what was expected, e.g. "traj.txt:17: field 4 (tz): expected a finite number,
found 'nan'". Quaternions off unit length are normalised when read, with a warning.
"""

import os
import warnings

import numpy as np

from . import _rigidbatch

_core = _rigidbatch.trajectory
FileError = _core.FileError
FileError.__module__ = __name__  # shown as rigidbatch.trajectory.FileError

_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))
_CSV_DEFAULT = "quat_wxyz"


def _float_array(x, name):
    a = np.asarray(x)
    if a.dtype in _FLOATS:
        return a
    if a.dtype.kind in "iub":
        return a.astype(np.float64)
    raise TypeError(f"rigidbatch.trajectory.Trajectory: `{name}` has dtype {a.dtype}; float32 or float64 expected")


def _check_rows(a, name, shapes):
    if a.ndim != len(shapes[0]) + 1 or a.shape[1:] not in shapes:
        want = " or ".join("(N, " + ", ".join(map(str, s)) + ")" for s in shapes)
        raise ValueError(f"rigidbatch.trajectory.Trajectory: `{name}` must have shape {want}, got {a.shape}")


class Trajectory:
    """Poses with timestamps: translations (N, 3) and quaternions (N, 4), or poses (N, 4, 4) / (N, 3, 4).

    timestamps: (N,) seconds, or None (paired by index in the metrics; written as the frame index).
    timestamps_ns: (N,) int64 nanoseconds or None; EuRoC files keep their integer stamps here, and a
    EuRoC file written from it has the stamps it was read with.
    quaternions are x y z w unless scalar_first=True (w x y z). float32 or float64, both arrays of one
    dtype. Attributes: timestamps, timestamps_ns, translations, quaternions, poses, scalar_first,
    format (that of the file it was read from, else None).
    """

    def __init__(self, timestamps, translations=None, quaternions=None, *, poses=None, timestamps_ns=None,
                 scalar_first=False):
        if poses is None:
            if translations is None or quaternions is None:
                raise ValueError("rigidbatch.trajectory.Trajectory: give `translations` and `quaternions`, or `poses`")
            t = _float_array(translations, "translations")
            q = _float_array(quaternions, "quaternions")
            _check_rows(t, "translations", [(3,)])
            _check_rows(q, "quaternions", [(4,)])
            if t.dtype != q.dtype:
                raise TypeError(f"rigidbatch.trajectory.Trajectory: `quaternions` is {q.dtype} but `translations` "
                                f"is {t.dtype}; give both one dtype")
            if len(q) != len(t):
                raise ValueError(f"rigidbatch.trajectory.Trajectory: `quaternions` has {len(q)} rows but "
                                 f"`translations` has {len(t)}")
            if len(q) and not np.all(np.any(q != 0, axis=1)):
                raise ValueError("rigidbatch.trajectory.Trajectory: `quaternions` has a zero quaternion")
            n = len(t)
        else:
            if translations is not None or quaternions is not None:
                raise ValueError("rigidbatch.trajectory.Trajectory: give `poses` or `translations` and "
                                 "`quaternions`, not both")
            t = q = None
            poses = _float_array(poses, "poses")
            _check_rows(poses, "poses", [(4, 4), (3, 4)])
            n = len(poses)
        if timestamps is not None:
            timestamps = np.asarray(timestamps)
            if timestamps.dtype.kind not in "fiu" or timestamps.shape != (n,):
                raise ValueError(f"rigidbatch.trajectory.Trajectory: `timestamps` must be ({n},) numbers, got "
                                 f"{timestamps.shape} of {timestamps.dtype}")
            timestamps = timestamps.astype(np.float64, copy=False)
        if timestamps_ns is not None:
            timestamps_ns = np.asarray(timestamps_ns)
            if timestamps_ns.dtype.kind not in "iu" or timestamps_ns.shape != (n,):
                raise ValueError(f"rigidbatch.trajectory.Trajectory: `timestamps_ns` must be ({n},) integers, got "
                                 f"{timestamps_ns.shape} of {timestamps_ns.dtype}")
            timestamps_ns = timestamps_ns.astype(np.int64, copy=False)
        self.timestamps = timestamps
        self.timestamps_ns = timestamps_ns
        self.translations = t
        self.quaternions = q
        self.poses = poses
        self.scalar_first = bool(scalar_first)
        self.format = None

    def __len__(self):
        return len(self.translations if self.poses is None else self.poses)

    def __repr__(self):
        form = "translations + quaternions" if self.poses is None else "poses"
        return f"<rigidbatch.trajectory.Trajectory of {len(self)} {form}, format {self.format}>"

    @property
    def dtype(self):
        return (self.translations if self.poses is None else self.poses).dtype


def _path(p, what):
    try:
        return os.fspath(p)
    except TypeError:
        raise TypeError(f"rigidbatch.trajectory: `{what}` must be a path, not {type(p).__name__}") from None


def read(path, format="auto", *, times=None, csv_rotation=_CSV_DEFAULT, poses=False, scalar_first=False,
         dtype=np.float64):
    """Reads a whole trajectory file into a Trajectory.

    format: "auto" (from the extension: .npy, .csv is EuRoC; else 8 fields a line TUM, 12 KITTI),
    "tum", "kitti", "euroc", "csv" or "npy". times: KITTI only, a file of one timestamp a line;
    without it a KITTI trajectory has timestamps None. csv_rotation: format "csv" only, its rotation
    columns ("quat_wxyz", "quat_xyzw", "rotvec", "matrix", "euler_xyz", "euler_zyx").
    poses=True gives poses (N, 4, 4) in place of translations and quaternions (the exact numbers of
    a KITTI file; quaternions of it are converted). dtype: float32 or float64 of the poses
    (timestamps are always float64)."""
    dt = np.dtype(dtype)
    if dt not in _FLOATS:
        raise TypeError(f"rigidbatch.trajectory.read: dtype must be float32 or float64, not {dt}")
    d = _core.read(_path(path, "path"), format, _path(times, "times") if times is not None else "", csv_rotation,
                   bool(poses), bool(scalar_first), dt == np.float32)
    if d["warning"]:
        warnings.warn(d["warning"], stacklevel=2)
    stamps = None if d["format"] == "kitti" and times is None else d["timestamps"]
    traj = Trajectory(stamps, d.get("translations"), d.get("quaternions"), poses=d.get("poses"),
                      timestamps_ns=d["timestamps_ns"], scalar_first=scalar_first)
    traj.format = d["format"]
    return traj


def _contiguous(a, dtype):
    return None if a is None else np.ascontiguousarray(a, dtype=dtype)


def write(path, trajectory, format="auto", *, times=None, csv_rotation=_CSV_DEFAULT):
    """Writes a Trajectory to a file, all or nothing (a temporary file renamed over the target).

    format: "auto" (from the extension: .npy, .csv EuRoC, .kitti KITTI, else TUM) or a format name
    as read takes. times: KITTI only, also write the timestamps to this file. Numbers are written
    in the shortest form that reads back to the same value. Timestamps None are written as the
    frame index; EuRoC writes timestamps_ns when the trajectory has them."""
    if not isinstance(trajectory, Trajectory):
        raise TypeError(f"rigidbatch.trajectory.write: `trajectory` must be a Trajectory, not "
                        f"{type(trajectory).__name__}")
    tr = trajectory
    n = len(tr)
    stamps = np.arange(n, dtype=np.float64) if tr.timestamps is None else np.ascontiguousarray(tr.timestamps)
    poses = None if tr.poses is None else _contiguous(tr.poses[:, :3, :], tr.dtype)
    _core.write(_path(path, "path"), format, _path(times, "times") if times is not None else "", csv_rotation,
                stamps, _contiguous(tr.timestamps_ns, np.int64), _contiguous(tr.translations, tr.dtype),
                _contiguous(tr.quaternions, tr.dtype), poses, tr.scalar_first, tr.dtype == np.float32)


def _max_diff(max_diff, what):
    m = float(max_diff)
    if not m >= 0:
        raise ValueError(f"rigidbatch.trajectory.{what}: max_diff must be a non-negative number of seconds, not {max_diff!r}")
    return m


def _stream(x, fmt, times, scalar_first, what, quaternion=False):
    if isinstance(x, tuple):
        if len(x) == 3:
            x = Trajectory(x[0], x[1], x[2], scalar_first=scalar_first)
        elif len(x) == 2:
            x = Trajectory(x[0], poses=x[1])
        else:
            raise ValueError(f"rigidbatch.trajectory: `{what}` as a tuple is (timestamps, translations, quaternions) "
                             f"or (timestamps, poses), not {len(x)} items")
    if isinstance(x, Trajectory):
        f64 = np.float64
        poses = None if x.poses is None else _contiguous(x.poses[:, :3, :], f64)
        return _core.stream(_contiguous(x.timestamps, f64), _contiguous(x.translations, f64),
                            _contiguous(x.quaternions, f64), poses, x.scalar_first)
    s = _core.load(_path(x, what), fmt, _path(times, what + "_times") if times is not None else "", quaternion)
    if s.warning:
        warnings.warn(s.warning, stacklevel=3)
    return s


def ape(ref, est, align="none", max_diff=0.01, *, ref_format="auto", est_format="auto", ref_times=None,
        est_times=None, scalar_first=False):
    """Absolute pose error, translation part, with evo_ape's semantics (`rigidbatch ape --json`).

    ref, est: file names or Trajectory objects (or tuples, see the module docstring; scalar_first
    applies to their quaternions). align: "none", "se3" or "sim3" (Umeyama's fit of the estimate's
    positions onto the reference's). max_diff: the largest stamp difference of a pair, seconds.
    Returns {'pairs', 'rmse', 'mean', 'median', 'std', 'min', 'max'}."""
    m = _max_diff(max_diff, "ape")
    r = _stream(ref, ref_format, ref_times, scalar_first, "ref")
    e = _stream(est, est_format, est_times, scalar_first, "est")
    return _core.ape(r, e, align, m)


def rpe(ref, est, delta=1, relation="trans", max_diff=0.01, *, ref_format="auto", est_format="auto",
        ref_times=None, est_times=None, scalar_first=False):
    """Relative pose error over the frame pairs (0, delta), (delta, 2 delta), ... with evo_rpe's
    semantics (`rigidbatch rpe --json`). relation: "trans" (m), "angle_deg" or "angle_rad". Other
    arguments and the result as for ape."""
    if isinstance(delta, bool) or not isinstance(delta, (int, np.integer)) or delta < 1:
        raise ValueError(f"rigidbatch.trajectory.rpe: delta must be a positive integer, not {delta!r}")
    m = _max_diff(max_diff, "rpe")
    # Two files that hold t + q are read in that form, as `rigidbatch rpe` reads them (tq_relative):
    # the same numbers, bit for bit, and no conversion to matrices.
    files = not isinstance(ref, (tuple, Trajectory)) and not isinstance(est, (tuple, Trajectory))
    quaternion = files and all(_core.holds_translation_quat(_path(x, w), f)
                               for x, w, f in ((ref, "ref", ref_format), (est, "est", est_format)))
    r = _stream(ref, ref_format, ref_times, scalar_first, "ref", quaternion)
    e = _stream(est, est_format, est_times, scalar_first, "est", quaternion)
    return _core.rpe(r, e, int(delta), relation, m)


def transform_cloud(input, output, pose, format="auto", *, chunk_points=1 << 16):
    """Applies one pose ((4, 4) or (3, 4) [R | t]) to every point of a point-cloud file, streamed in
    chunks of chunk_points points (memory stays bounded), into output in the same format.

    format: "auto" (from the input's extension: .xyz or .txt, .npy, .ply), "xyz", "npy" or "ply".
    xyz text is read and written in double, one "x y z[ anything]" a line (the rest copied);
    .npy (N, 3) or (N, 4) float32/float64 (the fourth column copied); binary little-endian PLY with
    float or double x y z (normals rotated, other properties and elements copied). float files
    are transformed in float: the points are those of se3_transform_points on the same numbers,
    bit for bit. The output appears only when complete. Returns {'format', 'float32', 'points',
    'chunks', 'bytes_read', 'bytes_written'}."""
    g = np.asarray(pose, dtype=np.float64)
    if g.shape not in ((4, 4), (3, 4)):
        raise ValueError(f"rigidbatch.trajectory.transform_cloud: `pose` must have shape (4, 4) or (3, 4), got {g.shape}")
    if isinstance(chunk_points, bool) or not isinstance(chunk_points, (int, np.integer)) or chunk_points < 1:
        raise ValueError(f"rigidbatch.trajectory.transform_cloud: chunk_points must be a positive integer, not "
                         f"{chunk_points!r}")
    planes = [float(g[r, c]) for r in range(3) for c in range(3)] + [float(g[r, 3]) for r in range(3)]
    return _core.transform_cloud(_path(input, "input"), _path(output, "output"), planes, format, int(chunk_points))


__all__ = ["FileError", "Trajectory", "ape", "read", "rpe", "transform_cloud", "write"]
