#pragma once
// The quaternion and Euler-angle operations as the driver sees them.
#include "driver/op_shape.hpp"
#include "quat/algebra.hpp"
#include "quat/euler_axes.hpp"
#include "quat/euler_axes_quat.hpp"
#include "quat/euler_matrix.hpp"
#include "quat/euler_quat.hpp"
#include "quat/rotvec.hpp"
#include "quat/slerp.hpp"

namespace rigidbatch::detail {

struct quat_mul_op : op_shape<8, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_mul(in, in + 4, out); }
};
struct quat_conjugate_op : op_shape<4, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_conjugate(in, out); }
};
struct quat_normalize_op : op_shape<4, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_normalize(in, out); }
};
struct quat_rotate_op : op_shape<7, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_rotate(in, in + 4, out); }
};
// One quaternion (uniform) for every point.
struct quat_rotate_one_op : op_shape<3, 3, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* q, B* out) { quat_rotate(q, in, out); }
};
struct quat_to_rot3_op : op_shape<4, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_to_rot3(in, out); }
};
struct rot3_to_quat_op : op_shape<9, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { rot3_to_quat(in, out); }
};
struct quat_from_rotvec_op : op_shape<3, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_from_rotvec(in, out); }
};
struct quat_to_rotvec_op : op_shape<4, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_to_rotvec(in, out); }
};
// Inputs q0 (4), q1 (4), t (1).
struct quat_slerp_op : op_shape<9, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_slerp(in, in + 4, in[8], out); }
};
// One t (uniform) for every pair.
struct quat_slerp_one_t_op : op_shape<8, 4, 1> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* t, B* out) { quat_slerp(in, in + 4, t[0], out); }
};
struct euler_xyz_to_rot3_op : op_shape<3, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_xyz_to_rot3(in, out); }
};
struct rot3_to_euler_xyz_op : op_shape<9, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { rot3_to_euler_xyz(in, out); }
};
struct euler_zyx_to_rot3_op : op_shape<3, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_zyx_to_rot3(in, out); }
};
struct rot3_to_euler_zyx_op : op_shape<9, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { rot3_to_euler_zyx(in, out); }
};
struct euler_xyz_to_quat_op : op_shape<3, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_xyz_to_quat(in, out); }
};
struct quat_to_euler_xyz_op : op_shape<4, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_to_euler_xyz(in, out); }
};
struct euler_zyx_to_quat_op : op_shape<3, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_zyx_to_quat(in, out); }
};
struct quat_to_euler_zyx_op : op_shape<4, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_to_euler_zyx(in, out); }
};

// The other Euler sequences: one operation template each way, named per sequence for ops.def.
template <class Axes>
struct euler_axes_to_rot3_op : op_shape<3, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_axes_to_rot3<Axes>(in, out); }
};
template <class Axes>
struct rot3_to_euler_axes_op : op_shape<9, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { rot3_to_euler_axes<Axes>(in, out); }
};
template <class Axes>
struct euler_axes_to_quat_op : op_shape<3, 4> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { euler_axes_to_quat<Axes>(in, out); }
};
template <class Axes>
struct quat_to_euler_axes_op : op_shape<4, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { quat_to_euler_axes<Axes>(in, out); }
};
#define RB_EULER_SEQUENCE(name, a1, a2, a3)                                          \
  using euler_##name##_to_rot3_op = euler_axes_to_rot3_op<euler_axes<a1, a2, a3>>; \
  using rot3_to_euler_##name##_op = rot3_to_euler_axes_op<euler_axes<a1, a2, a3>>; \
  using euler_##name##_to_quat_op = euler_axes_to_quat_op<euler_axes<a1, a2, a3>>; \
  using quat_to_euler_##name##_op = quat_to_euler_axes_op<euler_axes<a1, a2, a3>>;
#include "rigidbatch/euler_sequences.def"
#undef RB_EULER_SEQUENCE

}  // namespace rigidbatch::detail
