// Translation + quaternion pose rows (7 planes): compose, inverse, relative, interpolate and points, beside the
// scalar reference and the loop a user writes by hand over Eigen::Quaternion + Eigen::Vector3
// pairs. Compare tq_compose with se3_compose (12 planes) at 4 Mi: 84 bytes per element (float)
// instead of 144.
#include <Eigen/Geometry>
#include <vector>

#include "rigidbatch/reference/tq.hpp"
#include "rigidbatch/tq.hpp"
#include "support/aos_loop.hpp"
#include "support/batches.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

template <class T>
struct qt {
  Q<T> q;
  V3<T> t;
};

// Translations of size ~10 and unit quaternions of random rotations (w >= 0).
template <class T>
soa_batch<T, 7> random_tq(std::size_t n, std::uint64_t seed) {
  const auto phi = random_rotation_vectors<double>(n, seed);
  soa_batch<T, 4> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = reference::quat_from_rotvec<double>({phi(i, 0), phi(i, 1), phi(i, 2)});
    for (int k = 0; k < 4; ++k) q(i, k) = static_cast<T>(v(k));
  }
  return join(random_points<T>(n, seed + 1), q);
}

template <class T, std::size_t K>
reference::TQ<T> tq_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {vec3_at(b, i, first), vec4_at(b, i, first + 3)};
}
template <class T, std::size_t K>
qt<T> qt_at(const soa_batch<T, K>& b, std::size_t i, std::size_t first = 0) {
  return {Q<T>(b(i, first + 3), b(i, first + 4), b(i, first + 5), b(i, first + 6)), vec3_at(b, i, first)};
}
template <class T, std::size_t K>
void put_tq(soa_batch<T, K>& b, std::size_t i, const reference::TQ<T>& g) {
  for (int k = 0; k < 3; ++k) b(i, k) = g.t(k);
  for (int k = 0; k < 4; ++k) b(i, 3 + k) = g.q(k);
}
template <class T, std::size_t K>
void put_qt(soa_batch<T, K>& b, std::size_t i, const qt<T>& g) {
  for (int k = 0; k < 3; ++k) b(i, k) = g.t(k);
  b(i, 3) = g.q.w(), b(i, 4) = g.q.x(), b(i, 5) = g.q.y(), b(i, 6) = g.q.z();
}

template <class T> using M3 = Eigen::Matrix<T, 3, 3>;
template <class T>
M3<T> hat3(const V3<T>& w) {
  M3<T> W;
  W << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return W;
}

// The screw geodesic a exp(t log(a^{-1} b)) as a user writes it over Eigen types: the relative
// pose, its quaternion on the w >= 0 side, AngleAxis for the rotation vector, J^{-1} and J as
// 3x3 matrices (closed forms, their leading series for small angles).
template <class T>
qt<T> eigen_geodesic(const qt<T>& a, const qt<T>& b, T t) {
  using std::cos;
  using std::sin;
  using std::tan;
  const Q<T> qc = a.q.conjugate();
  Q<T> dq = qc * b.q;
  if (dq.w() < T(0)) dq.coeffs() = -dq.coeffs();
  const Eigen::AngleAxis<T> aa(dq);
  const V3<T> phi = aa.axis() * aa.angle();
  const T theta = aa.angle();
  const M3<T> W = hat3(phi), I = M3<T>::Identity();
  const T small = sizeof(T) == 4 ? T(1e-2) : T(1e-4);
  const T d = theta < small ? T(1) / T(12) : (T(1) - theta / (T(2) * tan(theta / T(2)))) / (theta * theta);
  const V3<T> rho = (I - W / T(2) + d * W * W) * (qc * (b.t - a.t));
  const T s = theta * t;
  const T bj = s < small ? T(0.5) : (T(1) - cos(s)) / (s * s);
  const T cj = s < small ? T(1) / T(6) : (s - sin(s)) / (s * s * s);
  const M3<T> Ws = W * t;
  const V3<T> step_t = (I + bj * Ws + cj * Ws * Ws) * (rho * t);
  const Q<T> step_q(Eigen::AngleAxis<T>(s, aa.axis()));
  return {a.q * step_q, a.q * step_t + a.t};
}

