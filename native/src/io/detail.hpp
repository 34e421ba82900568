// Private to the I/O unit: byte-order primitives, reading and writing whole files,
// shared by the PLY, LAS and glTF codecs, the readers on a file's content, and what the
// mesh readers share (read.cpp): number parsing, text tokens, welding, class names.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "semcollapse/io.hpp"

namespace semcollapse::detail {

constexpr bool host_big_endian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

/// The T stored at p (unaligned) in the given byte order.
template <class T>
T load(const char* p, bool big_endian) {
  std::array<char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), p, sizeof(T));
  if (big_endian != host_big_endian) std::reverse(bytes.begin(), bytes.end());
  T value;
  std::memcpy(&value, bytes.data(), sizeof(T));
  return value;
}

/// Appends `value` to `out` in the given byte order.
template <class T>
void store(std::string& out, T value, bool big_endian) {
  std::array<char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), &value, sizeof(T));
  if (big_endian != host_big_endian) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), sizeof(T));
}

/// A little-endian binary number type (glTF's accessor and metadata components): its size in
/// bytes, whether signed, whether floating point.
struct BinaryScalar {
  int size = 0;
  bool is_signed = false, is_float = false;
  /// The value at p (unaligned) as a double; 64-bit integers beyond 2^53 are rounded.
  double load_at(const char* p) const {
    if (is_float) return size == 4 ? double(load<float>(p, false)) : load<double>(p, false);
    switch (size) {
      case 1: return is_signed ? double(load<std::int8_t>(p, false)) : double(load<std::uint8_t>(p, false));
      case 2: return is_signed ? double(load<std::int16_t>(p, false)) : double(load<std::uint16_t>(p, false));
      case 4: return is_signed ? double(load<std::int32_t>(p, false)) : double(load<std::uint32_t>(p, false));
    }
    return is_signed ? double(load<std::int64_t>(p, false)) : double(load<std::uint64_t>(p, false));
  }
};

/// Property names match case-insensitively ("Classification" is "classification").
inline bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

/// Text from a file as it may appear in a message: bytes other than printable ASCII
/// (terminal escapes, NUL, line breaks) as \xNN, and at most `limit` bytes of it.
inline std::string printable(std::string_view text, std::size_t limit = 40) {
  std::string out;
  for (const char c : text.substr(0, limit)) {
    if (c >= 0x20 && c < 0x7f) {
      out += c;
    } else {
      static const char hex[] = "0123456789abcdef";
      const auto byte = static_cast<unsigned char>(c);
      out += {'\\', 'x', hex[byte >> 4], hex[byte & 15]};
    }
  }
  if (text.size() > limit) out += "...";
  return out;
}

/// A file's whole content; InputError naming `path` when it is missing, a directory or unreadable.
/// Reads to the end in blocks, so a FIFO or a device works too.
std::string load_file(const std::string& path);

/// A per-face or per-point array must have one entry each; an optional one may be empty.
void check_length(const std::string& path, std::size_t size, std::size_t expected, const char* what,
                  const char* of, bool optional);

/// What writing `path` creates: `target` is the path itself or, for a symbolic link,
/// the file it leads to; `in_place` for a character device or FIFO, written through
/// (replacing /dev/null with a regular file would break the system).
struct OutputTarget {
  std::filesystem::path target;
  bool in_place = false;
};

/// InputError when `path` cannot be written (no directory, a directory, not writable, ...).
OutputTarget output_target(const std::string& path);

/// Writes `content` to `path`. A regular file is written to a new temporary beside
/// it (a short name of its own, so that any valid output name works), then renamed
/// over it, so that readers never see a partial file and a failure or a
/// cancellation leaves nothing behind.
void write_file(const std::string& path, const std::string& content, const Progress* progress);

/// Whether `bytes` start as a PLY file does.
bool has_ply_magic(const std::string& bytes);

/// The readers behind read_mesh_bytes and read_points_bytes, on a file's whole content
/// `bytes` (`path` names it in messages).
Mesh read_ply_mesh(const std::string& path, const std::string& bytes);
PointCloud read_ply_points(const std::string& path, const std::string& bytes, const PointReadOptions& options);

/// Points of a LAS file whose whole content is `bytes` (starting with "LASF").
PointCloud read_las_points(const std::string& path, const std::string& bytes,
                           const PointReadOptions& options);

// ---- What the mesh readers share (read.cpp) ----

/// The number the whole of `token` spells (a leading '+' allowed, "nan" and "inf" too: callers
/// check finiteness); nothing for anything else.
std::optional<double> parse_number(std::string_view token);
/// The integer the whole of `token` spells (a leading '+' allowed); nothing for anything else.
std::optional<long long> parse_integer(std::string_view token);

