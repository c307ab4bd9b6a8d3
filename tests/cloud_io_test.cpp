// Point-cloud files transformed by one pose (rigidbatch/trajectory/cloud_io.hpp): every format's
// output is se3_transform_points on the same numbers in memory, bit for bit, whatever the chunk
// size; what is not a coordinate is copied; bad input is an error naming file, line and field,
// and leaves no output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

#include "rigidbatch/cloud.hpp"
#include "rigidbatch/so3.hpp"
#include "rigidbatch/trajectory/cloud_io.hpp"
#include "support/temp_dir.hpp"

namespace rigidbatch::test {
namespace {

using namespace rigidbatch::trajectory;

// A rotation of 0.7 rad about (1, 2, 2)/3 and a translation: every entry non-trivial.
const double pose[12] = {0.8490438, -0.4283776, 0.3091487,  0.5148380, 0.7903534, -0.3320556,
                         -0.1019047, 0.4380380, 0.8931262,  0.25,      -1.5,      3.125};

template <class T>
void pose_as(T (&g)[12]) {
  for (int k = 0; k < 12; ++k) g[k] = static_cast<T>(pose[k]);
}

template <class T>
std::vector<T> random_points(std::size_t n, std::size_t stride, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> d(0, 10);
  std::vector<T> p(n * stride);
  for (auto& v : p) v = static_cast<T>(d(gen));
  return p;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A .npy file of a (rows, cols) array of T, header padded to 64 bytes as numpy writes it.
template <class T>
std::string npy_file(const std::vector<T>& data, std::size_t cols) {
  std::string dict = std::string("{'descr': '") + (sizeof(T) == 4 ? "<f4" : "<f8") +
                     "', 'fortran_order': False, 'shape': (" + std::to_string(data.size() / cols) + ", " +
                     std::to_string(cols) + "), }";
  std::size_t len = 64 - 10;
  while (len < dict.size() + 1) len += 64;
  dict.resize(len - 1, ' ');
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>(len >> 8);
  return out + dict + "\n" + bytes_of(data);
}

std::string npy_header_only(const std::string& descr, const std::string& shape, const char* fortran = "False") {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + fortran + ", 'shape': " + shape + ", }";
  dict.resize(117, ' ');
  return std::string("\x93NUMPY\x01\x00\x76\x00", 10) + dict + "\n";
}

std::string transform_error(const std::string& name, const std::string& content, cloud_format fmt = cloud_format::automatic) {
  temp_dir dir;
  const std::string in = dir.write(name, content);
  cloud_options opt;
  opt.fmt = fmt;
  try {
    transform_cloud(in, dir.file("out"), pose, opt);
  } catch (const io_error& e) {
    EXPECT_EQ(dir.listing(), std::vector<std::string>{name}) << "an error left a file";
    const std::string m = e.what();
    // The message names the file; the test compares the rest.
    EXPECT_EQ(m.rfind(in, 0), 0u) << m;
    return m.substr(in.size());
  }
  ADD_FAILURE() << name << ": no error";
  return "";
}

template <class T>
class CloudIo : public ::testing::Test {};
using scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CloudIo, scalars);

TYPED_TEST(CloudIo, NpyIsTheKernelInMemoryInEveryChunkSize) {
  using T = TypeParam;
  T g[12];
  pose_as(g);
  temp_dir dir;
  for (std::size_t cols : {3, 4}) {
    const std::size_t n = 1000;
    auto p = random_points<T>(n, cols, 7);
    p[5 * cols + 1] = std::numeric_limits<T>::quiet_NaN();  // an invalid point stays one, alone
    const std::string file = npy_file(p, cols);
    const std::string in = dir.write("in.npy", file);
    std::vector<T> want(p);
    se3_transform_points(g, p.data(), want.data(), n, cols);
    for (std::size_t chunk : {std::size_t(1) << 16, std::size_t(7), std::size_t(1)}) {
      cloud_options opt;
      opt.chunk_points = chunk;
      const cloud_stats s = transform_cloud(in, dir.file("out.npy"), pose, opt);
      EXPECT_EQ(s.fmt, cloud_format::npy);
      EXPECT_EQ(s.f32, sizeof(T) == 4);
      EXPECT_EQ(s.points, n);
      EXPECT_EQ(s.chunks, (n + chunk - 1) / chunk);
      EXPECT_EQ(s.bytes_read, file.size());
      const std::string out = slurp(dir.file("out.npy"));
      ASSERT_EQ(out.size(), file.size());
      const std::size_t header = file.size() - n * cols * sizeof(T);
      EXPECT_EQ(out.substr(0, header), file.substr(0, header));
      EXPECT_EQ(out.substr(header), bytes_of(want)) << cols << " columns, chunk " << chunk;
    }
    if (cols == 4) {
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::memcmp(&want[4 * i + 3], &p[4 * i + 3], sizeof(T)), 0);
    }
  }
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"in.npy", "out.npy"}));
}

