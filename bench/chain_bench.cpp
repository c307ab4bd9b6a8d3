// Product-of-exponentials chain rows. The six-joint rows (chain_fk, chain_spatial_jacobian,
// chain_body_jacobian, chain_frames) time the UR5 of Lynch & Park's "Modern Robotics" (Example 4.5) over random
// joint vectors beside the scalar reference and the Eigen loop a user would write: Isometry3f
// products of Translation3f(q) AngleAxisf(theta, w) Translation3f(-q) per joint, the spatial
// Jacobian's columns and the joint frames from the running product. Every other length 1..16 gets rigidbatch rows at
// 1 Ki on each ISA (checked against the reference like every row), so each entry is timed.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rigidbatch/chain.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/reference/chain.hpp"
#include "support/aos_loop.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

template <class T> using V6 = Eigen::Matrix<T, 6, 1>;
template <class T> using Iso = Eigen::Transform<T, 3, Eigen::Isometry>;

// The UR5 (metres): joint twists (v, w) in the base frame at home, and the home pose.
const chain& ur5() {
  static const chain c = [] {
    const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
    auto j = [](std::array<double, 3> w, std::array<double, 3> v) {
      return joint{joint_type::revolute, {v[0], v[1], v[2], w[0], w[1], w[2]}};
    };
    return chain({j({0, 0, 1}, {0, 0, 0}), j({0, 1, 0}, {-H1, 0, 0}), j({0, 1, 0}, {-H1, 0, L1}),
                  j({0, 1, 0}, {-H1, 0, L1 + L2}), j({0, 0, -1}, {-W1, L1 + L2, 0}), j({0, 1, 0}, {H2 - H1, 0, L1 + L2})},
                 {-1, 0, 0, 0, 0, 1, 0, 1, 0, L1 + L2, W1 + W2, H1 - H2});
  }();
  return c;
}

// A revolute chain of n joints with random axes through points up to 0.5 m from the origin.
chain random_revolute_chain(std::size_t n) {
  std::mt19937_64 g(77 + n);
  std::normal_distribution<double> normal;
  std::vector<joint> joints;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d w(normal(g), normal(g), normal(g)), q(normal(g), normal(g), normal(g));
    w.normalize();
    q *= 0.3;
    joints.push_back(revolute_joint({w(0), w(1), w(2)}, {q(0), q(1), q(2)}));
  }
  return chain(joints, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.2, 0.3});
}

template <class T>
reference::Chain<T> reference_of(const chain& c) {
  reference::Chain<T> r;
  for (const joint& j : c.joints()) {
    V6<T> xi;
    for (int k = 0; k < 6; ++k) xi(k) = static_cast<T>(j.twist[k]);
    r.twists.push_back(xi);
  }
  for (int k = 0; k < 9; ++k) r.home.R(k / 3, k % 3) = static_cast<T>(c.home()[k]);
  for (int k = 0; k < 3; ++k) r.home.p(k) = static_cast<T>(c.home()[9 + k]);
  return r;
}

template <class T, std::size_t n>
soa_batch<T, n> random_angles(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  soa_batch<T, n> th(count);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < count; ++i) th(i, k) = static_cast<T>(u(g));
  return th;
}

template <class T, std::size_t n>
std::vector<T> angles_at(const soa_batch<T, n>& th, std::size_t i) {
  std::vector<T> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = th(i, k);
  return t;
}

template <class T, std::size_t K>
void put_pose(soa_batch<T, K>& b, std::size_t i, const reference::Pose<T>& g) {
  for (int k = 0; k < 9; ++k) b(i, k) = g.R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) b(i, 9 + k) = g.p(k);
}
template <class T, std::size_t K>
void put_frame(soa_batch<T, K>& b, std::size_t i, std::size_t j, const reference::Pose<T>& g) {
  for (int k = 0; k < 9; ++k) b(i, 12 * j + k) = g.R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) b(i, 12 * j + 9 + k) = g.p(k);
}
template <class T, std::size_t K>
void put_jacobian(soa_batch<T, K>& b, std::size_t i, const Eigen::Matrix<T, 6, Eigen::Dynamic>& J) {
  for (std::size_t k = 0; k < K; ++k) b(i, k) = J(k % 6, k / 6);
}

