#pragma once
// Transforming point clouds stored as arrays of structs, one pose (or rotation) for the whole
// cloud: packed xyz (stride 3: Eigen::Matrix3Xf, std::vector<Eigen::Vector3f>, raw float[3n])
// or 16-byte points (stride 4: PCL's PointXYZ, Open3D's padded tensors). Packed xyz, and 16-byte
// points on AVX2 and AVX-512, are computed in their own layout (no copies); other strides go
// through L1-sized SoA tiles. Either way the results are bit-identical to the SoA overloads in
// rigidbatch/se3.hpp and rigidbatch/so3.hpp, and a NaN or Inf in one point (or in its padding)
// changes no other point. q may be p (in place) or apart from it (a partial overlap is an
// error); out of place, p and q hold n whole points (n * stride scalars from x on), while in place
// nothing past the last point's z is touched (records whose x is not their first scalar). The scalars after x y z of each point (padding, intensity, colour) are copied from p to
// q, as PCL's transformPointCloud does: whole points are stored, so large 16-byte clouds stream
// like packed ones. rigidbatch/eigen.hpp has the 3xN Eigen form.
#include <cstddef>

// The library's symbols are hidden but for what the public headers declare.
#pragma GCC visibility push(default)
namespace rigidbatch {

// q = R p + t for n points of `stride` scalars, x y z first; g is R row-major then t (12 scalars).
void se3_transform_points(const float (&g)[12], const float* p, float* q, std::size_t n, std::size_t stride = 3);
void se3_transform_points(const double (&g)[12], const double* p, double* q, std::size_t n, std::size_t stride = 3);

}  // namespace rigidbatch
#pragma GCC visibility pop
