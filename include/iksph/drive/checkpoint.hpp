// Checkpoint and restart of a stepper: the complete dynamic state in one versioned, checksummed
// binary file, written atomically.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "iksph/core/stepper.hpp"
#include "iksph/io/csv.hpp"

namespace iksph {

namespace detail {

/// FNV-1a, 64 bit.
inline std::uint64_t fnv1a(const char* data, std::size_t n,
                           std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

/// Appends raw bytes of trivially laid out values (same build only: the fingerprint checks it).
class byte_writer {
 public:
  template <class T>
  void put(const T& v) {
    append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  [[nodiscard]] const std::vector<char>& bytes() const noexcept { return buf_; }

 private:
  void append(const char* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t old = buf_.size();
    buf_.resize(old + n);
    std::memcpy(buf_.data() + old, p, n);
  }
  std::vector<char> buf_;
};

class byte_reader {
 public:
  byte_reader(const std::string& b, std::string name) : b_(b), name_(std::move(name)) {}
  template <class T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(reinterpret_cast<char*>(&v), b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  /// Reads a vector whose length must be `expected` (or any length if expected == npos).
  template <class T>
  void get_vector(std::vector<T>& v, std::size_t expected, std::string_view field) {
    const auto n = get<std::uint64_t>();
    if (expected != static_cast<std::size_t>(-1) && n != expected)
      throw std::runtime_error("checkpoint '" + name_ + "': field '" + std::string(field) +
                               "' has " + std::to_string(n) + " entries, the stepper expects " +
                               std::to_string(expected) + " (a different scene?)");
    if (n > (b_.size() - at_) / sizeof(T))  // also guards n * sizeof(T) against overflow
      throw std::runtime_error("checkpoint '" + name_ + "' is truncated (field '" +
                               std::string(field) + "')");
    v.resize(n);
    if (n == 0) return;  // memcpy with the null data() of an empty vector is undefined
    std::memcpy(reinterpret_cast<char*>(v.data()), b_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  [[nodiscard]] bool done() const noexcept { return at_ == b_.size(); }

 private:
  void need(std::size_t n) const {
    if (b_.size() - at_ < n)
      throw std::runtime_error("checkpoint '" + name_ + "' is truncated (payload too short)");
  }
  const std::string& b_;
  std::string name_;
  std::size_t at_ = 0;
};

template <class T>
inline constexpr bool is_std_vector = false;
template <class T, class A>
inline constexpr bool is_std_vector<std::vector<T, A>> = true;
template <class T>
inline constexpr bool is_event_vector = false;
template <class S, int D>
inline constexpr bool is_event_vector<std::vector<fracture_event<S, D>>> = true;

/// Saves the fields a stepper visits (stepper::visit_state, base/hooks.hpp), in their order.
class state_writer {
 public:
  explicit state_writer(byte_writer& w) : w_(w) {}
  template <class T>
  void operator()(std::string_view, const T& v, bool = false) {
    if constexpr (is_event_vector<T>) {
      w_.put(static_cast<std::uint64_t>(v.size()));
      for (const auto& e : v) {
        w_.put(static_cast<std::uint64_t>(e.step)), w_.put(e.time), w_.put(e.pressure);
        w_.put(e.particle), w_.put(e.position), w_.put(static_cast<std::int32_t>(e.kind));
      }
    } else if constexpr (is_std_vector<T>) {
      w_.put_vector(v);
    } else {
      w_.put(v);
    }
  }

 private:
  byte_writer& w_;
};

/// Restores them: a vector keeps the length the freshly built stepper gave it unless the field is
/// marked resizable (shielding weights, events), so a checkpoint of another scene is refused.
class state_reader {
 public:
  explicit state_reader(byte_reader& r) : r_(r) {}
  template <class T>
  void operator()(std::string_view name, T& v, bool resizable = false) {
    if constexpr (is_event_vector<T>) {
      v.resize(static_cast<std::size_t>(r_.get<std::uint64_t>()));
      for (auto& e : v) {
        e.step = static_cast<std::size_t>(r_.get<std::uint64_t>());
        e.time = r_.get<decltype(e.time)>(), e.pressure = r_.get<decltype(e.pressure)>();
        e.particle = r_.get<decltype(e.particle)>(), e.position = r_.get<decltype(e.position)>();
        e.kind = static_cast<decltype(e.kind)>(r_.get<std::int32_t>());
      }
    } else if constexpr (is_std_vector<T>) {
      r_.get_vector(v, resizable ? static_cast<std::size_t>(-1) : v.size(), name);
    } else {
      v = r_.get<T>();
    }
  }

 private:
  byte_reader& r_;
};

inline constexpr char checkpoint_magic[8] = {'I', 'K', 'S', 'P', 'H', 'C', 'K', '1'};
// 2: fields in stepper::visit_state order; 3: the cubic-law model's node keys; 4: the
// shielding's cutters (tracker pair_cutters).
inline constexpr std::uint32_t checkpoint_version = 4;

template <class Config>
std::uint64_t checkpoint_fingerprint(const stepper<Config>& s) {
  const std::string name = typeid(Config).name();
  std::uint64_t h = fnv1a(name.data(), name.size());
  const std::uint64_t dims[] = {static_cast<std::uint64_t>(Config::dimension),
                                sizeof(typename Config::scalar_type), s.particles().size(),
                                s.particles().n_real};
  h = fnv1a(reinterpret_cast<const char*>(dims), sizeof(dims), h);
  const auto hh = s.policy().kernel.h();
  return fnv1a(reinterpret_cast<const char*>(&hh), sizeof(hh), h);
}

}  // namespace detail

/// Writes the complete dynamic state of `s` (every field `stepper::visit_state` visits: the
/// particles, the workspace as the last pass left it, the pair terms' fields, shielding weights,
/// events, time, step, and the policies' state such as the damping and the loading schedule's
/// balance time) to `path`
/// atomically (temporary name, then rename). Format: magic "IKSPHCK1", format version, a
/// fingerprint of the configuration type, dimension, scalar size, particle counts and h, the
/// payload size, the payload, and its FNV-1a 64 checksum. A checkpoint is meant for the same
/// build of the same program: it stores raw values, not a portable encoding.
template <class Config>
void write_checkpoint(const stepper<Config>& s, const std::filesystem::path& path) {
  detail::byte_writer payload;
  detail::state_writer writer(payload);
  s.visit_state(writer);
  const std::vector<char>& p = payload.bytes();
  detail::byte_writer head;
  for (char c : detail::checkpoint_magic) head.put(c);
  head.put(detail::checkpoint_version);
  head.put(detail::checkpoint_fingerprint(s));
  head.put(static_cast<std::uint64_t>(p.size()));
  const std::uint64_t sum = detail::fnv1a(p.data(), p.size());
  const std::vector<char>& h = head.bytes();
  std::string out(h.size() + p.size() + sizeof(sum), '\0');
  std::memcpy(out.data(), h.data(), h.size());
  if (!p.empty()) std::memcpy(out.data() + h.size(), p.data(), p.size());
  std::memcpy(out.data() + h.size() + p.size(), &sum, sizeof(sum));
  io::write_file_atomic(path, out);
}

/// Restores the state written by write_checkpoint into `s`, a stepper constructed from the same
/// scene and policies as the one that wrote it (same particle counts and configuration), so that
/// running on gives bit-identical results to the uninterrupted run. Throws std::runtime_error,
/// naming the file and the reason, for a missing, truncated, corrupt (checksum), foreign (magic),
/// newer (version) or mismatched (fingerprint, particle count) file; `s` is unchanged then.
template <class Config>
void read_checkpoint(stepper<Config>& s, const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint '" + name + "' cannot be opened");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t head = sizeof(detail::checkpoint_magic) + 4 + 8 + 8;
  if (bytes.size() < head + 8)
    throw std::runtime_error("checkpoint '" + name + "' is truncated (" +
                             std::to_string(bytes.size()) + " bytes)");
  if (std::memcmp(bytes.data(), detail::checkpoint_magic, sizeof(detail::checkpoint_magic)) != 0)
    throw std::runtime_error("checkpoint '" + name + "' is not an iksph checkpoint (bad magic)");
  detail::byte_reader hr(bytes, name);
  for (std::size_t k = 0; k < sizeof(detail::checkpoint_magic); ++k) (void)hr.get<char>();
  if (const auto v = hr.get<std::uint32_t>(); v != detail::checkpoint_version)
    throw std::runtime_error("checkpoint '" + name + "' has format version " + std::to_string(v) +
                             "; this build reads version " +
                             std::to_string(detail::checkpoint_version));
  if (hr.get<std::uint64_t>() != detail::checkpoint_fingerprint(s))
    throw std::runtime_error("checkpoint '" + name +
                             "' was written by a different configuration or scene (fingerprint "
                             "of the Config type, dimension, particle counts and h differs)");
  const auto size = hr.get<std::uint64_t>();
  if (bytes.size() != head + size + 8)
    throw std::runtime_error("checkpoint '" + name + "' is truncated or has trailing bytes (" +
                             std::to_string(bytes.size()) + " bytes, header says " +
                             std::to_string(head + size + 8) + ")");
  const std::string payload = bytes.substr(head, size);
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + head + size, sizeof(sum));
  if (sum != detail::fnv1a(payload.data(), payload.size()))
    throw std::runtime_error("checkpoint '" + name + "' is corrupt (checksum mismatch)");
  detail::byte_reader r(payload, name);
  auto backup = s;  // keep s unchanged if the payload does not fit
  try {
    detail::state_reader reader(r);
    s.visit_state(reader);
    s.restored();
    if (!r.done()) throw std::runtime_error("checkpoint '" + name + "' has unread payload bytes");
  } catch (...) {
    s = std::move(backup);
    throw;
  }
}

}  // namespace iksph