// What the Eigen user precomputes once per joint: the axis w and the point q = w x v on it.
template <class T>
struct eigen_joint {
  V3<T> w, v, q;
};
template <class T>
std::vector<eigen_joint<T>> eigen_joints(const chain& c) {
  std::vector<eigen_joint<T>> out;
  for (const joint& j : c.joints()) {
    const Eigen::Vector3d v(j.twist[0], j.twist[1], j.twist[2]), w(j.twist[3], j.twist[4], j.twist[5]);
    out.push_back({w.cast<T>(), v.cast<T>(), w.cross(v).cast<T>()});
  }
  return out;
}
template <class T>
Iso<T> eigen_home(const chain& c) {
  Iso<T> g = Iso<T>::Identity();
  for (int k = 0; k < 9; ++k) g.linear()(k / 3, k % 3) = static_cast<T>(c.home()[k]);
  for (int k = 0; k < 3; ++k) g.translation()(k) = static_cast<T>(c.home()[9 + k]);
  return g;
}
template <class T>
Iso<T> eigen_joint_motion(const eigen_joint<T>& j, T theta) {
  return Iso<T>(Eigen::Translation<T, 3>(j.q) * Eigen::AngleAxis<T>(theta, j.w) * Eigen::Translation<T, 3>(-j.q));
}

