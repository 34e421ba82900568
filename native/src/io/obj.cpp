// Reading OBJ meshes through tinyobjloader's callback API, the only one of its APIs that tells
// objects (`o`) from groups (`g`). tinyobjloader walks the lines and says what each is; the
// numbers of `v` and `f` lines are read again here from the line's own text (the callback knows
// where it ends): tinyobjloader's parser rounds some decimals off by an ulp (a Lambert-93
// 6656944.32 reads 6656944.3199999994) and reads what is not a number as 0, where coordinates
// must come back exact and a bad file must be refused.
#include <tiny_obj_loader.h>

#include <climits>
#include <cmath>
#include <streambuf>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using detail::printable;

/// A read-only stream over the file's bytes: no copy, and the position of what has been read.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(const std::string& bytes) {
    char* begin = const_cast<char*>(bytes.data());  // the get area is only read
    setg(begin, begin, begin + bytes.size());
  }
  std::size_t position() const { return static_cast<std::size_t>(gptr() - eback()); }
  void stop() { setg(eback(), gptr(), gptr()); }  // the reader sees the end of the file
};

/// The tokens of a line after its keyword, split at spaces and tabs as tinyobjloader splits them.
std::vector<std::string_view> line_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (true) {
    pos = line.find_first_not_of(" \t", pos);
    if (pos == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t", pos), line.size());
    tokens.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  if (!tokens.empty()) tokens.erase(tokens.begin());  // the keyword
  return tokens;
}

std::string trimmed(const char* text) {
  const std::string_view name(text ? text : "");
  const std::size_t first = name.find_first_not_of(" \t\r\n"), last = name.find_last_not_of(" \t\r\n");
  return first == std::string_view::npos ? std::string() : std::string(name.substr(first, last - first + 1));
}

/// The reader's state, which tinyobjloader's callbacks fill.
class ObjReader {
 public:
  ObjReader(const std::string& path, const std::string& bytes, detail::ClassNames& names)
      : path_(path), bytes_(bytes), buffer_(bytes), names_(names) {}

  Mesh read() {
    tinyobj::callback_t callbacks;
    callbacks.vertex_cb = [](void* self, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t) {
      static_cast<ObjReader*>(self)->guarded([](ObjReader& r) { r.vertex(); });
    };
    callbacks.index_cb = [](void* self, tinyobj::index_t*, int) {
      static_cast<ObjReader*>(self)->guarded([](ObjReader& r) { r.face(); });
    };
    callbacks.usemtl_cb = [](void* self, const char* name, int) {
      static_cast<ObjReader*>(self)->guarded([name](ObjReader& r) { r.label_ = r.names_.label(trimmed(name)); });
    };
    callbacks.object_cb = [](void* self, const char*) {  // each `o` statement an object, whatever its name
      static_cast<ObjReader*>(self)->guarded([](ObjReader& r) { r.new_object_ = true; });
    };
    callbacks.group_cb = [](void* self, const char** names, int count) {
      std::string name;
      for (int i = 0; i < count; ++i) name += (i ? " " : "") + trimmed(names[i]);
      static_cast<ObjReader*>(self)->guarded([&name](ObjReader& r) {
        r.group_name_ = name.empty() ? "default" : name;
      });
    };
    std::istream stream(&buffer_);
    tinyobj::LoadObjWithCallback(stream, callbacks, this, nullptr, nullptr, nullptr);
    if (!error_.empty()) throw InputError(error_);
    if (mesh_.faces.empty()) throw InputError(path_ + ": no faces (not a mesh)");
    finish();
    return std::move(mesh_);
  }

 private:
  /// Runs a callback's work; the first InputError stops the reading, to be thrown once it returns.
  template <class Work>
  void guarded(Work&& work) {
    if (!error_.empty()) return;
    try {
      work(*this);
    } catch (const InputError& error) {
      error_ = error.what();
      buffer_.stop();
    }
  }

  /// The line tinyobjloader has just read: it ends where the stream stands, before its line break.
  std::string_view current_line() {
    std::size_t end = buffer_.position();
    if (end > 0 && bytes_[end - 1] == '\n') --end;
    if (end > 0 && bytes_[end - 1] == '\r') --end;
    const std::size_t before = std::string_view(bytes_).substr(0, end).find_last_of("\r\n");
    line_start_ = before == std::string_view::npos ? 0 : before + 1;
    return std::string_view(bytes_).substr(line_start_, end - line_start_);
  }

  InputError error(const std::string& why) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < line_start_; ++i)
      line += bytes_[i] == '\n' || (bytes_[i] == '\r' && (i + 1 == bytes_.size() || bytes_[i + 1] != '\n'));
    return InputError(path_ + ": OBJ line " + std::to_string(line) + ": " + why);
  }

  void vertex() {
    const std::vector<std::string_view> tokens = line_tokens(current_line());
    if (tokens.size() < 3) throw error("vertex with " + std::to_string(tokens.size()) + " coordinates");
    Vec3 p;
    for (std::size_t k = 0; k < tokens.size(); ++k) {  // x y z, then w or a colour
      const std::optional<double> value = detail::parse_number(tokens[k]);
      if (!value) throw error("bad number '" + printable(tokens[k]) + "'");
      if (k < 3 && !std::isfinite(*value)) throw error("non-finite coordinate '" + printable(tokens[k]) + "'");
      if (k < 3) p[k] = *value;
    }
    if (mesh_.vertices.size() == INT_MAX) throw error("more than 2^31 - 1 vertices");
    mesh_.vertices.push_back(p);
  }

  /// A corner "v", "v/vt", "v//vn" or "v/vt/vn": its vertex, counted from 1 or, negative, back from the last.
  int corner(std::string_view token) {
    const std::string_view text = token.substr(0, token.find('/'));
    const std::optional<long long> index = detail::parse_integer(text);
    if (!index) throw error("bad vertex index '" + printable(token) + "'");
    const long long count = static_cast<long long>(mesh_.vertices.size());
    const long long vertex = *index > 0 ? *index - 1 : count + *index;
    if (*index == 0 || vertex < 0 || vertex >= count)
      throw error("vertex index " + std::to_string(*index) + " out of range (" + std::to_string(count) +
                  " vertices so far)");
    return static_cast<int>(vertex);
  }

  void face() {
    const std::vector<std::string_view> tokens = line_tokens(current_line());
    if (tokens.size() < 3) throw error("face with " + std::to_string(tokens.size()) + " corners");
    if (new_object_) object_ = objects_++;  // numbered as they get faces: no id for an empty object
    new_object_ = false;
    if (group_name_) group_ = groups_.emplace(*group_name_, static_cast<int>(groups_.size())).first->second;
    group_name_.reset();
    const int first = corner(tokens[0]);
    int previous = corner(tokens[1]);
    for (std::size_t k = 2; k < tokens.size(); ++k) {  // a fan around the first corner
      const int current = corner(tokens[k]);
      mesh_.faces.push_back({first, previous, current});
      mesh_.face_labels.push_back(label_);
      face_objects_.push_back(object_);
      face_groups_.push_back(group_);
      previous = current;
    }
  }

  /// Instances from the objects, or from the groups when no face is in an object.
  void finish() {
    const auto any = [](const std::vector<int>& ids) {
      return std::any_of(ids.begin(), ids.end(), [](int id) { return id >= 0; });
    };
    mesh_.face_instances = std::move(any(face_objects_) ? face_objects_ : face_groups_);
    detail::drop_empty_semantics(mesh_);
    mesh_.double_precision = detail::needs_double(mesh_.vertices);
  }

  const std::string& path_;
  const std::string& bytes_;
  ViewBuffer buffer_;
  detail::ClassNames& names_;
  std::string error_;
  std::size_t line_start_ = 0;
  Mesh mesh_;
  int label_ = -1, object_ = -1, group_ = -1;
  int objects_ = 0;               ///< each `o` statement is an object of its own
  bool new_object_ = false;       ///< an `o` statement awaits its first face
  std::map<std::string, int> groups_;  ///< a group is its name: `g wall` again adds to wall
  std::optional<std::string> group_name_;  ///< of a `g` statement awaiting its first face
  std::vector<int> face_objects_, face_groups_;
};

}  // namespace

namespace detail {

Mesh read_obj_mesh(const std::string& path, const std::string& bytes, ClassNames& names) {
  return ObjReader(path, bytes, names).read();
}

}  // namespace detail
}  // namespace semcollapse
