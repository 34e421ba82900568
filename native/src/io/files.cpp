// Files in and out: reading a whole file, and writing one so that it appears complete
// or not at all.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse::detail {

std::string load_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  // Read to the end in blocks: a FIFO or a device has no size to allocate up front.
  std::string bytes;
  const std::uintmax_t known = std::filesystem::file_size(path, ec);
  if (!ec) bytes.reserve(known + (1 << 20));  // a regular file: one allocation
  std::size_t size = 0;
  do {
    bytes.resize(size + (1 << 20));
    in.read(bytes.data() + size, static_cast<std::streamsize>(bytes.size() - size));
    size += static_cast<std::size_t>(in.gcount());
  } while (in);
  if (in.bad()) throw InputError(path + ": cannot read");
  bytes.resize(size);
  return bytes;
}

void check_length(const std::string& path, std::size_t size, std::size_t expected, const char* what,
                  const char* of, bool optional) {
  if (size == expected || (optional && size == 0)) return;
  throw InputError(path + ": " + what + " has " + std::to_string(size) + " entries for " +
                   std::to_string(expected) + " " + of);
}

OutputTarget output_target(const std::string& path) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) { return InputError(path + ": " + why); };
  if (path.empty()) throw InputError("the output path is empty");
  std::error_code ec;
  OutputTarget out{path};
  if (fs::is_symlink(fs::symlink_status(out.target, ec))) {
    out.target = fs::canonical(out.target, ec);  // follows every link of the chain
    if (ec) throw fail("is a symbolic link to nothing (" + ec.message() + ")");
  }
  const fs::file_status status = fs::status(out.target, ec);
  if (fs::is_character_file(status) || fs::is_fifo(status)) {
    out.in_place = true;
    return out;
  }
  if (fs::is_directory(status)) throw fail("is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw fail("exists and is not a regular file; it is not replaced");
  const fs::path dir = out.target.has_parent_path() ? out.target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw fail("directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw fail("directory '" + dir.string() + "' is not writable");
  const long name_max = pathconf(dir.c_str(), _PC_NAME_MAX);
  if (out.target.filename().string().size() > static_cast<std::size_t>(name_max > 0 ? name_max : NAME_MAX))
    throw fail("the file name is longer than the " + std::to_string(name_max > 0 ? name_max : NAME_MAX) +
               " bytes the directory allows");
  return out;
}

void write_file(const std::string& path, const std::string& content, const Progress* progress) {
  const auto cancelled = [&] { return progress && progress->cancelled(); };
  const auto fail = [&](int error) { return InputError(path + ": cannot write (" + std::strerror(error) + ")"); };
  // Writes everything and closes `file`; 0 on success, else the error.
  const auto put = [&](std::FILE* file) {
    const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
    const int error = written ? 0 : errno;
    return std::fclose(file) != 0 && written ? errno : error;
  };
  const OutputTarget out = output_target(path);
  if (cancelled()) throw Cancelled();
  if (out.in_place) {
    std::FILE* file = std::fopen(out.target.c_str(), "wb");
    if (!file) throw fail(errno);
    if (const int error = put(file)) throw fail(error);
    return;
  }
  std::random_device random;
  std::filesystem::path temporary;
  std::FILE* file = nullptr;
  for (int attempt = 0; attempt < 16 && !file; ++attempt) {
    char name[32];
    std::snprintf(name, sizeof name, ".semcollapse-%08x.tmp", static_cast<unsigned>(random()));
    temporary = out.target.parent_path() / name;
    file = std::fopen(temporary.c_str(), "wbx");  // "x": exclusive, never another writer's temporary
    if (!file && errno != EEXIST) break;
  }
  if (!file) throw fail(errno);
  int error = put(file);
  if (!error && !cancelled()) {
    if (std::rename(temporary.c_str(), out.target.c_str()) == 0) return;
    error = errno;
  }
  std::remove(temporary.c_str());
  if (cancelled()) throw Cancelled();
  throw fail(error);
}

}  // namespace semcollapse::detail

namespace semcollapse {

void check_output(const std::string& path) { detail::output_target(path); }

}  // namespace semcollapse