template <class T>
void register_tq_ops() {
  using pair = std::pair<qt<T>, qt<T>>;
  auto two = [](std::size_t n, std::uint64_t s) { return join(random_tq<T>(n, s), random_tq<T>(n, s + 7)); };
  auto pairs = [](const soa_batch<T, 14>& in) {
    std::vector<pair> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = {qt_at(in, i), qt_at(in, i, 7)};
    return v;
  };
  auto store = [](auto& out, std::size_t i, const qt<T>& g) { put_qt(out, i, g); };

  soa_op<T, 14, 7> compose;
  compose.name = "tq_compose";
  compose.make_input = two;
  compose.rigidbatch = [](const auto& in, auto& out) { tq_compose(components<7>(in, 0), components<7>(in, 7), out); };
  compose.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_tq(out, i, reference::tq_compose<T>(tq_at(in, i), tq_at(in, i, 7)));
  };
  compose.eigen = [=](const auto& in) {
    return aos_loop<T, 7, pair, qt<T>>(
        pairs(in), [](const pair& x) { return qt<T>{x.first.q * x.second.q, x.first.q * x.second.t + x.first.t}; },
        store);
  };
  register_op(compose);

  soa_op<T, 14, 7> relative;
  relative.name = "tq_relative";
  relative.make_input = two;
  relative.rigidbatch = [](const auto& in, auto& out) { tq_relative(components<7>(in, 0), components<7>(in, 7), out); };
  relative.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_tq(out, i, reference::tq_relative<T>(tq_at(in, i), tq_at(in, i, 7)));
  };
  relative.eigen = [=](const auto& in) {
    return aos_loop<T, 7, pair, qt<T>>(
        pairs(in),
        [](const pair& x) {
          const Q<T> qc = x.first.q.conjugate();
          return qt<T>{qc * x.second.q, qc * (x.second.t - x.first.t)};
        },
        store);
  };
  register_op(relative);

  // Per-element t in [0, 1], as when resampling a pose stream.
  soa_op<T, 15, 7> interp;
  interp.name = "tq_interpolate";
  interp.make_input = [=](std::size_t n, std::uint64_t s) { return join(two(n, s), random_fractions<T>(n, s + 9)); };
  interp.rigidbatch = [](const auto& in, auto& out) {
    tq_interpolate(components<7>(in, 0), components<7>(in, 7), in.plane(14), out);
  };
  interp.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i)
      put_tq(out, i, reference::tq_interpolate<T>(tq_at(in, i), tq_at(in, i, 7), in(i, 14)));
  };
  interp.eigen = [=](const auto& in) {
    using triple = std::pair<pair, T>;
    std::vector<triple> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = {{qt_at(in, i), qt_at(in, i, 7)}, in(i, 14)};
    return aos_loop<T, 7, triple, qt<T>>(
        std::move(v), [](const triple& x) { return eigen_geodesic(x.first.first, x.first.second, x.second); }, store);
  };
  register_op(interp);

  // One t for every pair (mid-points of a stream).
  soa_op<T, 14, 7> interp_one;
  interp_one.name = "tq_interpolate_one";
  interp_one.make_input = two;
  interp_one.rigidbatch = [](const auto& in, auto& out) {
    tq_interpolate(components<7>(in, 0), components<7>(in, 7), T(0.375), out);
  };
  interp_one.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i)
      put_tq(out, i, reference::tq_interpolate<T>(tq_at(in, i), tq_at(in, i, 7), T(0.375)));
  };
  register_op(interp_one);

  soa_op<T, 7, 7> inverse;
  inverse.name = "tq_inverse";
  inverse.make_input = [](std::size_t n, std::uint64_t s) { return random_tq<T>(n, s); };
  inverse.rigidbatch = [](const auto& in, auto& out) { tq_inverse(in, out); };
  inverse.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_tq(out, i, reference::tq_inverse<T>(tq_at(in, i)));
  };
  inverse.eigen = [=](const auto& in) {
    std::vector<qt<T>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = qt_at(in, i);
    return aos_loop<T, 7, qt<T>, qt<T>>(
        std::move(v),
        [](const qt<T>& g) {
          const Q<T> qc = g.q.conjugate();
          return qt<T>{qc, -(qc * g.t)};
        },
        store);
  };
  register_op(inverse);

  soa_op<T, 10, 3> points;
  points.name = "tq_transform_points";
  points.make_input = [](std::size_t n, std::uint64_t s) { return join(random_tq<T>(n, s), random_points<T>(n, s + 3)); };
  points.rigidbatch = [](const auto& in, auto& out) { tq_transform_points(components<7>(in, 0), components<3>(in, 7), out); };
  points.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i) put_vec3(out, i, V3<T>(reference::tq_transform_point<T>(tq_at(in, i), vec3_at(in, i, 7))));
  };
  points.eigen = [=](const auto& in) {
    std::vector<std::pair<qt<T>, V3<T>>> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) v[i] = {qt_at(in, i), vec3_at(in, i, 7)};
    return aos_loop<T, 3, std::pair<qt<T>, V3<T>>, V3<T>>(
        std::move(v), [](const std::pair<qt<T>, V3<T>>& x) { return V3<T>(x.first.q * x.second + x.first.t); },
        [](auto& out, std::size_t i, const V3<T>& p) { put_vec3(out, i, p); });
  };
  register_op(points);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(tq) {
  register_tq_ops<float>();
  register_tq_ops<double>();
}

}  // namespace rigidbatch::bench
