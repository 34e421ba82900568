// Private to the I/O unit: byte-order primitives, reading and writing whole files,
// shared by the PLY, LAS and glTF codecs, and the readers on a file's content.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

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

}  // namespace semcollapse::detail
