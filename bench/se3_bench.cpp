// SE(3) rows: exp, log, compose, inverse, relative, interpolate, point transforms and adjoints,
// beside the scalar reference and, where Eigen has the operation, the Isometry3 loop a user would
// write (AoS std::vector<Eigen::Isometry3>, Matrix3X clouds).
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "rigidbatch/adjoint.hpp"
#include "rigidbatch/pose_layout.hpp"
#include "rigidbatch/reference/se3.hpp"
#include "rigidbatch/se3.hpp"
#include "support/aos_loop.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/native_peer.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

template <class T> using V6 = Eigen::Matrix<T, 6, 1>;
template <class T> using Iso = Eigen::Transform<T, 3, Eigen::Isometry>;
template <class T> using Pose = reference::Pose<T>;

template <class T, std::size_t K>
Pose<T> pose_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {mat3_at(b, i, first), vec3_at(b, i, first + 9)};
}
template <class T, std::size_t K>
Iso<T> iso_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  Iso<T> g = Iso<T>::Identity();
  g.linear() = mat3_at(b, i, first);
  g.translation() = vec3_at(b, i, first + 9);
  return g;
}
template <class T, std::size_t K>
V6<T> vec6_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  V6<T> x;
  for (int k = 0; k < 6; ++k) x(k) = b(i, first + k);
  return x;
}
template <class T, std::size_t K>
void put_pose(soa_batch<T, K>& b, std::size_t i, const Pose<T>& g) {
  for (int k = 0; k < 9; ++k) b(i, k) = g.R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) b(i, 9 + k) = g.p(k);
}
template <class T, std::size_t K>
void put_iso(soa_batch<T, K>& b, std::size_t i, const Iso<T>& g) {
  put_pose(b, i, Pose<T>{g.linear(), g.translation()});
}
template <class T, std::size_t K>
void put_vec6(soa_batch<T, K>& b, std::size_t i, const V6<T>& x) {
  for (int k = 0; k < 6; ++k) b(i, k) = x(k);
}

// Peers compiled per ISA on arrays of Isometry3 (16 scalars, column-major) and of translation +
// quaternion poses (Eigen's x y z w, then t: 7 scalars), bench/native/peers_isa.cpp.
template <class T, std::size_t KI>
void pack_iso(const soa_batch<T, KI>& in, std::size_t i, std::size_t first, T* m) {
  const Iso<T> g = iso_at(in, i, first);
  std::copy(g.data(), g.data() + 16, m);
}
template <class T, std::size_t KO>
void unpack_iso(const T* m, std::size_t i, soa_batch<T, KO>& out) {
  Iso<T> g;
  std::copy(m, m + 16, g.data());
  put_iso(out, i, g);
}
template <class T, std::size_t KI>
void pack_tq(const soa_batch<T, KI>& in, std::size_t i, std::size_t first, T* m) {
  const Eigen::Quaternion<T> q(mat3_at(in, i, first));
  std::copy(q.coeffs().data(), q.coeffs().data() + 4, m);
  const V3<T> t = vec3_at(in, i, first + 9);
  std::copy(t.data(), t.data() + 3, m + 4);
}
template <class T, std::size_t KO>
void unpack_tq(const T* m, std::size_t i, soa_batch<T, KO>& out) {
  put_pose(out, i, Pose<T>{Eigen::Map<const Eigen::Quaternion<T>>(m).toRotationMatrix(), V3<T>(m[4], m[5], m[6])});
}
template <class T, std::size_t KI, std::size_t KO>
native_peer<T, KI, KO> iso_peer(std::size_t poses_in) {
  return buffer_peer<T, KI, KO>(
      "eigen_native", std::vector<std::size_t>(poses_in, 16), 16,
      [poses_in](const soa_batch<T, KI>& in, std::size_t i, T* const* b) {
        for (std::size_t k = 0; k < poses_in; ++k) pack_iso(in, i, 12 * k, b[k]);
      },
      unpack_iso<T, KO>);
}

