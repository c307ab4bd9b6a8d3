"""rigidbatch for numpy: SIMD-batched rigid-body kernels over arrays in the layouts users hold.

Functions are named after the C++ library's (so3_exp, quat_mul, se3_transform_points, ...), one per
operation of operations(), generated from that list at import time. Rotation and Slerp are
scipy.spatial.transform's Rotation and Slerp over the same kernels; the module trajectory reads
and writes trajectory files as arrays and computes evo's APE and RPE. Dispatch: active_isa(),
available_isas(), compiled_isas(), force_isa(name), reset_isa(); threads: set_num_threads(n),
num_threads(). Conventions (twist = (v, w), pose = [[R, p], [0, 1]]) are the C++ library's;
quaternions are x y z w unless scalar_first=True.
"""

from . import _rigidbatch
from ._rigidbatch import (Chain, active_isa, available_isas, compiled_isas, force_isa, num_threads,
                          prismatic_joint, reset_isa, revolute_joint, screw_joint, set_num_threads)
from ._functions import operation_functions as _operation_functions, run
from ._composite import (chain_body_jacobian, chain_forward_kinematics, chain_joint_frames, chain_spatial_jacobian,
                         stream_body_velocity, stream_spatial_velocity)
from ._euler import euler_sequences
from .rotation import Rotation
from .slerp import Slerp
from . import trajectory


def operations():
    """Every operation of the library as a dict: entry, function (its C++ name, '' if none), family,
    arguments [(name, kind, planes, role)]."""
    return _rigidbatch.operations()


_generated = _operation_functions()
globals().update(_generated)

__all__ = sorted(["Chain", "Rotation", "Slerp", "active_isa", "available_isas", "compiled_isas", "force_isa",
                  "num_threads", "operations", "prismatic_joint", "reset_isa", "revolute_joint", "run",
                  "screw_joint", "set_num_threads", "stream_body_velocity", "stream_spatial_velocity",
                  "chain_forward_kinematics", "chain_spatial_jacobian", "chain_body_jacobian",
                  "chain_joint_frames",
                  "euler_sequences", "trajectory"] + list(_generated))