template <class T>
void register_six_joint_rows() {
  using In = V6<T>;
  auto make = [](std::size_t count, std::uint64_t s) { return random_angles<T, 6>(count, s); };
  auto aos = [](const soa_batch<T, 6>& in) {
    std::vector<In> v(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      for (int k = 0; k < 6; ++k) v[i](k) = in(i, k);
    return v;
  };

  soa_op<T, 6, 12> fk;
  fk.name = "chain_fk";
  fk.entry = "chain_fk_6";
  fk.make_input = make;
  fk.rigidbatch = [](const auto& in, auto& out) { chain_forward_kinematics(ur5(), in, out); };
  fk.reference = [](const auto& in, auto& out) {
    static const auto r = reference_of<T>(ur5());
    for (std::size_t i = 0; i < in.size(); ++i) put_pose(out, i, reference::chain_forward_kinematics(r, angles_at(in, i)));
  };
  fk.eigen = [=](const auto& in) {
    const auto joints = eigen_joints<T>(ur5());
    const Iso<T> home = eigen_home<T>(ur5());
    return aos_loop<T, 12, In, Iso<T>>(
        aos(in),
        [joints, home](const In& th) {
          Iso<T> g = Iso<T>::Identity();
          for (int j = 0; j < 6; ++j) g = g * eigen_joint_motion(joints[j], th(j));
          return Iso<T>(g * home);
        },
        [](auto& out, std::size_t i, const Iso<T>& g) { put_pose(out, i, reference::Pose<T>{g.linear(), g.translation()}); });
  };
  register_op(fk);

  using J6 = Eigen::Matrix<T, 6, 6>;
  auto eigen_spatial = [](const std::vector<eigen_joint<T>>& joints, const In& th) {
    J6 J;
    Iso<T> g = Iso<T>::Identity();
    for (int j = 0; j < 6; ++j) {
      const V3<T> Rw = g.linear() * joints[j].w;
      const V3<T> v = g.linear() * joints[j].v + g.translation().cross(Rw);
      for (int k = 0; k < 3; ++k) J(k, j) = v(k), J(3 + k, j) = Rw(k);
      if (j < 5) g = g * eigen_joint_motion(joints[j], th(j));
    }
    return J;
  };
  auto store_j = [](auto& out, std::size_t i, const J6& J) {
    for (int k = 0; k < 36; ++k) out(i, k) = J(k % 6, k / 6);
  };

  soa_op<T, 6, 36> js;
  js.name = "chain_spatial_jacobian";
  js.entry = "chain_spatial_jacobian_6";
  js.make_input = make;
  js.rigidbatch = [](const auto& in, auto& out) { chain_spatial_jacobian(ur5(), in, out); };
  js.reference = [](const auto& in, auto& out) {
    static const auto r = reference_of<T>(ur5());
    for (std::size_t i = 0; i < in.size(); ++i) put_jacobian(out, i, reference::chain_spatial_jacobian(r, angles_at(in, i)));
  };
  js.eigen = [=](const auto& in) {
    const auto joints = eigen_joints<T>(ur5());
    return aos_loop<T, 36, In, J6>(aos(in), [joints, eigen_spatial](const In& th) { return eigen_spatial(joints, th); },
                                   store_j);
  };
  register_op(js);

  // Body Jacobian: the Eigen user's way is the spatial one moved by the inverse adjoint of g.
  soa_op<T, 6, 36> jb;
  jb.name = "chain_body_jacobian";
  jb.entry = "chain_body_jacobian_6";
  jb.make_input = make;
  jb.rigidbatch = [](const auto& in, auto& out) { chain_body_jacobian(ur5(), in, out); };
  jb.reference = [](const auto& in, auto& out) {
    static const auto r = reference_of<T>(ur5());
    for (std::size_t i = 0; i < in.size(); ++i) put_jacobian(out, i, reference::chain_body_jacobian(r, angles_at(in, i)));
  };
  jb.eigen = [=](const auto& in) {
    const auto joints = eigen_joints<T>(ur5());
    const Iso<T> home = eigen_home<T>(ur5());
    return aos_loop<T, 36, In, J6>(
        aos(in),
        [joints, home, eigen_spatial](const In& th) {
          J6 J = eigen_spatial(joints, th);
          Iso<T> g = Iso<T>::Identity();
          for (int j = 0; j < 6; ++j) g = g * eigen_joint_motion(joints[j], th(j));
          const Iso<T> gi = (g * home).inverse(Eigen::Isometry);
          for (int j = 0; j < 6; ++j) {
            const V3<T> sv = J.col(j).template head<3>(), sw = J.col(j).template tail<3>();
            const V3<T> w = gi.linear() * sw;
            const V3<T> v = gi.linear() * sv + gi.translation().cross(w);
            // Element by element: GCC 12 warns (array-bounds) on Eigen's packet copies of a
            // Vector3f into a column block here.
            for (int k = 0; k < 3; ++k) J(k, j) = v(k), J(3 + k, j) = w(k);
          }
          return J;
        },
        store_j);
  };
  register_op(jb);

  // Joint frames: every prefix product of the running product, six poses per configuration.
  using Frames = std::array<Iso<T>, 6>;
  soa_op<T, 6, 72> fr;
  fr.name = "chain_frames";
  fr.entry = "chain_frames_6";
  fr.make_input = make;
  fr.sizes = {16384};
  fr.floors = false;
  fr.rigidbatch = [](const auto& in, auto& out) { chain_joint_frames(ur5(), in, out); };
  fr.reference = [](const auto& in, auto& out) {
    static const auto r = reference_of<T>(ur5());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto P = reference::chain_joint_frames(r, angles_at(in, i));
      for (std::size_t j = 0; j < 6; ++j) put_frame(out, i, j, P[j]);
    }
  };
  fr.eigen = [=](const auto& in) {
    const auto joints = eigen_joints<T>(ur5());
    return aos_loop<T, 72, In, Frames>(
        aos(in),
        [joints](const In& th) {
          Frames P;
          Iso<T> g = Iso<T>::Identity();
          for (int j = 0; j < 6; ++j) P[j] = g = g * eigen_joint_motion(joints[j], th(j));
          return P;
        },
        [](auto& out, std::size_t i, const Frames& P) {
          for (std::size_t j = 0; j < 6; ++j) put_frame(out, i, j, reference::Pose<T>{P[j].linear(), P[j].translation()});
        });
  };
  register_op(fr);
}