// Planes [first, first + K2) of a batch as a writable view.
template <std::size_t K2, class T, std::size_t K>
soa_view<T, K2> planes_of(soa_batch<T, K>& b, std::size_t first) {
  soa_view<T, K2> v;
  for (std::size_t k = 0; k < K2; ++k) v.plane[k] = b.plane(first + k);
  v.size = b.size();
  return v;
}

template <class T>
soa_batch<T, 12> random_poses(std::size_t n, std::uint64_t seed) {
  return join(random_rotations<T>(n, seed), random_points<T>(n, seed + 1));
}
template <class T>
soa_batch<T, 6> random_twists(std::size_t n, std::uint64_t seed) {
  return join(random_points<T>(n, seed + 1), random_rotation_vectors<T>(n, seed));
}

template <class T, std::size_t KI, std::size_t KO, class Ref>
void per_element_reference(soa_op<T, KI, KO>& op, Ref ref) {
  op.reference = [ref](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) ref(in, out, i);
  };
}

template <class T>
void register_group_ops() {
  soa_op<T, 6, 12> exp;
  exp.name = "se3_exp";
  exp.make_input = [](std::size_t n, std::uint64_t s) { return random_twists<T>(n, s); };
  exp.rigidbatch = [](const auto& in, auto& out) { se3_exp(in, out); };
  per_element_reference(exp, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_exp<T>(vec6_at(in, i)));
  });
  register_op(exp);

  soa_op<T, 12, 6> log;
  log.name = "se3_log";
  log.make_input = [](std::size_t n, std::uint64_t s) { return random_poses<T>(n, s); };
  log.rigidbatch = [](const auto& in, auto& out) { se3_log(in, out); };
  per_element_reference(log, [](const auto& in, auto& out, std::size_t i) {
    put_vec6(out, i, reference::se3_log<T>(pose_at(in, i)));
  });
  register_op(log);

  auto two_poses = [](std::size_t n, std::uint64_t s) { return join(random_poses<T>(n, s), random_poses<T>(n, s + 7)); };
  auto iso_pairs = [](const soa_batch<T, 24>& in) {
    std::vector<std::pair<Iso<T>, Iso<T>>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = {iso_at(in, i), iso_at(in, i, 12)};
    return v;
  };
  auto store_iso = [](auto& out, std::size_t i, const Iso<T>& g) { put_iso(out, i, g); };

  soa_op<T, 24, 12> compose;
  compose.name = "se3_compose";
  compose.make_input = two_poses;
  compose.rigidbatch = [](const auto& in, auto& out) { se3_compose(components<12>(in, 0), components<12>(in, 12), out); };
  per_element_reference(compose, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_compose<T>(pose_at(in, i), pose_at(in, i, 12)));
  });
  compose.eigen = [=](const auto& in) {
    return aos_loop<T, 12, std::pair<Iso<T>, Iso<T>>, Iso<T>>(
        iso_pairs(in), [](const std::pair<Iso<T>, Iso<T>>& x) { return Iso<T>(x.first * x.second); }, store_iso);
  };
  compose.native = {soa_loop<T, 24, 12>(), iso_peer<T, 24, 12>(2),
                    buffer_peer<T, 24, 12>(
                        "eigen_native_tq", {7, 7}, 7,
                        [](const soa_batch<T, 24>& in, std::size_t i, T* const* b) {
                          pack_tq(in, i, 0, b[0]);
                          pack_tq(in, i, 12, b[1]);
                        },
                        unpack_tq<T, 12>)};
  register_op(compose);

  soa_op<T, 24, 12> relative;
  relative.name = "se3_relative";
  relative.make_input = two_poses;
  relative.rigidbatch = [](const auto& in, auto& out) { se3_relative(components<12>(in, 0), components<12>(in, 12), out); };
  per_element_reference(relative, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_relative<T>(pose_at(in, i), pose_at(in, i, 12)));
  });
  relative.eigen = [=](const auto& in) {
    return aos_loop<T, 12, std::pair<Iso<T>, Iso<T>>, Iso<T>>(
        iso_pairs(in),
        [](const std::pair<Iso<T>, Iso<T>>& x) { return Iso<T>(x.first.inverse(Eigen::Isometry) * x.second); },
        store_iso);
  };
  relative.native = {soa_loop<T, 24, 12>(), iso_peer<T, 24, 12>(2)};
  register_op(relative);

  soa_op<T, 12, 12> inverse;
  inverse.name = "se3_inverse";
  inverse.make_input = [](std::size_t n, std::uint64_t s) { return random_poses<T>(n, s); };
  inverse.rigidbatch = [](const auto& in, auto& out) { se3_inverse(in, out); };
  per_element_reference(inverse, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_inverse<T>(pose_at(in, i)));
  });
  inverse.eigen = [=](const auto& in) {
    std::vector<Iso<T>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = iso_at(in, i);
    return aos_loop<T, 12, Iso<T>, Iso<T>>(
        std::move(v), [](const Iso<T>& g) { return Iso<T>(g.inverse(Eigen::Isometry)); }, store_iso);
  };
  inverse.native = {soa_loop<T, 12, 12>(), iso_peer<T, 12, 12>(1)};
  register_op(inverse);

  // Per-element t in [0, 1], as when resampling a pose stream.
  soa_op<T, 25, 12> interp;
  interp.name = "se3_interpolate";
  interp.make_input = [=](std::size_t n, std::uint64_t s) { return join(two_poses(n, s), random_fractions<T>(n, s + 9)); };
  interp.rigidbatch = [](const auto& in, auto& out) {
    se3_interpolate(components<12>(in, 0), components<12>(in, 12), in.plane(24), out);
  };
  per_element_reference(interp, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_interpolate<T>(pose_at(in, i), pose_at(in, i, 12), in(i, 24)));
  });
  register_op(interp);

  // One t for every pair (mid-points of a stream).
  soa_op<T, 24, 12> interp_one;
  interp_one.name = "se3_interpolate_one";
  interp_one.make_input = [=](std::size_t n, std::uint64_t s) { return two_poses(n, s); };
  interp_one.rigidbatch = [](const auto& in, auto& out) {
    se3_interpolate(components<12>(in, 0), components<12>(in, 12), T(0.375), out);
  };
  per_element_reference(interp_one, [](const auto& in, auto& out, std::size_t i) {
    put_pose(out, i, reference::se3_interpolate<T>(pose_at(in, i), pose_at(in, i, 12), T(0.375)));
  });
  register_op(interp_one);
}

