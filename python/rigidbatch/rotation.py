"""rigidbatch.Rotation: scipy.spatial.transform.Rotation's interface over rigidbatch's kernels.

Held as unit quaternions x y z w in an (N, 4) array, the library's planes read in place through a
plane map; a rotation made from rotation vectors keeps them until its quaternions are needed, so
from_rotvec(r).as_matrix() is one so3_exp. Differences from scipy (1.10) on purpose:
- float32 input stays float32 (scipy converts to float64); lists and integer arrays become float64.
- from_matrix takes the matrix as a rotation (Shepperd's method, then normalised); scipy fits the
  nearest rotation to a matrix that is not one, so the two differ for non-orthonormal input.
- Quaternions from from_matrix have w >= 0; scipy makes the largest component positive. The
  rotation is the same (q and -q).
- as_euler at and near gimbal lock (middle angle +-pi/2, or 0 / pi for proper Euler sequences):
  scipy detects lock within a tolerance, sets the third angle to 0 and warns; rigidbatch returns
  the angles the rounded input determines (an angle is 0 only where the lock is exact), without a
  warning. Both rebuild the rotation; compare rotations, not angles, there.
- Euler sequences are those compiled into the library (euler_sequences()); others raise
  NotImplementedError.
- as_quat and from_quat take scalar_first= (scipy 1.10 has no such flag; later versions do).
- as_mrp of a half turn (w = 0, |p| = 1) is the vector part of the stored quaternion, as in scipy;
  as the stored sign can differ (from_matrix above), so can that p (-p is the same rotation).
- mean() of a single rotation is that rotation (scipy raises TypeError).
"""

import numpy as np

from . import _rigidbatch
from . import _euler
from ._layouts import XYZW_PLANES

_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))


def _floats(x):
    a = np.asarray(x)
    return a if a.dtype in _FLOATS else a.astype(np.float64)


def _rows(a, width, what):
    """An (N, width) view of a (width,) or (N, width) array, and whether it was one object."""
    if a.shape == (width,):
        return a.reshape(1, width), True
    if a.ndim == 2 and a.shape[1] == width:
        return a, False
    raise ValueError(f"rigidbatch.Rotation: expected `{what}` to have shape ({width},) or (N, {width}), got {a.shape}")


def _run(entry, ins, outs):
    return _rigidbatch.run(entry, ins, outs, "rigidbatch.Rotation")


