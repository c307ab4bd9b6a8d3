#pragma once
// The SE(3) operations as the driver sees them. Poses are 12 planes (R row-major, then p), twists
// and wrenches 6, points 3; "_one" operations take one pose (or one t) for the whole batch as
// uniforms.
#include "driver/op_shape.hpp"
#include "se3/adjoint.hpp"
#include "se3/compose.hpp"
#include "se3/exp.hpp"
#include "se3/interpolate.hpp"
#include "se3/pose_quat.hpp"

namespace rigidbatch::detail {

struct se3_exp_op : op_shape<6, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_exp(in, out); }
};
struct se3_log_op : op_shape<12, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_log(in, out); }
};
struct se3_compose_op : op_shape<24, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_compose(in, in + 12, out); }
};
struct se3_inverse_op : op_shape<12, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_inverse(in, out); }
};
struct se3_relative_op : op_shape<24, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_relative(in, in + 12, out); }
};
// Inputs a (12), b (12), t (1).
struct se3_interpolate_op : op_shape<25, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_interpolate(in, in + 12, in[24], out);
  }
};
// One t (uniform) for every pair.
struct se3_interpolate_one_op : op_shape<24, 12, 1> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* t, B* out) {
    se3_interpolate(in, in + 12, t[0], out);
  }
};
// Inputs g (12), point (3).
struct se3_transform_points_op : op_shape<15, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_transform_point(in, in + 12, out);
  }
};
// One pose (12 uniforms) for a whole cloud.
struct se3_transform_points_one_op : op_shape<3, 3, 12>, affine_xyz {
  template <class B> RB_KERNEL static void apply(const B* in, const B* g, B* out) {
    se3_transform_point(g, in, out);
  }
};
struct se3_adjoint_op : op_shape<12, 36> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_adjoint(in, out); }
};
// Inputs g (12), twist or wrench (6).
struct se3_adjoint_apply_op : op_shape<18, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_adjoint_apply(in, in + 12, out);
  }
};
struct se3_adjoint_inverse_apply_op : op_shape<18, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_adjoint_inverse_apply(in, in + 12, out);
  }
};
struct se3_coadjoint_apply_op : op_shape<18, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_coadjoint_apply(in, in + 12, out);
  }
};
// Inputs t (3), q (4, w first); output the pose.
struct pose_from_translation_quat_op : op_shape<7, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    pose_from_translation_quat(in, in + 3, out);
  }
};
// Outputs t (3), q (4).
struct pose_to_translation_quat_op : op_shape<12, 7> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    pose_to_translation_quat(in, out, out + 3);
  }
};

}  // namespace rigidbatch::detail