TYPED_TEST(CloudIo, PlyCarriesOtherPropertiesAndRotatesNormals) {
  using T = TypeParam;
  const char* type = sizeof(T) == 4 ? "float" : "double";
  T g[12], R[9];
  pose_as(g);
  for (int k = 0; k < 9; ++k) R[k] = g[k];
  constexpr std::size_t n = 301;
  // uchar, x y z, nx ny nz, ushort: records of 1 + 6 sizeof(T) + 2 bytes, coordinates unaligned.
  const std::size_t rec = 1 + 6 * sizeof(T) + 2;
  const std::string head = std::string("ply\r\nformat binary_little_endian 1.0\r\ncomment made by a test\r\n"
                                       "element vertex ") + std::to_string(n) + "\r\nproperty uchar flags\r\n" +
                           "property " + type + " x\r\nproperty " + type + " y\r\nproperty " + type + " z\r\n" +
                           "property " + type + " nx\r\nproperty " + type + " ny\r\nproperty " + type + " nz\r\n" +
                           "property ushort label\r\nelement face 2\r\nproperty list uchar int vertex_indices\r\n"
                           "end_header\r\n";
  const auto xyz = random_points<T>(n, 3, 11), nrm = random_points<T>(n, 3, 12);
  std::string body(n * rec, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    char* r = &body[i * rec];
    r[0] = static_cast<char>(i);
    std::memcpy(r + 1, &xyz[3 * i], 3 * sizeof(T));
    std::memcpy(r + 1 + 3 * sizeof(T), &nrm[3 * i], 3 * sizeof(T));
    const std::uint16_t label = static_cast<std::uint16_t>(1000 + i);
    std::memcpy(r + 1 + 6 * sizeof(T), &label, 2);
  }
  const std::string faces("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x03\x02\x00\x00\x00\x03\x00\x00\x00"
                          "\x04\x00\x00\x00", 26);
  temp_dir dir;
  const std::string in = dir.write("in.ply", head + body + faces);
  std::vector<T> want_xyz(3 * n), want_nrm(3 * n);
  se3_transform_points(g, xyz.data(), want_xyz.data(), n);
  so3_apply(R, nrm.data(), want_nrm.data(), n);
  std::string want = body;
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(&want[i * rec + 1], &want_xyz[3 * i], 3 * sizeof(T));
    std::memcpy(&want[i * rec + 1 + 3 * sizeof(T)], &want_nrm[3 * i], 3 * sizeof(T));
  }
  for (std::size_t chunk : {std::size_t(1) << 16, std::size_t(10)}) {
    cloud_options opt;
    opt.chunk_points = chunk;
    const cloud_stats s = transform_cloud(in, dir.file("out.ply"), pose, opt);
    EXPECT_EQ(s.points, n);
    EXPECT_EQ(s.chunks, (n + chunk - 1) / chunk);
    EXPECT_EQ(slurp(dir.file("out.ply")), head + want + faces) << "chunk " << chunk;
  }
}

