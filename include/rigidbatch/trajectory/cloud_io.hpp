#pragma once
// One rigid transform applied to a point-cloud file, streamed: the file is read in chunks of
// cloud_options::chunk_points points, each transformed in place with the cloud kernels
// (rigidbatch/cloud.hpp) and written, so memory stays bounded whatever the file's size.
//
//   xyz  text, one point a line: "x y z[ anything]". Whitespace is lenient (spaces and tabs in any
//        number, CR before LF); blank lines and lines starting with '#' are copied unchanged; the
//        three numbers are strict (whole, finite: no "nan", "1.5x"), read and written as double in
//        the shortest form that reads back the same; whatever follows z on the line (colours,
//        intensities, a comment) is copied unchanged, not parsed.
//   npy  a NumPy (N, 3) or (N, 4) little-endian float32 or float64 array in C order; the fourth
//        column (padding, intensity) is copied unchanged. The header is copied as it is.
//   ply  binary_little_endian PLY whose vertex element has float or double x, y, z (all three of
//        one type, at any offsets). Other vertex properties of fixed size are copied unchanged,
//        but for normals nx, ny, nz of the same type, which are rotated (a transformed surface
//        keeps its normals). The header and the elements after the vertices (faces, ...) are
//        copied byte for byte; elements of fixed size may come before the vertices. ASCII and
//        big-endian PLY, list properties of the vertex element, and lists before it are errors
//        naming what is unsupported.
//
// float files are transformed in float (the pose rounded to float), double files in double; the
// results are those of se3_transform_points on the same numbers in memory, bit for bit. In binary
// files NaN and Inf (the invalid points of organised clouds) are carried through as the kernels
// do; in text they are errors. Errors are io_error naming the file and the place:
//   "cloud.xyz:17: field 3 (z): expected a finite number, found 'nan'"
//   "cloud.ply: header line 3: format ascii 1.0 is not supported (only binary_little_endian)"
// The output is written to a temporary file beside it and renamed onto it only when complete: an
// error leaves the old file (or none) and no partial file.
#include <cstddef>
#include <string>

#include "rigidbatch/trajectory/io.hpp"

#pragma GCC visibility push(default)
namespace rigidbatch::trajectory {

enum class cloud_format { automatic, xyz, npy, ply };

// "auto", "xyz", "npy", "ply"; throws rigidbatch::error for another name.
cloud_format parse_cloud_format(const std::string& name);
const char* cloud_format_name(cloud_format f);
// From the extension (.xyz or .txt, .npy, .ply, any case); automatic when it tells nothing.
cloud_format cloud_format_of(const std::string& path);

struct cloud_options {
  cloud_format fmt = cloud_format::automatic;  // of input and output; automatic: the input's extension
  std::size_t chunk_points = std::size_t(1) << 16;  // points per chunk (and per text batch)
};

struct cloud_stats {
  cloud_format fmt = cloud_format::automatic;
  bool f32 = false;          // float coordinates (xyz text is always double)
  std::size_t points = 0;
  std::size_t chunks = 0;    // chunks the points went through (more than one: it streamed)
  std::size_t bytes_read = 0, bytes_written = 0;
};

// out = g applied to every point of in (g: R row-major, then t; 12 scalars), in in's format.
cloud_stats transform_cloud(const std::string& in, const std::string& out, const double (&g)[12],
                            const cloud_options& opt = {});

}  // namespace rigidbatch::trajectory
#pragma GCC visibility pop