template <class T>
void register_point_ops() {
  soa_op<T, 15, 3> each;
  each.name = "se3_transform_points";
  each.make_input = [](std::size_t n, std::uint64_t s) { return join(random_poses<T>(n, s), random_points<T>(n, s + 3)); };
  each.rigidbatch = [](const auto& in, auto& out) { se3_transform_points(components<12>(in, 0), components<3>(in, 12), out); };
  per_element_reference(each, [](const auto& in, auto& out, std::size_t i) {
    put_vec3(out, i, reference::se3_transform_point<T>(pose_at(in, i), vec3_at(in, i, 12)));
  });
  each.eigen = [](const auto& in) {
    std::vector<std::pair<Iso<T>, V3<T>>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = {iso_at(in, i), vec3_at(in, i, 12)};
    return aos_loop<T, 3, std::pair<Iso<T>, V3<T>>, V3<T>>(
        std::move(v), [](const std::pair<Iso<T>, V3<T>>& x) { return V3<T>(x.first * x.second); },
        [](auto& out, std::size_t i, const V3<T>& q) { put_vec3(out, i, q); });
  };
  register_op(each);

  // One pose for a whole SoA cloud; the Eigen way is Isometry3 times a Matrix3X.
  static const Pose<T> g0{reference::so3_exp<T>(V3<T>(T(0.3), T(-1.2), T(0.7))), V3<T>(T(1.5), T(-2), T(0.25))};
  static T g0_flat[12];
  for (int k = 0; k < 9; ++k) g0_flat[k] = g0.R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) g0_flat[9 + k] = g0.p(k);
  soa_op<T, 3, 3> one;
  one.name = "se3_transform_points_one";
  one.make_input = [](std::size_t n, std::uint64_t s) { return random_points<T>(n, s); };
  one.rigidbatch = [](const auto& in, auto& out) { se3_transform_points(g0_flat, in, out); };
  per_element_reference(one, [](const auto& in, auto& out, std::size_t i) {
    put_vec3(out, i, reference::se3_transform_point<T>(g0, vec3_at(in, i)));
  });
  one.eigen = [](const auto& in) {
    using Cloud = Eigen::Matrix<T, 3, Eigen::Dynamic>;
    auto data = std::make_shared<std::pair<Cloud, Cloud>>(Cloud(3, in.size()), Cloud(3, in.size()));
    for (std::size_t i = 0; i < in.size(); ++i) data->first.col(i) = vec3_at(in, i);
    Iso<T> g = Iso<T>::Identity();
    g.linear() = g0.R;
    g.translation() = g0.p;
    return peer_loop<T, 3>{[data, g] { data->second.noalias() = g * data->first; },
                           [data](soa_batch<T, 3>& out) {
                             for (Eigen::Index i = 0; i < data->second.cols(); ++i)
                               put_vec3(out, i, V3<T>(data->second.col(i)));
                           }};
  };
  one.native = {soa_loop<T, 3, 3>(g0_flat),
                buffer_peer<T, 3, 3>(
                    "eigen_native", {3}, 3,
                    [](const soa_batch<T, 3>& in, std::size_t i, T* const* b) {
                      for (int k = 0; k < 3; ++k) b[0][k] = in(i, k);
                    },
                    [](const T* q, std::size_t i, soa_batch<T, 3>& out) { put_vec3(out, i, V3<T>(q[0], q[1], q[2])); },
                    g0_flat)};
  register_op(one);
}

