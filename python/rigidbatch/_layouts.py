"""How each kind of rigidbatch/kinds.def is held in numpy.

A kind is K planes in the library (its component order fixed by the README's "Conventions"); a
numpy argument holds each object in its trailing dimensions, in the layout users already have. A
layout is those trailing dimensions and, where the order differs from the planes', the plane map:
plane k is component plane_map[k] of the trailing dimensions flattened in C order. The compiled
call turns that into one strided pointer per plane, so no layout here costs a copy.
"""

import re

# Pose planes (R row-major, then p) in a (4, 4) or (3, 4) matrix [[R, p], [0, 1]] flattened:
# entry (i, j) is component 4 i + j in both shapes.
POSE_PLANES = (0, 1, 2, 4, 5, 6, 8, 9, 10, 3, 7, 11)
# Quaternion planes w x y z from x y z w (scipy's, ROS's and TUM's order).
XYZW_PLANES = (3, 0, 1, 2)
# Translation + quaternion planes tx ty tz qw qx qy qz from tx ty tz qx qy qz qw (TUM's line order).
TQ_XYZW_PLANES = (0, 1, 2, 6, 3, 4, 5)

_FIXED = {
    "scalar": [((), None)],
    "vec3": [((3,), None)],
    "twist": [((6,), None)],
    "wrench": [((6,), None)],
    "screw": [((8,), None)],
    "rot3": [((3, 3), None)],
    "mat3": [((3, 3), None)],
    "pose": [((4, 4), POSE_PLANES), ((3, 4), POSE_PLANES)],
    "mat4": [((4, 4), None)],
    "adjoint": [((6, 6), None)],
    "mat6": [((6, 6), None)],
    "mat3x6": [((3, 6), None)],
}

DESCRIPTIONS = {
    "scalar": "one scalar per element",
    "vec3": "x y z",
    "twist": "v (3) then w (3)",
    "wrench": "f (3) then tau (3)",
    "screw": "pitch h, axis point q (3), unit axis u (3), magnitude M",
    "rot3": "rotation matrices",
    "mat3": "3x3 matrices",
    "pose": "[[R, p], [0, 0, 0, 1]] or its top three rows [R, p]",
    "mat4": "4x4 matrices",
    "adjoint": "6x6 adjoint matrices",
    "mat6": "6x6 matrices",
    "mat3x6": "3x6 matrices",
    "quat": "x y z w (scalar_first=True: w x y z)",
    "tq": "tx ty tz qx qy qz qw (scalar_first=True: tx ty tz qw qx qy qz)",
}


def layouts(kind, scalar_first=False, planes=None):
    """The accepted (trailing shape, plane map) pairs of `kind`; the first is the shape of new arrays.
    A kind this file does not know yet (a new row of kinds.def) is a flat (planes,) row."""
    if kind in _FIXED:
        return _FIXED[kind]
    if kind == "quat":
        return [((4,), None if scalar_first else XYZW_PLANES)]
    if kind == "tq":
        return [((7,), None if scalar_first else TQ_XYZW_PLANES)]
    m = re.fullmatch(r"(frames|contact_poses)_(\d+)", kind)
    if m:
        # n poses, pose i in planes 12 i .. 12 i + 11: entry (r, c) of pose i of an (n, 4, 4) or
        # (n, 3, 4) array.
        n = int(m.group(2))
        return [((n, rows, 4), tuple(4 * rows * i + c for i in range(n) for c in POSE_PLANES)) for rows in (4, 3)]
    m = re.fullmatch(r"contact_wrenches_(\d+)", kind)
    if m:
        return [((int(m.group(1)), 6), None)]
    m = re.fullmatch(r"(joints|jacobian|chain)_(\d+)", kind)
    if m:
        n = int(m.group(2))
        if m.group(1) == "joints":
            return [((n,), None)]
        if m.group(1) == "jacobian":
            # Column j (a twist) in planes 6 j .. 6 j + 5: entry (i, j) of a (6, n) array.
            return [((6, n), tuple(i * n + j for j in range(n) for i in range(6)))]
        return [((15 * n + 12,), None)]
    if planes is not None:
        return [((planes,) if planes > 1 else (), None)]
    raise ValueError(f"rigidbatch: no numpy layout for the kind '{kind}'")


def describe(kind):
    if re.fullmatch(r"frames_\d+", kind):
        return "joint frames, one pose per joint"
    if re.fullmatch(r"contact_poses_\d+", kind):
        return "contact frames in the object frame, one pose per contact"
    if re.fullmatch(r"contact_wrenches_\d+", kind):
        return "contact wrenches (f, tau), one per contact"
    m = re.fullmatch(r"(joints|jacobian)_(\d+)", kind)
    if m:
        return "joint values" if m.group(1) == "joints" else "Jacobians, column j a twist (v, w)"
    return DESCRIPTIONS.get(kind, kind)


def has_scalar_order(kind):
    """Whether scalar_first changes the layout of `kind`."""
    return kind in ("quat", "tq")
