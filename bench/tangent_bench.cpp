// Tangent-space rows: Jacobians, plus and minus, between residuals, beside the scalar reference
// run per element, which is what a user of Sophus or manif runs today (one small Eigen expression
// per factor). 16 Ki elements only and no traffic floors: the outputs are wide (a 6x6 Jacobian is
// 36 planes) and there are many operations; CI runs every row once.
#include <vector>

#include "rigidbatch/reference/tangent.hpp"
#include "rigidbatch/tangent.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

const std::vector<std::size_t> tangent_sizes = {16384};

template <class T, std::size_t N, std::size_t K>
void put_matrix(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, N, N>& M, std::size_t first = 0) {
  for (std::size_t k = 0; k < N * N; ++k) b(i, first + k) = M(k / N, k % N);
}

template <class T, std::size_t KI, std::size_t KO, class Kernel, class Ref>
void register_tangent_op(const char* name, std::function<soa_batch<T, KI>(std::size_t, std::uint64_t)> input,
                         Kernel kernel, Ref ref) {
  soa_op<T, KI, KO> op;
  op.name = name;
  op.make_input = std::move(input);
  op.rigidbatch = kernel;
  op.reference = [ref](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) ref(in, out, i);
  };
  op.sizes = tangent_sizes;
  op.floors = false;
  register_op(op);
}

template <class T>
void register_so3_jacobians() {
  auto phi = [](std::size_t n, std::uint64_t s) { return random_rotation_vectors<T>(n, s); };
  register_tangent_op<T, 3, 9>(
      "so3_right_jacobian", phi, [](const auto& in, auto& out) { so3_right_jacobian(in, out); },
      [](const auto& in, auto& out, std::size_t i) { put_matrix<T, 3>(out, i, reference::so3_right_jacobian<T>(vec3_at(in, i))); });
  register_tangent_op<T, 3, 9>(
      "so3_left_jacobian", phi, [](const auto& in, auto& out) { so3_left_jacobian(in, out); },
      [](const auto& in, auto& out, std::size_t i) { put_matrix<T, 3>(out, i, reference::so3_left_jacobian<T>(vec3_at(in, i))); });
  register_tangent_op<T, 3, 9>(
      "so3_right_jacobian_inv", phi, [](const auto& in, auto& out) { so3_right_jacobian_inv(in, out); },
      [](const auto& in, auto& out, std::size_t i) {
        put_matrix<T, 3>(out, i, reference::so3_right_jacobian_inv<T>(vec3_at(in, i)));
      });
  register_tangent_op<T, 3, 9>(
      "so3_left_jacobian_inv", phi, [](const auto& in, auto& out) { so3_left_jacobian_inv(in, out); },
      [](const auto& in, auto& out, std::size_t i) {
        put_matrix<T, 3>(out, i, reference::so3_left_jacobian_inv<T>(vec3_at(in, i)));
      });
}

template <class T>
void register_se3_jacobians() {
  auto xi = [](std::size_t n, std::uint64_t s) { return join(random_points<T>(n, s + 1), random_rotation_vectors<T>(n, s)); };
  auto x6 = [](const auto& in, std::size_t i) {
    Eigen::Matrix<T, 6, 1> x;
    for (int k = 0; k < 6; ++k) x(k) = in(i, k);
    return x;
  };
  register_tangent_op<T, 6, 36>(
      "se3_right_jacobian", xi, [](const auto& in, auto& out) { se3_right_jacobian(in, out); },
      [x6](const auto& in, auto& out, std::size_t i) { put_matrix<T, 6>(out, i, reference::se3_right_jacobian<T>(x6(in, i))); });
  register_tangent_op<T, 6, 36>(
      "se3_left_jacobian", xi, [](const auto& in, auto& out) { se3_left_jacobian(in, out); },
      [x6](const auto& in, auto& out, std::size_t i) { put_matrix<T, 6>(out, i, reference::se3_left_jacobian<T>(x6(in, i))); });
  register_tangent_op<T, 6, 36>(
      "se3_right_jacobian_inv", xi, [](const auto& in, auto& out) { se3_right_jacobian_inv(in, out); },
      [x6](const auto& in, auto& out, std::size_t i) {
        put_matrix<T, 6>(out, i, reference::se3_right_jacobian_inv<T>(x6(in, i)));
      });
  register_tangent_op<T, 6, 36>(
      "se3_left_jacobian_inv", xi, [](const auto& in, auto& out) { se3_left_jacobian_inv(in, out); },
      [x6](const auto& in, auto& out, std::size_t i) {
        put_matrix<T, 6>(out, i, reference::se3_left_jacobian_inv<T>(x6(in, i)));
      });
}