template <class T>
void register_adjoint_ops() {
  auto pose_twist = [](std::size_t n, std::uint64_t s) { return join(random_poses<T>(n, s), random_twists<T>(n, s + 5)); };
  // The Eigen way without a Lie library: form the 6x6 matrix and multiply.
  auto eigen_adjoint = [](const Iso<T>& g) {
    Eigen::Matrix<T, 6, 6> A = Eigen::Matrix<T, 6, 6>::Zero();
    A.template block<3, 3>(0, 0) = g.linear();
    A.template block<3, 3>(0, 3) = reference::hat<T>(g.translation()) * g.linear();
    A.template block<3, 3>(3, 3) = g.linear();
    return A;
  };
  auto eigen_apply = [=](auto transform) {
    return [=](const soa_batch<T, 18>& in) {
      std::vector<std::pair<Iso<T>, V6<T>>> v(in.size());
      for (std::size_t i = 0; i < in.size(); ++i) v[i] = {iso_at(in, i), vec6_at(in, i, 12)};
      return aos_loop<T, 6, std::pair<Iso<T>, V6<T>>, V6<T>>(
          std::move(v), [=](const std::pair<Iso<T>, V6<T>>& x) { return V6<T>(transform(eigen_adjoint(x.first)) * x.second); },
          [](auto& out, std::size_t i, const V6<T>& y) { put_vec6(out, i, y); });
    };
  };

  soa_op<T, 12, 36> adj;
  adj.name = "se3_adjoint";
  adj.make_input = [](std::size_t n, std::uint64_t s) { return random_poses<T>(n, s); };
  adj.rigidbatch = [](const auto& in, auto& out) { se3_adjoint(in, out); };
  per_element_reference(adj, [](const auto& in, auto& out, std::size_t i) {
    const auto A = reference::se3_adjoint<T>(pose_at(in, i));
    for (int k = 0; k < 36; ++k) out(i, k) = A(k / 6, k % 6);
  });
  register_op(adj);

  soa_op<T, 18, 6> apply;
  apply.name = "se3_adjoint_apply";
  apply.make_input = pose_twist;
  apply.rigidbatch = [](const auto& in, auto& out) { se3_adjoint_apply(components<12>(in, 0), components<6>(in, 12), out); };
  per_element_reference(apply, [](const auto& in, auto& out, std::size_t i) {
    put_vec6(out, i, reference::se3_adjoint_apply<T>(pose_at(in, i), vec6_at(in, i, 12)));
  });
  apply.eigen = eigen_apply([](const auto& A) { return A; });
  apply.native = {soa_loop<T, 18, 6>(),
                  buffer_peer<T, 18, 6>(
                      "eigen_native", {16, 6}, 6,
                      [](const soa_batch<T, 18>& in, std::size_t i, T* const* b) {
                        pack_iso(in, i, 0, b[0]);
                        for (int k = 0; k < 6; ++k) b[1][k] = in(i, 12 + k);
                      },
                      [](const T* x, std::size_t i, soa_batch<T, 6>& out) { put_vec6(out, i, V6<T>(Eigen::Map<const V6<T>>(x))); })};
  register_op(apply);

  soa_op<T, 18, 6> inv;
  inv.name = "se3_adjoint_inverse_apply";
  inv.make_input = pose_twist;
  inv.rigidbatch = [](const auto& in, auto& out) {
    se3_adjoint_inverse_apply(components<12>(in, 0), components<6>(in, 12), out);
  };
  per_element_reference(inv, [](const auto& in, auto& out, std::size_t i) {
    put_vec6(out, i, reference::se3_adjoint_inverse_apply<T>(pose_at(in, i), vec6_at(in, i, 12)));
  });
  register_op(inv);

  soa_op<T, 18, 6> co;
  co.name = "se3_coadjoint_apply";
  co.make_input = pose_twist;
  co.rigidbatch = [](const auto& in, auto& out) { se3_coadjoint_apply(components<12>(in, 0), components<6>(in, 12), out); };
  per_element_reference(co, [](const auto& in, auto& out, std::size_t i) {
    put_vec6(out, i, reference::se3_coadjoint_apply<T>(pose_at(in, i), vec6_at(in, i, 12)));
  });
  co.eigen = eigen_apply([](const auto& A) { return A.transpose(); });
  register_op(co);
}