class Rotation:
    """Rotations in 3 dimensions, one or a batch; see the module docstring for where it differs from scipy."""

    def __init__(self, quat, normalize=True, copy=True, scalar_first=False):
        q, single = _rows(_floats(quat), 4, "quat")
        plane_map = None if scalar_first else XYZW_PLANES
        if normalize:
            norms_zero = not np.all(np.any(q != 0, axis=1))
            if norms_zero:
                raise ValueError("rigidbatch.Rotation: found zero norm quaternions in `quat`")
            stored = np.empty(q.shape, q.dtype)
            _run("quat_normalize", [(q, plane_map)], [(stored, XYZW_PLANES)])
        elif scalar_first:
            stored = np.ascontiguousarray(q[:, [1, 2, 3, 0]])
        else:
            stored = q.copy() if copy else q
        self._quat = stored
        self._rotvec = None
        self._single = single

    @classmethod
    def _of(cls, q, single, rotvec=None):
        r = cls.__new__(cls)
        r._quat = q
        r._rotvec = rotvec
        r._single = single
        return r

    @property
    def _q(self):
        if self._quat is None:
            self._quat = self._quat_from_rotvec()
        return self._quat

    def _quat_from_rotvec(self):
        q = np.empty((len(self._rotvec), 4), self._rotvec.dtype)
        _run("quat_from_rotvec", [self._rotvec], [(q, XYZW_PLANES)])
        return q

    def _result(self, a):
        return a[0] if self._single else a

    # Construction.
    @classmethod
    def from_quat(cls, quat, scalar_first=False):
        return cls(quat, normalize=True, scalar_first=scalar_first)

    @classmethod
    def from_rotvec(cls, rotvec, degrees=False):
        r, single = _rows(_floats(rotvec), 3, "rotvec")
        # Kept as given (a copy: the caller may change theirs); quaternions on first use.
        r = np.deg2rad(r) if degrees else r.copy()
        return cls._of(None, single, rotvec=r)

    @classmethod
    def from_mrp(cls, mrp):
        """From modified Rodrigues parameters p = u tan(angle / 4) ((3,) or (N, 3)): any p, |p| > 1
        included (the same rotation as the shadow parameters -p / |p|^2)."""
        p, single = _rows(_floats(mrp), 3, "mrp")
        # q = (2 p, 1 - |p|^2) / (1 + |p|^2): unit for every p, so no normalisation.
        s = np.einsum("ij,ij->i", p, p)[:, None]
        q = np.empty((len(p), 4), p.dtype)
        np.multiply(p, 2 / (1 + s), out=q[:, :3])
        q[:, 3:] = (1 - s) / (1 + s)
        return cls._of(q, single)

    @classmethod
    def from_matrix(cls, matrix):
        m = _floats(matrix)
        single = m.shape == (3, 3)
        if single:
            m = m.reshape(1, 3, 3)
        elif m.ndim != 3 or m.shape[1:] != (3, 3):
            raise ValueError(f"rigidbatch.Rotation: expected `matrix` to have shape (3, 3) or (N, 3, 3), got {m.shape}")
        q = np.empty((m.shape[0], 4), m.dtype)
        _run("rot3_to_quat", [m], [(q, XYZW_PLANES)])
        # Normalised in place: a matrix that is not quite orthonormal (float32 data, products of
        # many) gives a quaternion that is not quite unit.
        _run("quat_normalize", [(q, XYZW_PLANES)], [(q, XYZW_PLANES)])
        return cls._of(q, single)

    @classmethod
    def from_euler(cls, seq, angles, degrees=False):
        axes, reverse = _euler.parse(seq, lengths=(1, 2, 3))
        a = _floats(angles)
        k = len(seq)
        if k == 1 and a.ndim <= 1:
            single = a.ndim == 0
            a = a.reshape(-1, 1)
        elif a.shape == (k,):
            single = True
            a = a.reshape(1, k)
        elif a.ndim == 2 and a.shape[1] == k:
            single = False
        else:
            shapes = "a scalar, (N,) or (N, 1)" if k == 1 else f"({k},) or (N, {k})"
            raise ValueError(f"rigidbatch.Rotation: expected `angles` for {seq!r} to have shape {shapes}, got {a.shape}")
        if degrees:
            a = np.deg2rad(a)
        if k < 3:
            # One or two axes: the angles in a compiled three-axis sequence, the others 0.
            given = a[:, ::-1] if reverse else a
            found = _euler.padded(axes)
            if found is None:
                raise NotImplementedError(f"rigidbatch.Rotation: no compiled Euler sequence contains the axes of {seq!r}; "
                                          f"available: {', '.join(_euler.euler_sequences())}")
            axes, positions = found
            full = np.zeros((a.shape[0], 3), a.dtype)
            full[:, list(positions)] = given
            a, reverse = full, False
        entry = _euler.operation(axes, "to_quat", seq)
        q = np.empty((a.shape[0], 4), a.dtype)
        _run(entry, [(a, _euler.REVERSED if reverse else None)], [(q, XYZW_PLANES)])
        return cls._of(q, single)

    @classmethod
    def identity(cls, num=None, dtype=np.float64):
        q = np.zeros((1 if num is None else num, 4), dtype)
        q[:, 3] = 1
        return cls._of(q, num is None)

    @classmethod
    def random(cls, num=None, random_state=None, dtype=np.float64):
        rng = random_state if isinstance(random_state, np.random.Generator) else np.random.default_rng(random_state)
        q = rng.normal(size=(1 if num is None else num, 4)).astype(dtype)
        return cls(q if num is not None else q[0])

    @classmethod
    def concatenate(cls, rotations):
        return cls._of(np.concatenate([r._q for r in rotations]), False)

    # Conversion.
    def as_quat(self, scalar_first=False):
        if self._quat is None and not scalar_first:
            return self._result(self._quat_from_rotvec())
        q = np.ascontiguousarray(self._q[:, [3, 0, 1, 2]]) if scalar_first else self._q.copy()
        return self._result(q)

    def as_matrix(self):
        if self._quat is None:
            m = np.empty((len(self._rotvec), 3, 3), self._rotvec.dtype)
            _run("so3_exp", [self._rotvec], [m])
            return self._result(m)
        m = np.empty((len(self._q), 3, 3), self._q.dtype)
        _run("quat_to_rot3", [(self._q, XYZW_PLANES)], [m])
        return self._result(m)

    def as_rotvec(self, degrees=False):
        r = np.empty((len(self._q), 3), self._q.dtype)
        _run("quat_to_rotvec", [(self._q, XYZW_PLANES)], [r])
        if degrees:
            np.rad2deg(r, out=r)
        return self._result(r)

    def as_mrp(self):
        """Modified Rodrigues parameters (N, 3): of the quaternion with w >= 0, as scipy does, so
        |p| <= 1 (angle <= pi); a half turn (w = 0) gives the unit axis of its stored quaternion."""
        q = self._q
        # q and -q are one rotation: p = xyz / (1 + w) of the one with w >= 0, whose denominator
        # is at least 1.
        sign = np.where(q[:, 3:] < 0, -1, 1).astype(q.dtype)
        p = q[:, :3] * (sign / (1 + sign * q[:, 3:]))
        return self._result(p)

    def mean(self, weights=None):
        """The chordal L2 mean, scipy's: the rotation whose quaternion is the eigenvector of the
        largest eigenvalue of sum_i w_i q_i q_i^T (independent of each q_i's sign). One rotation."""
        q = self._q
        if weights is None:
            w = np.ones(len(q))
        else:
            w = np.asarray(weights, dtype=np.float64)
            if w.ndim != 1:
                raise ValueError(f"rigidbatch.Rotation.mean: expected `weights` to be 1 dimensional, got shape {w.shape}")
            if w.shape[0] != len(q):
                raise ValueError(f"rigidbatch.Rotation.mean: expected `weights` to have one value per rotation, got "
                                 f"{w.shape[0]} values and {len(q)} rotations")
            if np.any(w < 0):
                raise ValueError("rigidbatch.Rotation.mean: `weights` must be non-negative")
        # The 4x4 sum in double precision for either dtype: float32 sums of many rotations would
        # lose digits the eigenvector needs.
        q64 = q.astype(np.float64)
        k = (q64.T * w) @ q64
        _, v = np.linalg.eigh(k)
        return Rotation._of(v[:, -1].astype(q.dtype).reshape(1, 4), True)

    def as_euler(self, seq, degrees=False):
        axes, reverse = _euler.parse(seq)
        entry = _euler.operation(axes, "from_quat", seq)
        a = np.empty((len(self._q), 3), self._q.dtype)
        _run(entry, [(self._q, XYZW_PLANES)], [(a, _euler.REVERSED if reverse else None)])
        if degrees:
            np.rad2deg(a, out=a)
        return self._result(a)

    def magnitude(self):
        r = self.as_rotvec()
        return np.linalg.norm(r, axis=-1)

    # Algebra.
    def inv(self):
        q = np.empty_like(self._q)
        _run("quat_conjugate", [(self._q, XYZW_PLANES)], [(q, XYZW_PLANES)])
        return Rotation._of(q, self._single)

    def __mul__(self, other):
        if not isinstance(other, Rotation):
            return NotImplemented
        p, q = self._q, other._q
        if len(p) != len(q):
            if len(p) == 1:
                p = np.broadcast_to(p, q.shape)
            elif len(q) == 1:
                q = np.broadcast_to(q, p.shape)
            else:
                raise ValueError(f"rigidbatch.Rotation: expected equal numbers of rotations in both or a single "
                                 f"rotation in either, got {len(p)} and {len(q)}")
            # Broadcast rows have stride 0, which the kernels do not take: one copy of the single side.
            p, q = np.ascontiguousarray(p), np.ascontiguousarray(q)
        if p.dtype != q.dtype:
            p, q = p.astype(np.float64), q.astype(np.float64)
        r = np.empty(p.shape, p.dtype)
        _run("quat_mul", [(p, XYZW_PLANES), (q, XYZW_PLANES)], [(r, XYZW_PLANES)])
        return Rotation._of(r, self._single and other._single)

    def apply(self, vectors, inverse=False):
        v = _floats(vectors)
        v2, single_v = _rows(v, 3, "vectors")
        rot = self.inv() if inverse else self
        q = rot._q
        if v2.dtype != q.dtype:
            v2, q = v2.astype(np.float64), q.astype(np.float64)
        if len(q) == 1:
            # One rotation for every vector: its matrix as the uniform of so3_apply_one, which
            # moves interleaved xyz without staging (faster than quat_rotate_one).
            m = np.empty((1, 3, 3), q.dtype)
            _run("quat_to_rot3", [(q, XYZW_PLANES)], [m])
            out = np.empty(v2.shape, v2.dtype)
            _run("so3_apply_one", [m[0], v2], [out])
        else:
            if len(v2) == 1:
                v2 = np.repeat(v2, len(q), axis=0)
            elif len(v2) != len(q):
                raise ValueError(f"rigidbatch.Rotation: expected equal numbers of rotations and vectors, or a single "
                                 f"one of either, got {len(q)} rotations and {len(v2)} vectors")
            out = np.empty(v2.shape, v2.dtype)
            _run("quat_rotate", [(q, XYZW_PLANES), v2], [out])
        return out[0] if self._single and single_v else out

    # Container.
    @property
    def single(self):
        return self._single

    def __len__(self):
        if self._single:
            raise TypeError("single rotation has no len")
        return len(self._rotvec if self._quat is None else self._quat)

    def __getitem__(self, index):
        if self._single:
            raise TypeError("single rotation is not subscriptable")
        if self._quat is None:
            r = self._rotvec[index]
            return Rotation._of(None, r.ndim == 1, rotvec=r.reshape(-1, 3))
        q = self._quat[index]
        return Rotation._of(q.reshape(1, 4), True) if q.ndim == 1 else Rotation._of(q, False)

    def __repr__(self):
        return f"rigidbatch.Rotation.from_quat({self.as_quat()!r})"
