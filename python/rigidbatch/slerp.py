"""rigidbatch.Slerp: scipy.spatial.transform.Slerp(times, rotations)(t) over the quat_slerp kernel.

Between the key rotations r_k and r_k+1 at times t_k < t_k+1, the rotation at t is the shorter
arc's slerp at alpha = (t - t_k) / (t_k+1 - t_k), which is scipy's r_k * exp(alpha log(r_k^-1 r_k+1))
(both take the relative rotation's angle in [0, pi], and at exactly pi the same of the two arcs).
The quaternion sign may differ from scipy's; the rotation is the same.
"""

import numpy as np

from . import _rigidbatch
from ._layouts import XYZW_PLANES
from .rotation import Rotation


class Slerp:
    """Spherical linear interpolation of rotations: Slerp(times, rotations)(t)."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError(f"rigidbatch.Slerp: `rotations` must be a rigidbatch.Rotation, not {type(rotations).__name__}")
        if rotations.single:
            raise ValueError("rigidbatch.Slerp: `rotations` must be a sequence of rotations")
        if len(rotations) < 2:
            raise ValueError("rigidbatch.Slerp: `rotations` must contain at least 2 rotations")
        times = np.asarray(times)
        if times.ndim != 1:
            raise ValueError(f"rigidbatch.Slerp: expected `times` to be 1 dimensional, got {times.ndim} dimensions")
        if times.shape[0] != len(rotations):
            raise ValueError(f"rigidbatch.Slerp: expected as many `times` as rotations, got {len(rotations)} rotations "
                             f"and {times.shape[0]} times")
        self.timedelta = np.diff(times)
        if np.any(self.timedelta <= 0):
            raise ValueError("rigidbatch.Slerp: `times` must be in strictly increasing order")
        self.times = times
        self.rotations = rotations
        self._q = rotations.as_quat()

    def __call__(self, times):
        t = np.asarray(times)
        if t.ndim > 1:
            raise ValueError("rigidbatch.Slerp: `times` must be at most 1-dimensional")
        single = t.ndim == 0
        t = np.atleast_1d(t)
        # Segment k holds (t_k, t_k+1]; the first key time belongs to segment 0.
        ind = np.searchsorted(self.times, t) - 1
        ind[t == self.times[0]] = 0
        if np.any((ind < 0) | (ind > len(self.times) - 2)):
            raise ValueError(f"rigidbatch.Slerp: interpolation times must be within the range "
                             f"[{self.times[0]}, {self.times[-1]}], both inclusive")
        alpha = ((t - self.times[ind]) / self.timedelta[ind]).astype(self._q.dtype)
        q0, q1 = self._q[ind], self._q[ind + 1]
        # Neighbours an exact half turn apart (q0 . q1 = 0) have two arcs of angle pi: the kernel
        # keeps q1 there, scipy (whose inverse negates w) takes -q1; -q1 here makes it scipy's arc.
        half = np.einsum("ij,ij->i", q0, q1) == 0
        q1[half] *= -1
        q = np.empty((len(t), 4), self._q.dtype)
        _rigidbatch.run("quat_slerp", [(q0, XYZW_PLANES), (q1, XYZW_PLANES), alpha], [(q, XYZW_PLANES)],
                        "rigidbatch.Slerp")
        return Rotation._of(q[:1] if single else q, single)
