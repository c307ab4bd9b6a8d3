// .xyz text clouds: the three numbers of each point line parsed, transformed in batches of
// chunk_points with the packed-xyz kernel, and printed shortest; everything else copied.
#include <charconv>
#include <cstring>
#include <string_view>
#include <vector>

#include "block_source.hpp"
#include "cloud_detail.hpp"
#include "rigidbatch/cloud.hpp"
#include "text_parse.hpp"

namespace rigidbatch::trajectory::detail {

namespace {

constexpr const char* names[] = {"x", "y", "z"};
constexpr std::size_t block_bytes = std::size_t(4) << 20;

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// One batch of lines of a block: the points packed, and for every line what is printed around
// them (a non-point line whole, or what followed z).
class batch {
 public:
  explicit batch(const cloud_pose& g) : g_(g) {}
  std::size_t points() const { return xyz_.size() / 3; }
  void add_point(const double (&p)[3], std::string_view tail) {
    xyz_.insert(xyz_.end(), p, p + 3);
    lines_.push_back({true, tail});
  }
  void add_other(std::string_view text) { lines_.push_back({false, text}); }
  // Transforms the points, prints the lines to out, and empties the batch.
  void flush(atomic_file& out, cloud_stats& stats) {
    const std::size_t n = points();
    if (n) se3_transform_points(g_.d, xyz_.data(), xyz_.data(), n, 3);
    text_.clear();
    std::size_t k = 0;
    char num[32];
    for (const auto& l : lines_) {
      if (l.point) {
        for (int c = 0; c < 3; ++c) {
          if (c) text_ += ' ';
          text_.append(num, std::to_chars(num, num + sizeof num, xyz_[3 * k + c]).ptr);
        }
        ++k;
      }
      text_.append(l.text.data(), l.text.size());
      text_ += '\n';
    }
    out.write(text_);
    stats.points += n;
    stats.bytes_written += text_.size();
    if (n) ++stats.chunks;
    xyz_.clear();
    lines_.clear();
  }

 private:
  struct line {
    bool point;
    std::string_view text;
  };
  const cloud_pose& g_;
  std::vector<double> xyz_;
  std::vector<line> lines_;
  std::string text_;
};

}  // namespace

void transform_xyz(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats) {
  block_source src(in, block_bytes);
  const std::size_t chunk = opt.chunk_points == 0 ? 1 : opt.chunk_points;
  batch b(g);
  const char *begin, *end;
  std::size_t line_no;
  while (src.next(begin, end, line_no)) {
    std::size_t lines = 0;
    for (const char* p = begin; p != end; ++line_no, ++lines) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      const char* e = nl ? nl : end;
      const char* next = nl ? nl + 1 : end;
      if (e != p && e[-1] == '\r') --e;
      const char* s = p;
      while (s != e && is_blank(*s)) ++s;
      if (s == e || *s == '#') {
        b.add_other({p, static_cast<std::size_t>(e - p)});
      } else {
        double v[3];
        for (int k = 0; k < 3; ++k) {
          while (s != e && is_blank(*s)) ++s;
          const char* f = s;
          while (s != e && !is_blank(*s) && *s != '#') ++s;
          std::string why;
          if (f == s)
            throw io_error(in + ":" + std::to_string(line_no) + ": expected 3 fields (x y z), found " +
                           std::to_string(k));
          if (!read_finite({f, static_cast<std::size_t>(s - f)}, v[k], why))
            throw io_error(in + ":" + std::to_string(line_no) + ": field " + std::to_string(k + 1) + " (" +
                           names[k] + "): " + why);
        }
        b.add_point(v, {s, static_cast<std::size_t>(e - s)});
        if (b.points() == chunk) b.flush(out, stats);
      }
      p = next;
    }
    // The lines point into the block, which the next read replaces.
    b.flush(out, stats);
    src.consumed_lines(lines);
    stats.bytes_read = src.bytes_returned();
  }
}

}  // namespace rigidbatch::trajectory::detail