/// The whitespace-separated tokens of a text, with their line numbers. With `comments`, '#'
/// starts a comment to the end of its line.
class TextTokens {
 public:
  TextTokens(std::string_view text, bool comments) : text_(text), comments_(comments) {}
  /// The next token, on this line or a later one; empty at the end of the text.
  std::string_view next();
  /// Whether the current line holds another token.
  bool more_on_line();
  /// Drops the rest of the current line.
  void skip_line();
  /// The line of the last token given (1 for the first).
  int line() const { return line_; }

 private:
  void skip_blanks(bool across_lines);
  std::string_view text_;
  bool comments_;
  std::size_t pos_ = 0;
  int line_ = 1, next_line_ = 1;
};

/// Vertices from corners: corners at identical positions (+0 and -0 alike) become one vertex.
class Welder {
 public:
  /// The vertex at `position`, added when it is new.
  int add(const Vec3& position);
  std::vector<Vec3>& vertices() { return vertices_; }
  /// Corners given that an earlier vertex took.
  std::size_t welded() const { return corners_ - vertices_.size(); }

 private:
  struct Hash {
    std::size_t operator()(const Vec3& p) const;
  };
  struct Same {
    bool operator()(const Vec3& a, const Vec3& b) const { return a == b; }
  };
  std::vector<Vec3> vertices_;
  std::unordered_map<Vec3, int, Hash, Same> index_;
  std::size_t corners_ = 0;
};

/// Class names of a file to labels, through a table that grows by the names it lacks.
class ClassNames {
 public:
  explicit ClassNames(ClassTable table) : table_(std::move(table)) {}
  /// The label of a class name: the table's class (ClassTable::find), else a new class (ClassTable::add),
  /// reported. -1 for an empty name, and for "unknown" when the table has no such class.
  int label(const std::string& name);
  /// A file names class `id`: added with that name when the table lacks the id (-1 aside).
  void name(int id, const std::string& name);
  const ClassTable& table() const { return table_; }
  const std::map<std::string, int>& added() const { return added_; }

 private:
  ClassTable table_;
  std::map<std::string, int> added_;
};

/// Whether coordinates need doubles: some value is not exactly a float.
bool needs_double(const std::vector<Vec3>& vertices);

/// Drops face_labels (face_instances) in which every face has -1: the file gave none.
void drop_empty_semantics(Mesh& mesh);

/// The mesh readers, on a file's whole content `bytes` (`path` names it in messages).
Mesh read_obj_mesh(const std::string& path, const std::string& bytes, ClassNames& names);
bool has_off_magic(const std::string& bytes);
Mesh read_off_mesh(const std::string& path, const std::string& bytes);
/// Whether `bytes` are an ascii STL (starting with "solid"), or a binary one by their size
/// (84 bytes and 50 a triangle, the count at byte 80), which a binary header may start with "solid" too.
bool is_ascii_stl(const std::string& bytes);
bool has_binary_stl_size(const std::string& bytes);
Mesh read_stl_mesh(const std::string& path, const std::string& bytes, bool binary, std::size_t& welded);
Mesh read_gltf_mesh(const std::string& path, const std::string& bytes, ClassNames& names, std::size_t& welded);

// ---- What the LAS and LAZ readers share (las.cpp, laz.cpp) ----

/// Where a LAS file's points are and how to decode them, from its public header.
struct LasLayout {
  int format = 0;           ///< point data format 0-10, compression bits taken off
  bool compressed = false;  ///< LAZ: bit 7 or 6 of the format byte set
  std::size_t header_size = 0, record_length = 0, data_offset = 0;
  std::uint32_t vlr_count = 0;
  std::uint64_t count = 0;
  Vec3 scale, offset;
};

/// Whether a file starting with "LASF" is LAZ: its point data format has a compression bit.
bool is_laz(const std::string& bytes);

/// The layout of `bytes`, every field checked against the file's size and the specification
/// (all the points of an uncompressed file there). InputError naming `path`.
LasLayout parse_las_header(const std::string& path, const std::string& bytes);

/// An empty cloud for `layout`'s points (room for at most `reserve`), after checking the
/// options as LAS has it: labels in 'classification' only, no instances.
PointCloud start_las_cloud(const std::string& path, const LasLayout& layout, const PointReadOptions& options,
                           std::size_t reserve);

/// Which LAS classes (0-255) are noise: the options' noise labels.
using NoiseMask = std::array<bool, 256>;
NoiseMask noise_mask(const PointReadOptions& options);

/// Appends a point: the record's integer X, Y, Z scaled and offset, labeled with the class in
/// its classification byte (formats 0-5: the low 5 bits; the top 3 are flags); a point flagged
/// withheld is counted in cloud.withheld instead, a point of a noise class in cloud.noise.
void add_las_point(PointCloud& cloud, const LasLayout& layout, const NoiseMask& noise,
                   const std::array<std::int32_t, 3>& xyz, std::uint8_t classification, bool withheld);

/// Points of a LAZ file whose whole content is `bytes`, decompressed with the vendored LASzip.
PointCloud read_laz_points(const std::string& path, const std::string& bytes, const PointReadOptions& options);

}  // namespace semcollapse::detail
