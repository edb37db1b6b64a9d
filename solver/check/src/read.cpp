#include "read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

namespace check {
namespace {

using nlohmann::json;

// nlohmann-json's SAX interface, building the value as its own DOM parser
// does, but refusing what that parser lets through: a repeated key (the
// last would win, so a certificate could show one psi and be checked
// against another), a CBOR byte string, and nesting beyond kMaxDepth (the
// CBOR reader recurses once a level, so a deep file would overflow the
// stack before any check).
class StrictBuilder {
 public:
  json& result() { return root_; }
  const std::string& error() const { return error_; }

  bool null() { return add(json(nullptr)); }
  bool boolean(bool v) { return add(json(v)); }
  bool number_integer(json::number_integer_t v) { return add(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return add(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return add(json(v)); }
  bool string(json::string_t& v) { return add(json(std::move(v))); }
  bool binary(json::binary_t&) { return fail("a CBOR byte string, which no certificate holds"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Level& top = stack_.back();
    if (!top.keys.insert(k).second) return fail("the key \"" + printable(k) + "\" appears twice");
    key_ = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const json::exception& e) {
    if (error_.empty()) error_ = e.what();
    return false;
  }

 private:
  struct Level {
    json* node;
    std::size_t count = 0;
    std::set<std::string> keys;
  };

  // The open container's name: path_[i] names the container at stack_[i].
  std::string where() const {
    std::string out;
    for (std::size_t i = 1; i < stack_.size() && i < path_.size(); ++i) out += path_[i];
    return out.empty() ? "the top level" : out.substr(out[0] == '.' ? 1 : 0);
  }

  bool fail(const std::string& what) {
    if (error_.empty()) error_ = where() + ": " + what;
    return false;
  }

  // Where the next value goes, and its name in messages.
  json* place(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      path_.assign(1, "");
      return &root_;
    }
    Level& top = stack_.back();
    if (top.node->is_array()) {
      path_.resize(stack_.size() + 1);
      path_.back() = "[" + std::to_string(top.count++) + "]";
      top.node->push_back(std::move(v));
      return &top.node->back();
    }
    path_.resize(stack_.size() + 1);
    path_.back() = "." + printable(key_);
    json& slot = (*top.node)[key_];
    slot = std::move(v);
    return &slot;
  }

  bool add(json&& v) {
    place(std::move(v));
    return true;
  }

  bool open(json&& v) {
    if (stack_.size() >= kMaxDepth) {
      return fail("nested more than " + std::to_string(kMaxDepth) + " deep (a certificate nests 6 deep)");
    }
    json* node = place(std::move(v));
    stack_.push_back(Level{node, 0, {}});
    return true;
  }

  bool close() {
    stack_.pop_back();
    path_.resize(stack_.size() + 1);
    return true;
  }

  json root_;
  std::vector<Level> stack_;
  std::vector<std::string> path_;
  std::string key_;
  std::string error_;
};

}  // namespace

std::string printable(const std::string& s, std::size_t max) {
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (out.size() > max) return out + "...";
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

json parse_certificate(const std::string& bytes) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool text = first != std::string::npos && bytes[first] == '{';
  StrictBuilder builder;
  const bool ok = json::sax_parse(bytes, &builder, text ? json::input_format_t::json : json::input_format_t::cbor,
                                  /*strict=*/true);
  if (!ok) {
    throw Unreadable(std::string(text ? "JSON" : "CBOR") + ": " +
                     (builder.error().empty() ? "not well formed" : builder.error()));
  }
  return std::move(builder.result());
}

json read_certificate(const std::string& path) {
  // A directory, a device (/dev/zero: endless), a FIFO (open would wait
  // for a writer) or a socket is refused before it is opened.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Unreadable(std::string("cannot open the file: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw Unreadable("not a regular file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Unreadable(std::string("cannot open the file: ") + std::strerror(errno));
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    ::close(fd);
    throw Unreadable("not a regular file");
  }
  // Read to the end, whatever st_size says (/proc files say 0), but never
  // more than the cap.
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw Unreadable(std::string("cannot read the file: ") + std::strerror(e));
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > kMaxCertificateBytes) {
      ::close(fd);
      throw Unreadable("larger than " + std::to_string(kMaxCertificateBytes >> 20) +
                       " MiB, the largest certificate this checker reads");
    }
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return parse_certificate(bytes);
}

}  // namespace check
