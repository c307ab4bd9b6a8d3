#pragma once
// The tangent-space operations as the driver sees them: rotation vectors 3 planes, twists 6,
// rotations 9, poses 12, Jacobians 9 (3x3) or 36 (6x6), row-major.
#include "driver/op_shape.hpp"
#include "tangent/action.hpp"
#include "tangent/between.hpp"
#include "tangent/group_jacobians.hpp"
#include "tangent/plus_minus.hpp"
#include "tangent/se3_jacobians.hpp"
#include "tangent/so3_jacobians.hpp"
#include "tangent/whitening.hpp"

namespace rigidbatch::detail {

template <so3_jacobian_kind Kind>
struct so3_jacobian_op : op_shape<3, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_jacobian<Kind>(in, out); }
};
using so3_right_jacobian_op = so3_jacobian_op<so3_jacobian_kind::right>;
using so3_left_jacobian_op = so3_jacobian_op<so3_jacobian_kind::left>;
using so3_right_jacobian_inv_op = so3_jacobian_op<so3_jacobian_kind::right_inverse>;
using so3_left_jacobian_inv_op = so3_jacobian_op<so3_jacobian_kind::left_inverse>;

template <so3_jacobian_kind Kind>
struct se3_jacobian_op : op_shape<6, 36> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_jacobian<Kind>(in, out); }
};
using se3_right_jacobian_op = se3_jacobian_op<so3_jacobian_kind::right>;
using se3_left_jacobian_op = se3_jacobian_op<so3_jacobian_kind::left>;
using se3_right_jacobian_inv_op = se3_jacobian_op<so3_jacobian_kind::right_inverse>;
using se3_left_jacobian_inv_op = se3_jacobian_op<so3_jacobian_kind::left_inverse>;

// Plus and minus, with or without their Jacobians (the Jacobian planes follow the result's).
struct so3_rplus_op : op_shape<12, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_rplus(in, in + 9, out, static_cast<B*>(nullptr));
  }
};
struct so3_rplus_jacobians_op : op_shape<12, 27> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_rplus(in, in + 9, out, out + 9); }
};
struct so3_rminus_op : op_shape<18, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_rminus(in, in + 9, out, static_cast<B*>(nullptr));
  }
};
struct so3_rminus_jacobians_op : op_shape<18, 21> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_rminus(in, in + 9, out, out + 3); }
};
struct se3_rplus_op : op_shape<18, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_rplus(in, in + 12, out, static_cast<B*>(nullptr));
  }
};
struct se3_rplus_jacobians_op : op_shape<18, 84> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_rplus(in, in + 12, out, out + 12); }
};
struct se3_rminus_op : op_shape<24, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_rminus(in, in + 12, out, static_cast<B*>(nullptr));
  }
};
struct se3_rminus_jacobians_op : op_shape<24, 78> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_rminus(in, in + 12, out, out + 6); }
};

// Between factors: Z, Xi, Xj in; r, then J_i and J_j.
struct so3_between_residual_op : op_shape<27, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_between(in, in + 9, in + 18, out, static_cast<B*>(nullptr));
  }
};
struct so3_between_op : op_shape<27, 21> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_between(in, in + 9, in + 18, out, out + 3);
  }
};
struct se3_between_residual_op : op_shape<36, 6> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_between(in, in + 12, in + 24, out, static_cast<B*>(nullptr));
  }
};
struct se3_between_op : op_shape<36, 78> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_between(in, in + 12, in + 24, out, out + 6);
  }
};

// A point moved by a rotation or a pose, with its Jacobians: R (or g), p in; q, J_R (or J_g), J_p.
struct so3_apply_jacobians_op : op_shape<12, 21> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_apply_jacobians(in, in + 9, out, out + 3);
  }
};
struct se3_transform_points_jacobians_op : op_shape<15, 30> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_transform_point_jacobians(in, in + 12, out, out + 3);
  }
};

// Compose, inverse, exp and log with the Jacobian (planes after the value's).
struct so3_compose_jacobian_op : op_shape<18, 18> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_compose_jacobian(in, in + 9, out, out + 9);
  }
};
struct se3_compose_jacobian_op : op_shape<24, 48> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_compose_jacobian(in, in + 12, out, out + 12);
  }
};
struct so3_inverse_jacobian_op : op_shape<9, 18> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_inverse_jacobian(in, out, out + 9); }
};
struct se3_inverse_jacobian_op : op_shape<12, 48> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_inverse_jacobian(in, out, out + 12); }
};
struct so3_exp_jacobian_op : op_shape<3, 18> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_exp_jacobian(in, out, out + 9); }
};
struct se3_exp_jacobian_op : op_shape<6, 48> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_exp_jacobian(in, out, out + 12); }
};
struct so3_log_jacobian_op : op_shape<9, 12> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_log_jacobian(in, out, out + 3); }
};
struct se3_log_jacobian_op : op_shape<12, 42> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { se3_log_jacobian(in, out, out + 6); }
};

// Whitened between factors: Z, Xi, Xj, then L per factor (in) or for all (uniform); r, J_i, J_j.
struct so3_between_whitened_op : op_shape<36, 21> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    so3_between_whitened(in, in + 9, in + 18, in + 27, out, out + 3);
  }
};
struct so3_between_whitened_one_op : op_shape<27, 21, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* L, B* out) {
    so3_between_whitened(in, in + 9, in + 18, L, out, out + 3);
  }
};
struct se3_between_whitened_op : op_shape<72, 78> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    se3_between_whitened(in, in + 12, in + 24, in + 36, out, out + 6);
  }
};
struct se3_between_whitened_one_op : op_shape<36, 78, 36> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* L, B* out) {
    se3_between_whitened(in, in + 12, in + 24, L, out, out + 6);
  }
};

}  // namespace rigidbatch::detail
