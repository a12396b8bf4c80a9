// The run's state as bytes, for checkpoints (output/checkpoint.hpp): each class that holds state
// lists its fields once, in `template <class Archive> void archive(Archive& a)`, and the same list
// saves (StateWriter) and restores (StateReader) them. A field is plain data (copied bit for bit,
// doubles included, so a restored run continues exactly where the saved one was), a string, a
// vector, a pair, or a struct with its own archive().
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gsdem {

// A saved state that does not read back (cut short, or of another layout).
class StateReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_trivially_copyable_v<T>)
      bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    else
      const_cast<T&>(v).archive(*this);  // writing reads the fields only
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const T& x : v) put(x);
    }
  }
  template <class A, class B>
  void put(const std::pair<A, B>& v) {
    put(v.first);
    put(v.second);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  std::string bytes_;
};

class StateReader {
 public:
  StateReader(const char* data, std::size_t size) : at_(data), end_(data + size) {}
  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  bool at_end() const { return at_ == end_; }

 private:
  void take(void* to, std::size_t n) {
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    if (static_cast<std::size_t>(end_ - at_) < n) throw StateReadError("the saved state ends early");
    std::memcpy(to, at_, n);
    at_ += n;
  }
  std::size_t count(std::size_t element_size) {
    std::uint64_t n = 0;
    take(&n, sizeof n);
    // Every element takes at least a byte: a larger count is a damaged state, not a huge one.
    if (n > static_cast<std::uint64_t>(end_ - at_) / (element_size ? element_size : 1))
      throw StateReadError("the saved state holds an array longer than itself");
    return static_cast<std::size_t>(n);
  }
  template <class T>
  void get(T& v) {
    if constexpr (std::is_trivially_copyable_v<T>)
      take(&v, sizeof v);
    else
      v.archive(*this);
  }
  template <class T>
  void get(std::vector<T>& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      v.resize(count(sizeof(T)));
      take(v.data(), v.size() * sizeof(T));
    } else {
      v.resize(count(1));
      for (T& x : v) get(x);
    }
  }
  template <class A, class B>
  void get(std::pair<A, B>& v) {
    get(v.first);
    get(v.second);
  }
  void get(std::string& s) {
    s.resize(count(1));
    take(s.data(), s.size());
  }
  const char* at_;
  const char* end_;
};

}  // namespace gsdem
