#pragma once
// What the point-cloud formats share: the pose in both precisions, the layout of a binary point
// record, and the chunk loop that reads, transforms and writes such records.
#include <cstddef>
#include <cstdio>
#include <string>

#include "atomic_file.hpp"
#include "rigidbatch/trajectory/cloud_io.hpp"

namespace rigidbatch::trajectory::detail {

// The pose as the kernels of each precision take it (float files use the rounded pose).
struct cloud_pose {
  double d[12];
  float f[12];
  double rd[9];  // R alone, for normals
  float rf[9];
  explicit cloud_pose(const double (&g)[12]);
};

// A fixed-size binary point record: byte offsets of x, y, z (and of normals nx, ny, nz, rotated
// only) within `bytes`, all of one type.
struct record_layout {
  std::size_t bytes = 0;
  bool f32 = false;
  std::size_t x = 0, y = 0, z = 0;
  bool normals = false;
  std::size_t nx = 0, ny = 0, nz = 0;
};

// Transforms n records at base in place. Contiguous x y z at aligned offsets run the kernel on
// the records themselves (stride = record size); other layouts gather into packed xyz and back.
void transform_records(unsigned char* base, std::size_t n, const record_layout& r, const cloud_pose& g);

// Reads `count` records from in (positioned at the first), transforms them chunk by chunk and
// appends them to out. Throws io_error naming path when the file ends before `count` records.
void stream_records(std::FILE* in, const std::string& path, std::size_t count, const record_layout& r,
                    const cloud_pose& g, std::size_t chunk_points, atomic_file& out, cloud_stats& stats);

// The three formats; each fills stats and leaves out finished but not renamed.
void transform_xyz(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats);
void transform_npy(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats);
void transform_ply(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats);

// A file opened for reading (closed on every path out); throws io_error naming path.
class input_file {
 public:
  explicit input_file(const std::string& path);
  ~input_file();
  input_file(const input_file&) = delete;
  input_file& operator=(const input_file&) = delete;
  std::FILE* get() const { return f_; }

 private:
  std::FILE* f_;
};

}  // namespace rigidbatch::trajectory::detail