template <class T, std::size_t K>
reference::Pose<T> pose_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {mat3_at(b, i, first), vec3_at(b, i, first + 9)};
}
template <class T, std::size_t K>
void put_pose(soa_batch<T, K>& b, std::size_t i, const reference::Pose<T>& g, std::size_t first = 0) {
  put_matrix<T, 3>(b, i, g.R, first);
  for (int k = 0; k < 3; ++k) b(i, first + 9 + k) = g.p(k);
}
template <class T, int N, std::size_t K>
Eigen::Matrix<T, N, 1> vector_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  Eigen::Matrix<T, N, 1> x;
  for (int k = 0; k < N; ++k) x(k) = b(i, first + k);
  return x;
}
template <class T, int N, std::size_t K>
void put_vector(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, N, 1>& x, std::size_t first = 0) {
  for (int k = 0; k < N; ++k) b(i, first + k) = x(k);
}

// Factors as an optimiser sees them near convergence: random Z (t up to pi, |p| <= 10) and Xi, and
// Xj = Xi Z exp(e) with a small error e (|e| ~ 0.05), built in double.
template <class T>
soa_batch<T, 36> random_factors(std::size_t n, std::uint64_t seed) {
  const auto Z = join(random_rotations<double>(n, seed), random_points<double>(n, seed + 1));
  const auto Xi = join(random_rotations<double>(n, seed + 2), random_points<double>(n, seed + 3));
  const auto e = join(random_points<double>(n, seed + 4, 0.05), random_rotation_vectors<double>(n, seed + 5, 0.1));
  soa_batch<T, 36> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto xj = reference::se3_compose(reference::se3_compose(pose_at(Xi, i), pose_at(Z, i)),
                                           reference::se3_exp<double>(vector_at<double, 6>(e, i)));
    for (std::size_t k = 0; k < 12; ++k) out(i, k) = static_cast<T>(Z(i, k)), out(i, 12 + k) = static_cast<T>(Xi(i, k));
    for (int k = 0; k < 9; ++k) out(i, 24 + k) = static_cast<T>(xj.R(k / 3, k % 3));
    for (int k = 0; k < 3; ++k) out(i, 33 + k) = static_cast<T>(xj.p(k));
  }
  return out;
}

template <class T>
void register_plus_minus_between() {
  using V6 = Eigen::Matrix<T, 6, 1>;
  auto pose_tangent = [](std::size_t n, std::uint64_t s) {
    return join(join(random_rotations<T>(n, s), random_points<T>(n, s + 1)),
                join(random_points<T>(n, s + 2, 1), random_rotation_vectors<T>(n, s + 3)));
  };
  register_tangent_op<T, 18, 84>(
      "se3_rplus_jacobians", pose_tangent,
      [](const auto& in, auto& out) {
        se3_rplus(components<12>(in, 0), components<6>(in, 12), components<12>(out, 0), components<36>(out, 12),
                  components<36>(out, 48));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const V6 tau = vector_at<T, 6>(in, i, 12);
        put_pose(out, i, reference::se3_rplus<T>(pose_at(in, i), tau));
        put_matrix<T, 6>(out, i, reference::se3_rplus_jacobian_x<T>(tau), 12);
        put_matrix<T, 6>(out, i, reference::se3_right_jacobian<T>(tau), 48);
      });
  auto factors = [](std::size_t n, std::uint64_t s) { return random_factors<T>(n, s); };
  register_tangent_op<T, 36, 78>(
      "se3_between", factors,
      [](const auto& in, auto& out) {
        se3_between(components<12>(in, 0), components<12>(in, 12), components<12>(in, 24), components<6>(out, 0),
                    components<36>(out, 6), components<36>(out, 42));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const auto f = reference::se3_between<T>(pose_at(in, i), pose_at(in, i, 12), pose_at(in, i, 24));
        put_vector<T, 6>(out, i, f.r);
        put_matrix<T, 6>(out, i, f.J_i, 6);
        put_matrix<T, 6>(out, i, f.J_j, 42);
      });
}

