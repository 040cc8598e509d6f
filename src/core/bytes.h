#pragma once
// Plain bytes for what a run sends between MPI ranks and keeps in a checkpoint: numbers in
// the machine's own byte order (a checkpoint is read back by the same build; its header
// says which), vectors with their length first. ByteReader checks every length against
// what is left, so a truncated or corrupt buffer is refused with BadBytes, never read past.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace stokeslux {

struct BadBytes : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  template <class T>
  void put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&x, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put_array(v.data(), v.size());
  }
  // n values, their count first.
  template <class T>
  void put_array(const T* data, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(n);
    append(data, n * sizeof(T));
  }
  void put_string(const std::string& s) { put_array(s.data(), s.size()); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void append(const void* p, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    if (n) std::memcpy(bytes_.data() + at, p, n);
  }
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : p_(data), left_(size) {}
  explicit ByteReader(const std::vector<std::uint8_t>& v) : ByteReader(v.data(), v.size()) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T x;
    take(&x, sizeof(T));
    return x;
  }
  // A vector of at most `most` values (more is corrupt: no allocation from a bad length).
  template <class T>
  std::vector<T> get_vector(std::size_t most) {
    const std::size_t n = get_count(most, sizeof(T));
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  // Exactly n values into `out`.
  template <class T>
  void get_exact(T* out, std::size_t n) {
    if (get<std::uint64_t>() != n) throw BadBytes("a table has the wrong size");
    take(out, n * sizeof(T));
  }
  std::string get_string(std::size_t most) {
    const std::size_t n = get_count(most, 1);
    std::string s(n, '\0');
    take(s.data(), n);
    return s;
  }
  std::size_t left() const { return left_; }

 private:
  std::size_t get_count(std::size_t most, std::size_t each) {
    const auto n = get<std::uint64_t>();
    if (n > most || n > left_ / each) throw BadBytes("a length is out of range");
    return static_cast<std::size_t>(n);
  }
  void take(void* out, std::size_t n) {
    if (n > left_) throw BadBytes("the data ends early");
    if (n) std::memcpy(out, p_, n);
    p_ += n;
    left_ -= n;
  }
  const std::uint8_t* p_;
  std::size_t left_;
};

}  // namespace stokeslux