TYPED_TEST(CloudIo, PlyWithAlignedCoordinatesRunsOnTheRecords) {
  using T = TypeParam;
  const char* type = sizeof(T) == 4 ? "float32" : "float64";
  T g[12];
  pose_as(g);
  // int id, x y z, T w: stride 5 scalars with x at scalar 1, the kernel's strided form.
  const std::size_t n = 100;
  auto rec = random_points<T>(n, 5, 3);
  const std::string head = std::string("ply\nformat binary_little_endian 1.0\nelement extra 2\nproperty short a\n"
                                       "element vertex ") + std::to_string(n) + "\nproperty " +
                           (sizeof(T) == 4 ? "int" : "double") + " id\nproperty " + type + " x\nproperty " + type +
                           " y\nproperty " + type + " z\nproperty " + type + " w\nend_header\n";
  temp_dir dir;
  const std::string in = dir.write("in.ply", head + "abcd" + bytes_of(rec));
  // Out of place, the strided form reads and writes n whole 5-scalar structs from x on, so the
  // last one reaches one scalar past the records: a copy with that scalar added.
  std::vector<T> src(rec);
  src.push_back(T(0));
  std::vector<T> want(src);
  se3_transform_points(g, src.data() + 1, want.data() + 1, n, 5);
  want.pop_back();
  transform_cloud(in, dir.file("out.ply"), pose);
  EXPECT_EQ(slurp(dir.file("out.ply")), head + "abcd" + bytes_of(want));
}

std::string shortest(double v) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

TEST(CloudIoText, XyzIsTheKernelInMemoryAndKeepsTheRest) {
  const std::string text =
      "# scan 1\n"
      "1 2 3\n"
      "\t -0.5\t\t1e-3  7   \r\n"
      "\n"
      "   # indented comment\n"
      "4.25 -8 16 255 128 0\n"
      "1e10 2e-10 3 # a comment after z\n"
      "0.1 0.2 0.3";
  const double p[] = {1, 2, 3, -0.5, 1e-3, 7, 4.25, -8, 16, 1e10, 2e-10, 3, 0.1, 0.2, 0.3};
  double q[15];
  se3_transform_points(pose, p, q, 5);
  auto pt = [&](int i) { return shortest(q[3 * i]) + " " + shortest(q[3 * i + 1]) + " " + shortest(q[3 * i + 2]); };
  const std::string want = "# scan 1\n" + pt(0) + "\n" + pt(1) + "   \n\n   # indented comment\n" + pt(2) +
                           " 255 128 0\n" + pt(3) + " # a comment after z\n" + pt(4) + "\n";
  temp_dir dir;
  const std::string in = dir.write("in.xyz", text);
  for (std::size_t chunk : {std::size_t(1) << 16, std::size_t(2), std::size_t(1)}) {
    cloud_options opt;
    opt.chunk_points = chunk;
    const cloud_stats s = transform_cloud(in, dir.file("out.txt"), pose, opt);
    EXPECT_EQ(s.points, 5u);
    EXPECT_EQ(s.chunks, (5 + chunk - 1) / chunk);
    EXPECT_EQ(slurp(dir.file("out.txt")), want) << "chunk " << chunk;
  }
}

TEST(CloudIoText, XyzErrorsNameLineAndField) {
  const std::string ok = "# header\n\n1 2 3\n";
  EXPECT_EQ(transform_error("a.xyz", ok + "1 2\n"), ":4: expected 3 fields (x y z), found 2");
  EXPECT_EQ(transform_error("a.xyz", ok + "1 2 # 3\n"), ":4: expected 3 fields (x y z), found 2");
  EXPECT_EQ(transform_error("a.xyz", ok + "1 2 nan\n"), ":4: field 3 (z): expected a finite number, found 'nan'");
  EXPECT_EQ(transform_error("a.xyz", ok + "1 -inf 3\n"), ":4: field 2 (y): expected a finite number, found '-inf'");
  EXPECT_EQ(transform_error("a.xyz", ok + "1 2x 3\n"), ":4: field 2 (y): expected a number, found '2x'");
  EXPECT_EQ(transform_error("a.xyz", ok + "x 2 3\n"), ":4: field 1 (x): expected a number, found 'x'");
  EXPECT_EQ(transform_error("a.xyz", ok + "1e999 2 3\n"), ":4: field 1 (x): the number '1e999' is out of range");
  EXPECT_EQ(transform_error("a.xyz", ok + "1,2,3\n"), ":4: field 1 (x): expected a number, found '1,2,3'");
  EXPECT_EQ(transform_error("a.xyz", "1 2 3\r\n4 5 6\r\n7 8 0x10\r\n"),
            ":3: field 3 (z): expected a number, found '0x10'");
}