// The other plus, minus and between rows, each checked against the reference before timing.
template <class T>
void register_remaining_tangent_ops() {
  using V6 = Eigen::Matrix<T, 6, 1>;
  auto rot_tangent = [](std::size_t n, std::uint64_t s) { return join(random_rotations<T>(n, s), random_rotation_vectors<T>(n, s + 1)); };
  register_tangent_op<T, 12, 9>(
      "so3_rplus", rot_tangent, [](const auto& in, auto& out) { so3_rplus(components<9>(in, 0), components<3>(in, 9), out); },
      [](const auto& in, auto& out, std::size_t i) { put_matrix<T, 3>(out, i, reference::so3_rplus<T>(mat3_at(in, i), vec3_at(in, i, 9))); });
  register_tangent_op<T, 12, 27>(
      "so3_rplus_jacobians", rot_tangent,
      [](const auto& in, auto& out) {
        so3_rplus(components<9>(in, 0), components<3>(in, 9), components<9>(out, 0), components<9>(out, 9), components<9>(out, 18));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const V3<T> tau = vec3_at(in, i, 9);
        put_matrix<T, 3>(out, i, reference::so3_rplus<T>(mat3_at(in, i), tau));
        put_matrix<T, 3>(out, i, reference::so3_rplus_jacobian_x<T>(tau), 9);
        put_matrix<T, 3>(out, i, reference::so3_right_jacobian<T>(tau), 18);
      });
  auto two_rot = [](std::size_t n, std::uint64_t s) { return join(random_rotations<T>(n, s), random_rotations<T>(n, s + 1)); };
  register_tangent_op<T, 18, 3>(
      "so3_rminus", two_rot, [](const auto& in, auto& out) { so3_rminus(components<9>(in, 0), components<9>(in, 9), out); },
      [](const auto& in, auto& out, std::size_t i) { put_vec3(out, i, V3<T>(reference::so3_rminus<T>(mat3_at(in, i), mat3_at(in, i, 9)))); });
  register_tangent_op<T, 18, 21>(
      "so3_rminus_jacobians", two_rot,
      [](const auto& in, auto& out) {
        so3_rminus(components<9>(in, 0), components<9>(in, 9), components<3>(out, 0), components<9>(out, 3), components<9>(out, 12));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const V3<T> tau = reference::so3_rminus<T>(mat3_at(in, i), mat3_at(in, i, 9));
        put_vec3(out, i, tau);
        put_matrix<T, 3>(out, i, reference::so3_right_jacobian_inv<T>(tau), 3);
        put_matrix<T, 3>(out, i, M3<T>(-reference::so3_left_jacobian_inv<T>(tau)), 12);
      });
  auto pose_tangent = [](std::size_t n, std::uint64_t s) {
    return join(join(random_rotations<T>(n, s), random_points<T>(n, s + 1)),
                join(random_points<T>(n, s + 2, 1), random_rotation_vectors<T>(n, s + 3)));
  };
  register_tangent_op<T, 18, 12>(
      "se3_rplus", pose_tangent, [](const auto& in, auto& out) { se3_rplus(components<12>(in, 0), components<6>(in, 12), out); },
      [](const auto& in, auto& out, std::size_t i) { put_pose(out, i, reference::se3_rplus<T>(pose_at(in, i), vector_at<T, 6>(in, i, 12))); });
  auto two_poses = [](std::size_t n, std::uint64_t s) {
    return join(join(random_rotations<T>(n, s), random_points<T>(n, s + 1)), join(random_rotations<T>(n, s + 2), random_points<T>(n, s + 3)));
  };
  register_tangent_op<T, 24, 6>(
      "se3_rminus", two_poses, [](const auto& in, auto& out) { se3_rminus(components<12>(in, 0), components<12>(in, 12), out); },
      [](const auto& in, auto& out, std::size_t i) { put_vector<T, 6>(out, i, V6(reference::se3_rminus<T>(pose_at(in, i), pose_at(in, i, 12)))); });
  register_tangent_op<T, 24, 78>(
      "se3_rminus_jacobians", two_poses,
      [](const auto& in, auto& out) {
        se3_rminus(components<12>(in, 0), components<12>(in, 12), components<6>(out, 0), components<36>(out, 6),
                   components<36>(out, 42));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const V6 tau = reference::se3_rminus<T>(pose_at(in, i), pose_at(in, i, 12));
        put_vector<T, 6>(out, i, tau);
        put_matrix<T, 6>(out, i, reference::se3_right_jacobian_inv<T>(tau), 6);
        put_matrix<T, 6>(out, i, Eigen::Matrix<T, 6, 6>(-reference::se3_left_jacobian_inv<T>(tau)), 42);
      });
  auto factors = [](std::size_t n, std::uint64_t s) { return random_factors<T>(n, s); };
  register_tangent_op<T, 36, 6>(
      "se3_between_residual", factors,
      [](const auto& in, auto& out) { se3_between(components<12>(in, 0), components<12>(in, 12), components<12>(in, 24), out); },
      [](const auto& in, auto& out, std::size_t i) {
        put_vector<T, 6>(out, i, reference::se3_between<T>(pose_at(in, i), pose_at(in, i, 12), pose_at(in, i, 24)).r);
      });
  // The rotations of the same factors: planes 0-8, 12-20 and 24-32.
  auto rot_factors = [](std::size_t n, std::uint64_t s) {
    const auto f = random_factors<T>(n, s);
    soa_batch<T, 27> r(n);
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 9; ++k) std::copy(f.plane(12 * j + k), f.plane(12 * j + k) + n, r.plane(9 * j + k));
    return r;
  };
  register_tangent_op<T, 27, 3>(
      "so3_between_residual", rot_factors,
      [](const auto& in, auto& out) { so3_between(components<9>(in, 0), components<9>(in, 9), components<9>(in, 18), out); },
      [](const auto& in, auto& out, std::size_t i) {
        put_vec3(out, i, V3<T>(reference::so3_between<T>(mat3_at(in, i), mat3_at(in, i, 9), mat3_at(in, i, 18)).r));
      });
  register_tangent_op<T, 27, 21>(
      "so3_between", rot_factors,
      [](const auto& in, auto& out) {
        so3_between(components<9>(in, 0), components<9>(in, 9), components<9>(in, 18), components<3>(out, 0),
                    components<9>(out, 3), components<9>(out, 12));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const auto f = reference::so3_between<T>(mat3_at(in, i), mat3_at(in, i, 9), mat3_at(in, i, 18));
        put_vec3(out, i, V3<T>(f.r));
        put_matrix<T, 3>(out, i, f.J_i, 3);
        put_matrix<T, 3>(out, i, f.J_j, 12);
      });
}