// Rows for the other lengths: rigidbatch on each ISA at 1 Ki, checked against the reference.
constexpr std::size_t length_rows_size = 1024;

template <class T, std::size_t n>
struct length_data {
  chain c = random_revolute_chain(n);
  soa_batch<T, n> th = random_angles<T, n>(length_rows_size, 900 + n);
  soa_batch<T, 12> g_want = soa_batch<T, 12>(length_rows_size), g = soa_batch<T, 12>(length_rows_size);
  soa_batch<T, 6 * n> js_want = soa_batch<T, 6 * n>(length_rows_size), jb_want = soa_batch<T, 6 * n>(length_rows_size),
                      J = soa_batch<T, 6 * n>(length_rows_size);
  soa_batch<T, 12 * n> P_want = soa_batch<T, 12 * n>(length_rows_size), P = soa_batch<T, 12 * n>(length_rows_size);
  length_data() {
    const auto r = reference_of<T>(c);
    for (std::size_t i = 0; i < length_rows_size; ++i) {
      const auto t = angles_at(th, i);
      put_pose(g_want, i, reference::chain_forward_kinematics(r, t));
      put_jacobian(js_want, i, reference::chain_spatial_jacobian(r, t));
      put_jacobian(jb_want, i, reference::chain_body_jacobian(r, t));
      const auto frames = reference::chain_joint_frames(r, t);
      for (std::size_t j = 0; j < n; ++j) put_frame(P_want, i, j, frames[j]);
    }
  }
  // One instance, made at the first row that runs (not at registration).
  static length_data& get() {
    static length_data d;
    return d;
  }
  // which: 0 forward kinematics, 1 spatial Jacobian, 2 body Jacobian, 3 joint frames.
  void run(int which) {
    if (which == 0) chain_forward_kinematics(c, th, g);
    else if (which == 1) chain_spatial_jacobian(c, th, J);
    else if (which == 2) chain_body_jacobian(c, th, J);
    else chain_joint_frames(c, th, P);
  }
  double difference(int which) const {
    if (which == 3) return max_relative_difference(P, P_want);
    return which == 0 ? max_relative_difference(g, g_want) : max_relative_difference(J, which == 1 ? js_want : jb_want);
  }
};

template <class T, std::size_t n>
void register_length_rows() {
  if (n == 6) return;
  const double tolerance = sizeof(T) == 4 ? 1e-4 : 1e-10;
  for (int which = 0; which < 4; ++which) {
    const std::string op = which == 0   ? "chain_fk"
                           : which == 1 ? "chain_spatial_jacobian"
                           : which == 2 ? "chain_body_jacobian"
                                        : "chain_frames";
    covers(op + "_" + std::to_string(n), type_name<T>());
    for (const std::string& isa : compiled_isas()) {
      const std::string row = op + "_" + std::to_string(n) + "j/rigidbatch/" + isa + "/" + type_name<T>() + "/" +
                              std::to_string(length_rows_size);
      timed(benchmark::RegisterBenchmark(row.c_str(), [which, isa, tolerance](benchmark::State& state) {
        if (!set_isa_or_skip(state, isa)) return;
        length_data<T, n>& d = length_data<T, n>::get();
        d.run(which);
        const double diff = d.difference(which);
        if (diff > tolerance) {
          state.SkipWithError(("result differs from the reference by " + std::to_string(diff)).c_str());
          return;
        }
        for (auto _ : state) {
          d.run(which);
          benchmark::ClobberMemory();
        }
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                                static_cast<std::int64_t>(length_rows_size));
      }));
    }
  }
}

template <class T, std::size_t... n>
void register_lengths(std::index_sequence<n...>) {
  (register_length_rows<T, n + 1>(), ...);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(chain) {
  register_six_joint_rows<float>();
  register_six_joint_rows<double>();
  register_lengths<float>(std::make_index_sequence<16>());
  register_lengths<double>(std::make_index_sequence<16>());
}

}  // namespace rigidbatch::bench
