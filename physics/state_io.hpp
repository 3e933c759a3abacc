// StateWriter / StateReader: the bytes of Backend::save_state. Values are copied bit for bit
// (a restored double is the very same double); vectors and strings carry their length. A reader
// that runs past the end or meets a wrong tag throws StateError, so a truncated or foreign file
// is refused instead of read as garbage.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace lahaut {

struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<uint64_t>(v.size());
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T) * v.size());
    if (!v.empty()) std::memcpy(bytes_.data() + at, v.data(), sizeof(T) * v.size());
  }
  void put(const std::string& s) { put(std::vector<char>(s.begin(), s.end())); }
  // A four-letter section mark, checked on reading.
  void tag(const char (&t)[5]) { put<uint32_t>(code(t)); }

  std::vector<uint8_t>& bytes() { return bytes_; }
  static uint32_t code(const char (&t)[5]) {
    return uint32_t(uint8_t(t[0])) | uint32_t(uint8_t(t[1])) << 8 | uint32_t(uint8_t(t[2])) << 16 |
           uint32_t(uint8_t(t[3])) << 24;
  }

 private:
  std::vector<uint8_t> bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::vector<uint8_t>& bytes) : bytes_(bytes) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  void get(T& v) {
    v = get<T>();
  }
  template <class T>
  void get(std::vector<T>& v) {
    const uint64_t n = get<uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) throw StateError("state truncated (an array runs past the end)");
    v.resize(n);
    if (n) std::memcpy(v.data(), take(sizeof(T) * n), sizeof(T) * n);
  }
  void get(std::string& s) {
    std::vector<char> c;
    get(c);
    s.assign(c.begin(), c.end());
  }
  void expect(const char (&t)[5]) {
    if (get<uint32_t>() != StateWriter::code(t))
      throw StateError(std::string("state malformed: section '") + t + "' expected");
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const uint8_t* take(size_t n) {
    if (n > bytes_.size() - at_) throw StateError("state truncated");
    const uint8_t* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::vector<uint8_t>& bytes_;
  size_t at_ = 0;
};

}  // namespace lahaut
