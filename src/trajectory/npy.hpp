#pragma once
// NumPy .npy files (format versions 1-3): a 2-D little-endian float64 or float32 array in C order,
// (N, 8) with the columns of TUM (t tx ty tz qx qy qz qw) or (N, 12) with those of KITTI; point
// clouds (cloud_io.cpp) read the same header with other shapes.
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "text_parse.hpp"

namespace rigidbatch::trajectory::detail {

struct npy_header {
  bool f32 = false;
  std::size_t rows = 0, cols = 0;
  std::size_t data_offset = 0;
};

// Any float64 or float32 little-endian C-order array: its dims and where its data starts (f is
// left there). Throws io_error naming path and what is wrong (other dtypes, Fortran order).
struct npy_array {
  bool f32 = false;
  std::vector<std::size_t> dims;
  std::string shape_text;  // "(3, 4)" as the header has it, for messages
  std::size_t data_offset = 0;
};
npy_array read_npy_array(std::FILE* f, const std::string& path);

// Reads and checks the header of a trajectory ((N, 8) or (N, 12)) at the start of f.
npy_header read_npy_header(std::FILE* f, const std::string& path);

// The header of a (rows, cols) float64 array, padded to a fixed 128 bytes so that it can be
// rewritten in place once the row count is known.
std::string npy_header_text(std::size_t rows, std::size_t cols);

// Converts rows [0, count) of raw values (row_first is the index of the first, for messages and
// for KITTI's stamps) into out, as parse_lines does for text. Errors say "row R, column C (name)".
template <class T>
void convert_npy_rows(const npy_header& h, const unsigned char* data, std::size_t count, std::size_t row_first,
                      double quat_tolerance, bool require_increasing, parsed_lines<T>& out);

}  // namespace rigidbatch::trajectory::detail