// Acting on a point, compose, inverse, exp and log with their Jacobians (fused), and whitened
// between factors: the reference loop evaluates the value and the Jacobian's closed form.
template <class T>
void register_group_jacobians() {
  using V6 = Eigen::Matrix<T, 6, 1>;
  using M6 = Eigen::Matrix<T, 6, 6>;
  auto rot_point = [](std::size_t n, std::uint64_t s) { return join(random_rotations<T>(n, s), random_points<T>(n, s + 1)); };
  register_tangent_op<T, 12, 21>(
      "so3_apply_jacobians", rot_point,
      [](const auto& in, auto& out) {
        so3_apply(components<9>(in, 0), components<3>(in, 9), components<3>(out, 0), components<9>(out, 3), components<9>(out, 12));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const M3<T> R = mat3_at(in, i);
        const V3<T> p = vec3_at(in, i, 9);
        put_vec3(out, i, V3<T>(R * p));
        put_matrix<T, 3>(out, i, reference::so3_apply_jacobian_r<T>(R, p), 3);
        put_matrix<T, 3>(out, i, R, 12);
      });
  auto pose_point = [](std::size_t n, std::uint64_t s) {
    return join(join(random_rotations<T>(n, s), random_points<T>(n, s + 1)), random_points<T>(n, s + 2));
  };
  register_tangent_op<T, 15, 30>(
      "se3_transform_points_jacobians", pose_point,
      [](const auto& in, auto& out) {
        se3_transform_points(components<12>(in, 0), components<3>(in, 12), components<3>(out, 0), components<18>(out, 3),
                             components<9>(out, 21));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const auto g = pose_at(in, i);
        const V3<T> p = vec3_at(in, i, 12);
        put_vec3(out, i, V3<T>(g.R * p + g.p));
        const Eigen::Matrix<T, 3, 6> J = reference::se3_transform_jacobian_g<T>(g, p);
        for (int k = 0; k < 18; ++k) out(i, 3 + k) = J(k / 6, k % 6);
        put_matrix<T, 3>(out, i, g.R, 21);
      });
  auto two_rot = [](std::size_t n, std::uint64_t s) { return join(random_rotations<T>(n, s), random_rotations<T>(n, s + 1)); };
  register_tangent_op<T, 18, 18>(
      "so3_compose_jacobian", two_rot,
      [](const auto& in, auto& out) {
        so3_compose(components<9>(in, 0), components<9>(in, 9), components<9>(out, 0), components<9>(out, 9));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const M3<T> B = mat3_at(in, i, 9);
        put_matrix<T, 3>(out, i, M3<T>(mat3_at(in, i) * B));
        put_matrix<T, 3>(out, i, reference::so3_compose_jacobian_a<T>(B), 9);
      });
  auto two_poses = [](std::size_t n, std::uint64_t s) {
    return join(join(random_rotations<T>(n, s), random_points<T>(n, s + 1)), join(random_rotations<T>(n, s + 2), random_points<T>(n, s + 3)));
  };
  register_tangent_op<T, 24, 48>(
      "se3_compose_jacobian", two_poses,
      [](const auto& in, auto& out) {
        se3_compose(components<12>(in, 0), components<12>(in, 12), components<12>(out, 0), components<36>(out, 12));
      },
      [](const auto& in, auto& out, std::size_t i) {
        const auto b = pose_at(in, i, 12);
        put_pose(out, i, reference::se3_compose<T>(pose_at(in, i), b));
        put_matrix<T, 6>(out, i, reference::se3_compose_jacobian_a<T>(b), 12);
      });
  auto rot = [](std::size_t n, std::uint64_t s) { return random_rotations<T>(n, s); };
  register_tangent_op<T, 9, 18>(
      "so3_inverse_jacobian", rot, [](const auto& in, auto& out) { so3_inverse(in, components<9>(out, 0), components<9>(out, 9)); },
      [](const auto& in, auto& out, std::size_t i) {
        const M3<T> R = mat3_at(in, i);
        put_matrix<T, 3>(out, i, M3<T>(R.transpose()));
        put_matrix<T, 3>(out, i, reference::so3_inverse_jacobian<T>(R), 9);
      });
  auto poses = [](std::size_t n, std::uint64_t s) { return join(random_rotations<T>(n, s), random_points<T>(n, s + 1)); };
  register_tangent_op<T, 12, 48>(
      "se3_inverse_jacobian", poses, [](const auto& in, auto& out) { se3_inverse(in, components<12>(out, 0), components<36>(out, 12)); },
      [](const auto& in, auto& out, std::size_t i) {
        const auto g = pose_at(in, i);
        put_pose(out, i, reference::se3_inverse<T>(g));
        put_matrix<T, 6>(out, i, reference::se3_inverse_jacobian<T>(g), 12);
      });
  auto phi = [](std::size_t n, std::uint64_t s) { return random_rotation_vectors<T>(n, s); };
  register_tangent_op<T, 3, 18>(
      "so3_exp_jacobian", phi, [](const auto& in, auto& out) { so3_exp(in, components<9>(out, 0), components<9>(out, 9)); },
      [](const auto& in, auto& out, std::size_t i) {
        const V3<T> p = vec3_at(in, i);
        put_matrix<T, 3>(out, i, M3<T>(reference::so3_exp<T>(p)));
        put_matrix<T, 3>(out, i, reference::so3_right_jacobian<T>(p), 9);
      });
  auto xi = [](std::size_t n, std::uint64_t s) { return join(random_points<T>(n, s + 1), random_rotation_vectors<T>(n, s)); };
  register_tangent_op<T, 6, 48>(
      "se3_exp_jacobian", xi, [](const auto& in, auto& out) { se3_exp(in, components<12>(out, 0), components<36>(out, 12)); },
      [](const auto& in, auto& out, std::size_t i) {
        const V6 x = vector_at<T, 6>(in, i);
        put_pose(out, i, reference::se3_exp<T>(x));
        put_matrix<T, 6>(out, i, reference::se3_right_jacobian<T>(x), 12);
      });
  register_tangent_op<T, 9, 12>(
      "so3_log_jacobian", rot, [](const auto& in, auto& out) { so3_log(in, components<3>(out, 0), components<9>(out, 3)); },
      [](const auto& in, auto& out, std::size_t i) {
        const V3<T> p = reference::so3_log<T>(mat3_at(in, i));
        put_vec3(out, i, p);
        put_matrix<T, 3>(out, i, reference::so3_right_jacobian_inv<T>(p), 3);
      });
  register_tangent_op<T, 12, 42>(
      "se3_log_jacobian", poses, [](const auto& in, auto& out) { se3_log(in, components<6>(out, 0), components<36>(out, 6)); },
      [](const auto& in, auto& out, std::size_t i) {
        const V6 x = reference::se3_log<T>(pose_at(in, i));
        put_vector<T, 6>(out, i, x);
        put_matrix<T, 6>(out, i, reference::se3_right_jacobian_inv<T>(x), 6);
      });

  // Whitened factors: the factors of the between rows, then an upper-triangular L per factor
  // (diagonal 1..2, above it 0.1); the shared rows use the first factor's L for all.
  auto whitened = [](std::size_t n, std::uint64_t s) {
    const auto f = random_factors<T>(n, s);
    soa_batch<T, 72> out(n);
    for (std::size_t k = 0; k < 36; ++k) std::copy(f.plane(k), f.plane(k) + n, out.plane(k));
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) out(i, 36 + 6 * a + b) = a == b ? T(1 + (i % 7) / T(7)) : a < b ? T(0.1) : T(0);
    return out;
  };
  auto whiten_ref = [](const auto& in, auto& out, std::size_t i, const M6& L) {
    const auto f = reference::se3_between<T>(pose_at(in, i), pose_at(in, i, 12), pose_at(in, i, 24));
    put_vector<T, 6>(out, i, V6(L * f.r));
    put_matrix<T, 6>(out, i, M6(L * f.J_i), 6);
    put_matrix<T, 6>(out, i, M6(L * f.J_j), 42);
  };
  auto L_at = [](const auto& in, std::size_t i) {
    M6 L;
    for (int k = 0; k < 36; ++k) L(k / 6, k % 6) = in(i, 36 + k);
    return L;
  };
  register_tangent_op<T, 72, 78>(
      "se3_between_whitened", whitened,
      [](const auto& in, auto& out) {
        se3_between_whitened(components<12>(in, 0), components<12>(in, 12), components<12>(in, 24), components<36>(in, 36),
                             components<6>(out, 0), components<36>(out, 6), components<36>(out, 42));
      },
      [=](const auto& in, auto& out, std::size_t i) { whiten_ref(in, out, i, L_at(in, i)); });
  register_tangent_op<T, 72, 78>(
      "se3_between_whitened_one", whitened,
      [](const auto& in, auto& out) {
        T L[36];
        for (std::size_t k = 0; k < 36; ++k) L[k] = in(0, 36 + k);
        se3_between_whitened(components<12>(in, 0), components<12>(in, 12), components<12>(in, 24), L, components<6>(out, 0),
                             components<36>(out, 6), components<36>(out, 42));
      },
      [=](const auto& in, auto& out, std::size_t i) { whiten_ref(in, out, i, L_at(in, 0)); });
  // SO(3): the rotations of the same factors and the rotation block of L.
  auto whitened3 = [](std::size_t n, std::uint64_t s) {
    const auto f = random_factors<T>(n, s);
    soa_batch<T, 36> out(n);
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 9; ++k) std::copy(f.plane(12 * j + k), f.plane(12 * j + k) + n, out.plane(9 * j + k));
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) out(i, 27 + 3 * a + b) = a == b ? T(1 + (i % 7) / T(7)) : a < b ? T(0.1) : T(0);
    return out;
  };
  auto whiten3_ref = [](const auto& in, auto& out, std::size_t i, std::size_t l) {
    M3<T> L;
    for (int k = 0; k < 9; ++k) L(k / 3, k % 3) = in(l, 27 + k);
    const auto f = reference::so3_between<T>(mat3_at(in, i), mat3_at(in, i, 9), mat3_at(in, i, 18));
    put_vec3(out, i, V3<T>(L * f.r));
    put_matrix<T, 3>(out, i, M3<T>(L * f.J_i), 3);
    put_matrix<T, 3>(out, i, M3<T>(L * f.J_j), 12);
  };
  register_tangent_op<T, 36, 21>(
      "so3_between_whitened", whitened3,
      [](const auto& in, auto& out) {
        so3_between_whitened(components<9>(in, 0), components<9>(in, 9), components<9>(in, 18), components<9>(in, 27),
                             components<3>(out, 0), components<9>(out, 3), components<9>(out, 12));
      },
      [=](const auto& in, auto& out, std::size_t i) { whiten3_ref(in, out, i, i); });
  register_tangent_op<T, 36, 21>(
      "so3_between_whitened_one", whitened3,
      [](const auto& in, auto& out) {
        T L[9];
        for (std::size_t k = 0; k < 9; ++k) L[k] = in(0, 27 + k);
        so3_between_whitened(components<9>(in, 0), components<9>(in, 9), components<9>(in, 18), L, components<3>(out, 0),
                             components<9>(out, 3), components<9>(out, 12));
      },
      [=](const auto& in, auto& out, std::size_t i) { whiten3_ref(in, out, i, 0); });
}

}  // namespace

RIGIDBATCH_BENCHMARKS(tangent) {
  register_so3_jacobians<float>();
  register_so3_jacobians<double>();
  register_se3_jacobians<float>();
  register_se3_jacobians<double>();
  register_plus_minus_between<float>();
  register_plus_minus_between<double>();
  register_remaining_tangent_ops<float>();
  register_remaining_tangent_ops<double>();
  register_group_jacobians<float>();
  register_group_jacobians<double>();
}

}  // namespace rigidbatch::bench
