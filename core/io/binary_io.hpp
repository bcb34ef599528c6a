#pragma once
// Raw binary reading and writing of plain values and vectors (host byte order), for checkpoints
// (core/run/checkpoint.hpp). A short or failed read throws std::runtime_error naming what.
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rbc::io {

template <class T>
void write_pod(std::ostream& o, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T read_pod(std::istream& i, const char* what) {
  static_assert(std::is_trivially_copyable_v<T>);
  T v{};
  if (!i.read(reinterpret_cast<char*>(&v), sizeof v)) throw std::runtime_error(std::string("checkpoint: cannot read ") + what);
  return v;
}

template <class T>
void write_vector(std::ostream& o, const std::vector<T>& v) {
  write_pod(o, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
std::vector<T> read_vector(std::istream& i, const char* what, std::uint64_t max_size = std::uint64_t{1} << 40) {
  const auto n = read_pod<std::uint64_t>(i, what);
  if (n > max_size) throw std::runtime_error(std::string("checkpoint: implausible size of ") + what);
  std::vector<T> v(n);
  if (n && !i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    throw std::runtime_error(std::string("checkpoint: cannot read ") + what);
  return v;
}

inline void write_string(std::ostream& o, const std::string& s) {
  write_vector(o, std::vector<char>(s.begin(), s.end()));
}
inline std::string read_string(std::istream& i, const char* what) {
  const auto v = read_vector<char>(i, what, std::uint64_t{1} << 30);
  return std::string(v.begin(), v.end());
}

}  // namespace rbc::io