TEST(CloudIoText, XyzLineNumbersCountAcrossBatches) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += std::to_string(i) + " 0 0\n# comment\n";
  text += "1 2\n";
  temp_dir dir;
  const std::string in = dir.write("big.xyz", text);
  cloud_options opt;
  opt.chunk_points = 3;
  try {
    transform_cloud(in, dir.file("out.xyz"), pose, opt);
    ADD_FAILURE() << "no error";
  } catch (const io_error& e) {
    EXPECT_EQ(std::string(e.what()), in + ":2001: expected 3 fields (x y z), found 2");
  }
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"big.xyz"});
}

TEST(CloudIoBinary, NpyErrorsNameWhatIsWrong) {
  const std::vector<float> six(6, 1.0f);
  const std::string data = bytes_of(six);
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<f4", "(2, 3)") + data.substr(0, 20)),
            ": truncated: the header declares 2 points of 12 bytes, the data ends after 1 of them");
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<f4", "(2, 3)") + data + "x"),
            ": .npy data: more bytes than the shape (2, 3) holds");
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<f4", "(3, 2)") + data),
            ": .npy header: expected shape (N, 3) (x y z) or (N, 4) (x y z and one more), found (3, 2)");
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<f4", "(6,)") + data),
            ": .npy header: expected shape (N, 3) (x y z) or (N, 4) (x y z and one more), found (6,)");
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<i4", "(2, 3)") + data),
            ": .npy header: expected dtype '<f8' or '<f4', found '<i4'");
  EXPECT_EQ(transform_error("a.npy", npy_header_only(">f4", "(2, 3)") + data),
            ": .npy header: expected dtype '<f8' or '<f4', found '>f4'");
  EXPECT_EQ(transform_error("a.npy", npy_header_only("<f4", "(2, 3)", "True") + data),
            ": .npy header: expected C order (fortran_order False)");
  EXPECT_EQ(transform_error("a.npy", "1 2 3\n"), ": not a .npy file (no \\x93NUMPY magic string)");
}

