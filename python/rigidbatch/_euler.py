"""Euler-angle sequences in scipy's names, mapped onto the library's operations.

scipy names a sequence by its three axes: upper case intrinsic ('XYZ': about the body axes, R =
Rx(a) Ry(b) Rz(c)), lower case extrinsic ('xyz': about the fixed axes, R = Rz(c) Ry(b) Rx(a)). The
library's operations euler_<axes>_to_quat, quat_to_euler_<axes> (and the _rot3 forms) are
intrinsic, R = R_a1(t1) R_a2(t2) R_a3(t3), so 'XYZ' is "xyz" and an extrinsic sequence is the
intrinsic one of reversed axes with its angles reversed, which costs nothing: the angle planes are
taken in reverse order. Sequences are picked up from the operation list: a new
euler_<axes>_to_quat row makes its two scipy names available without a change here.
"""

from itertools import combinations

from . import _rigidbatch

AXIS_SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
REVERSED = (2, 1, 0)


def _entries():
    return {op["entry"] for op in _rigidbatch.operations()}


def compiled_axes(direction):
    """The axes whose operation exists: direction 'to_quat' (euler_<axes>_to_quat) or 'from_quat'
    (quat_to_euler_<axes>)."""
    entries = _entries()
    pattern = "euler_{}_to_quat" if direction == "to_quat" else "quat_to_euler_{}"
    return [a for a in AXIS_SEQUENCES if pattern.format(a) in entries]


def euler_sequences():
    """scipy sequence names this build converts both ways, intrinsic (upper case) and extrinsic."""
    both = set(compiled_axes("to_quat")) & set(compiled_axes("from_quat"))
    return sorted([a.upper() for a in both] + [a[::-1] for a in both])


def parse(seq, lengths=(3,)):
    """(intrinsic axes, reversed) for a scipy sequence name; ValueError for a malformed one."""
    if not isinstance(seq, str) or len(seq) not in lengths:
        raise ValueError(f"rigidbatch.Rotation: expected `seq` to be a string of {' or '.join(map(str, lengths))} "
                         f"axes, got {seq!r}")
    if not (set(seq) <= set("xyz") or set(seq) <= set("XYZ")):
        raise ValueError(f"rigidbatch.Rotation: expected the axes of `seq` to be all from 'xyz' (extrinsic) or all "
                         f"from 'XYZ' (intrinsic), got {seq!r}")
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError(f"rigidbatch.Rotation: expected consecutive axes of `seq` to differ, got {seq!r}")
    if seq.isupper():
        return seq.lower(), False
    return seq[::-1], True


def operation(axes, direction, seq):
    """The entry converting `axes` in `direction`, or NotImplementedError naming what is compiled."""
    if axes not in compiled_axes(direction):
        raise NotImplementedError(
            f"rigidbatch.Rotation: the Euler sequence {seq!r} (intrinsic '{axes}') is not compiled into this build; "
            f"available: {', '.join(euler_sequences()) or 'none'}")
    return f"euler_{axes}_to_quat" if direction == "to_quat" else f"quat_to_euler_{axes}"


def padded(axes):
    """For a sequence of one or two intrinsic axes: (compiled three-axis sequence, positions of the
    given angles in it), the other angles being 0; None if no compiled sequence contains them."""
    for full in compiled_axes("to_quat"):
        for positions in combinations(range(3), len(axes)):
            if all(full[p] == a for p, a in zip(positions, axes)):
                return full, positions
    return None
