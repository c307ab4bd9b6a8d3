// Point clouds as arrays of structs, one pose for the whole cloud: packed xyz (stride 3) and
// 16-byte points (stride 4), beside the Eigen way (a 3xN matrix product plus a column-wise add,
// and a loop of Isometry3 products over 16-byte points).
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "rigidbatch/cloud.hpp"
#include "rigidbatch/layout.hpp"
#include "rigidbatch/reference/se3.hpp"
#include "support/harness.hpp"
#include "support/inputs.hpp"
#include "support/native_peer.hpp"
#include "support/registry.hpp"

namespace rigidbatch::bench {
namespace {

template <class T>
struct cloud_pose {
  T g[12];
  reference::Pose<T> ref;
  Eigen::Transform<T, 3, Eigen::Isometry> iso;
  cloud_pose() {
    const auto R = random_rotations<T>(1, 99);
    const auto p = random_points<T>(1, 99, 5.0);
    for (int k = 0; k < 9; ++k) g[k] = R(0, k);
    for (int k = 0; k < 3; ++k) g[9 + k] = p(0, k);
    ref.R = mat3_at(R, 0);
    ref.p = vec3_at(p, 0);
    iso.linear() = ref.R;
    iso.translation() = ref.p;
  }
};

template <class T>
const cloud_pose<T>& pose() {
  static const cloud_pose<T> g;
  return g;
}

// The cloud as `stride`-scalar structs, and a buffer of the same shape for the result.
template <class T>
struct aos_cloud {
  std::size_t n, stride;
  std::vector<T> in, out;
};

template <class T>
void register_cloud(std::size_t stride, const char* name) {
  soa_op<T, 3, 3> op;
  op.name = name;
  op.entry = "se3_transform_points_one";
  op.bytes_per_element = 2 * stride * sizeof(T);  // whole points in and out (padding is copied)
  op.make_input = [](std::size_t n, std::uint64_t s) { return random_points<T>(n, s); };
  op.reference = [](const auto& in, auto& out) {
    for (std::size_t i = 0; i < in.size(); ++i)
      put_vec3(out, i, reference::se3_transform_point<T>(pose<T>().ref, vec3_at(in, i)));
  };
  op.rigidbatch_prepared = [stride](const auto& in) {
    auto c = std::make_shared<aos_cloud<T>>();
    c->n = in.size();
    c->stride = stride;
    c->in.assign(c->n * stride, T(0));
    c->out.assign(c->n * stride, T(0));
    vec3_to_interleaved(in, c->in.data(), stride);
    return peer_loop<T, 3>{[c] { se3_transform_points(pose<T>().g, c->in.data(), c->out.data(), c->n, c->stride); },
                           [c](soa_batch<T, 3>& out) { vec3_from_interleaved(c->out.data(), c->n, out, c->stride); }};
  };
  if (stride == 3) {
    op.eigen = [](const auto& in) {
      using M = Eigen::Matrix<T, 3, Eigen::Dynamic>;
      auto d = std::make_shared<std::pair<M, M>>(M(3, in.size()), M(3, in.size()));
      for (std::size_t i = 0; i < in.size(); ++i) d->first.col(i) = vec3_at(in, i);
      return peer_loop<T, 3>{[d] {
                               d->second.noalias() = pose<T>().ref.R * d->first;
                               d->second.colwise() += pose<T>().ref.p;
                             },
                             [d](soa_batch<T, 3>& out) {
                               for (Eigen::Index i = 0; i < d->second.cols(); ++i)
                                 put_vec3(out, i, Eigen::Matrix<T, 3, 1>(d->second.col(i)));
                             }};
    };
  } else {
    op.eigen = [](const auto& in) {
      using P4 = Eigen::Matrix<T, 4, 1>;
      auto d = std::make_shared<std::pair<std::vector<P4>, std::vector<P4>>>();
      d->first.resize(in.size());
      d->second.resize(in.size());
      for (std::size_t i = 0; i < in.size(); ++i) d->first[i] = P4(in(i, 0), in(i, 1), in(i, 2), T(0));
      return peer_loop<T, 3>{[d] {
                               const auto& iso = pose<T>().iso;
                               for (std::size_t i = 0; i < d->first.size(); ++i)
                                 d->second[i].template head<3>() = iso * d->first[i].template head<3>();
                             },
                             [d](soa_batch<T, 3>& out) {
                               for (std::size_t i = 0; i < d->second.size(); ++i)
                                 put_vec3(out, i, Eigen::Matrix<T, 3, 1>(d->second[i].template head<3>()));
                             }};
    };
  }
  // The plain loop and Eigen compiled per ISA, on the same structs (the fourth scalar 1).
  auto pack = [stride](const soa_batch<T, 3>& in, std::size_t i, T* const* b) {
    for (std::size_t k = 0; k < 3; ++k) b[0][k] = in(i, k);
    if (stride == 4) b[0][3] = T(1);
  };
  auto unpack = [](const T* q, std::size_t i, soa_batch<T, 3>& out) { put_vec3(out, i, Eigen::Matrix<T, 3, 1>(q[0], q[1], q[2])); };
  auto peer = [&](const char* impl) { return buffer_peer<T, 3, 3>(impl, {stride}, stride, pack, unpack, pose<T>().g); };
  op.native = {peer("loop"), peer("eigen_native")};
  register_op(op);
}

}  // namespace

RIGIDBATCH_BENCHMARKS(cloud) {
  register_cloud<float>(3, "se3_transform_points_xyz");
  register_cloud<double>(3, "se3_transform_points_xyz");
  register_cloud<float>(4, "se3_transform_points_pad4");
  register_cloud<double>(4, "se3_transform_points_pad4");
}

}  // namespace rigidbatch::bench