TEST(CloudIoBinary, PlyErrorsNameWhatIsUnsupported) {
  const std::string v = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string ble = "ply\nformat binary_little_endian 1.0\n";
  const std::string pts(24, '\0');
  EXPECT_EQ(transform_error("a.ply", "ply\nformat ascii 1.0\n" + v + "end_header\n0 0 0\n1 1 1\n"),
            ": PLY header line 2: format ascii 1.0 is not supported (only binary_little_endian; convert ASCII or "
            "big-endian files first)");
  EXPECT_EQ(transform_error("a.ply", "ply\nformat binary_big_endian 1.0\n" + v + "end_header\n" + pts),
            ": PLY header line 2: format binary_big_endian 1.0 is not supported (only binary_little_endian; convert "
            "ASCII or big-endian files first)");
  EXPECT_EQ(transform_error("a.ply", "PLY\n" + v), ": not a PLY file (its first line is not 'ply')");
  EXPECT_EQ(transform_error("a.ply", ble + v + pts), ": PLY header line 7: the file ends before end_header");
  EXPECT_EQ(transform_error("a.ply", ble + v + "end_header\n" + pts.substr(0, 20)),
            ": truncated: the header declares 2 points of 12 bytes, the data ends after 1 of them");
  EXPECT_EQ(transform_error("a.ply", ble + "element vertex 2\nproperty float x\nproperty float y\nend_header\n" + pts),
            ": PLY header line 3: the vertex element has no property 'z'");
  EXPECT_EQ(transform_error("a.ply", ble + "element vertex 2\nproperty int x\nproperty int y\nproperty int z\n"
                                           "end_header\n" + pts),
            ": PLY header: vertex x, y, z are int, int, int; supported are float or double, all three alike");
  EXPECT_EQ(transform_error("a.ply", ble + "element vertex 2\nproperty float x\nproperty float y\nproperty double z\n"
                                           "end_header\n" + pts + pts),
            ": PLY header: vertex x, y, z are float, float, double; supported are float or double, all three alike");
  EXPECT_EQ(transform_error("a.ply", ble + v + "property list uchar int idx\nend_header\n" + pts),
            ": PLY header line 3: vertex property 'idx' is a list; only fixed-size vertex properties are supported");
  EXPECT_EQ(transform_error("a.ply", ble + "element face 1\nproperty list uchar int vertex_indices\n" + v +
                                         "end_header\n" + pts),
            ": PLY header line 3: element 'face' before the vertices has a list property; not supported");
  EXPECT_EQ(transform_error("a.ply", ble + v + "property float nx\nproperty float ny\nend_header\n" + pts + pts),
            ": PLY header: vertex normals must be all of nx, ny, nz and of the type of x, y, z (float)");
  EXPECT_EQ(transform_error("a.ply", ble + v + "property half w\nend_header\n" + pts),
            ": PLY header line 7: expected 'property TYPE NAME' with a PLY type, found 'property half w'");
  EXPECT_EQ(transform_error("a.ply", ble + "element vertex -1\nend_header\n"),
            ": PLY header line 3: expected 'element NAME COUNT'");
  EXPECT_EQ(transform_error("a.ply", ble + "element face 0\nend_header\n"), ": PLY header: no vertex element");
  EXPECT_EQ(transform_error("a.ply", ble + v + "frobnicate\nend_header\n"),
            ": PLY header line 7: unknown keyword 'frobnicate'");
}

TEST(CloudIoFiles, AnErrorLeavesTheOldOutput) {
  temp_dir dir;
  const std::string in = dir.write("in.xyz", "1 2 3\n4 5 6\n7 8\n");
  const std::string out = dir.write("out.xyz", "old\n");
  cloud_options opt;
  opt.chunk_points = 1;  // the first two points are written before the error
  EXPECT_THROW(transform_cloud(in, out, pose, opt), io_error);
  EXPECT_EQ(slurp(out), "old\n");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"in.xyz", "out.xyz"}));
}

TEST(CloudIoFiles, FormatsFromExtensionOrNamed) {
  EXPECT_EQ(cloud_format_of("a/b.XYZ"), cloud_format::xyz);
  EXPECT_EQ(cloud_format_of("b.txt"), cloud_format::xyz);
  EXPECT_EQ(cloud_format_of("b.npy"), cloud_format::npy);
  EXPECT_EQ(cloud_format_of("b.Ply"), cloud_format::ply);
  EXPECT_EQ(cloud_format_of("b.pcd"), cloud_format::automatic);
  EXPECT_EQ(cloud_format_of("dir.ply/b"), cloud_format::automatic);
  EXPECT_EQ(parse_cloud_format("ply"), cloud_format::ply);
  EXPECT_THROW(parse_cloud_format("pcd"), rigidbatch::error);
  EXPECT_EQ(transform_error("cloud.bin", "1 2 3\n"),
            ": cannot tell the point-cloud format from the extension (.xyz, .txt, .npy, .ply); name it (xyz, npy, "
            "ply)");
  // Named, the extension does not matter.
  temp_dir dir;
  const std::string in = dir.write("cloud.bin", "1 2 3\n");
  cloud_options opt;
  opt.fmt = cloud_format::xyz;
  EXPECT_EQ(transform_cloud(in, dir.file("o.bin"), pose, opt).points, 1u);
}

}  // namespace
}  // namespace rigidbatch::test