// Pose <-> (translation, quaternion w x y z), both SoA; the peer is Eigen's Quaternion.
template <class T>
void register_quat_layouts() {
  using Q = Eigen::Quaternion<T>;
  soa_op<T, 7, 12> from;
  from.name = "pose_from_translation_quat";
  from.make_input = [](std::size_t n, std::uint64_t s) {
    const auto R = random_rotations<T>(n, s);
    soa_batch<T, 4> q(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Q qi(mat3_at(R, i));
      q(i, 0) = qi.w(), q(i, 1) = qi.x(), q(i, 2) = qi.y(), q(i, 3) = qi.z();
    }
    return join(random_points<T>(n, s + 1), q);
  };
  from.rigidbatch = [](const auto& in, auto& out) { pose_from_translation_quat(components<3>(in, 0), components<4>(in, 3), out); };
  per_element_reference(from, [](const auto& in, auto& out, std::size_t i) {
    const Q q(in(i, 3), in(i, 4), in(i, 5), in(i, 6));
    put_pose(out, i, Pose<T>{q.normalized().toRotationMatrix(), vec3_at(in, i)});
  });
  register_op(from);

  soa_op<T, 12, 7> to;
  to.name = "pose_to_translation_quat";
  to.make_input = [](std::size_t n, std::uint64_t s) { return random_poses<T>(n, s); };
  to.rigidbatch = [](const auto& in, auto& out) {
    pose_to_translation_quat(in, planes_of<3>(out, 0), planes_of<4>(out, 3));
  };
  per_element_reference(to, [](const auto& in, auto& out, std::size_t i) {
    Q q(mat3_at(in, i));
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const T v[7] = {in(i, 9), in(i, 10), in(i, 11), q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 7; ++k) out(i, k) = v[k];
  });
  register_op(to);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(se3) {
  register_quat_layouts<float>();
  register_quat_layouts<double>();
  register_group_ops<float>();
  register_group_ops<double>();
  register_point_ops<float>();
  register_point_ops<double>();
  register_adjoint_ops<float>();
  register_adjoint_ops<double>();
}

}  // namespace rigidbatch::bench
