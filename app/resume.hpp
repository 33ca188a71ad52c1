// Checkpoints of an app run and their resumption (`[output] checkpoint_every`, `iksph resume`).
//
// checkpoint.bin in the results folder holds the stepper's checkpoint (iksph/drive/checkpoint.hpp:
// every dynamic field, bit for bit) and the run loop's own state: the pressure history so far,
// the VTU frames of the PVD series, the stop step and reason, the wall and CPU time spent. It is
// written atomically; the one before it is kept as checkpoint.prev.bin until the new one is
// complete, so a run killed at any moment leaves one whole checkpoint. A finished run removes
// both. Same build only, as the stepper's checkpoint.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "iksph/drive/checkpoint.hpp"
#include "iksph/io/csv.hpp"

#include "output.hpp"

namespace iksph_app {

/// The run loop's state at a checkpoint (besides the stepper's).
struct loop_state {
  std::vector<history_row> history;
  std::vector<std::pair<double, std::string>> frames;  ///< the PVD series
  std::size_t last_frame = 0, analysed_events = 0, stop_at = 0, runaway_events = 0;
  std::string reason;
  double seconds = 0, cpu_seconds = 0;  ///< spent up to the checkpoint, all sessions
};

namespace resume_files {
inline constexpr const char* current = "checkpoint.bin";
inline constexpr const char* previous = "checkpoint.prev.bin";
inline constexpr const char* stepper_part = "checkpoint.stepper.tmp";  ///< transient
inline constexpr const char* record = "resume.toml";  ///< the scene file and resolution of a run
}  // namespace resume_files

/// `t` as a TOML basic string (quoted, backslashes, quotes and control characters escaped).
inline std::string toml_string(const std::string& t) {
  std::string r = "\"";
  for (const char c : t) {
    if (c == '"' || c == '\\') {
      r += '\\', r += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(c));
      r += b;
    } else {
      r += c;
    }
  }
  return r + "\"";
}

namespace detail {

inline constexpr char app_magic[8] = {'I', 'K', 'S', 'P', 'H', 'A', 'P', '1'};

class packer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    s_.append(p, sizeof(T));
  }
  void put_string(const std::string& t) {
    put(std::uint64_t(t.size()));
    s_ += t;
  }
  std::string& str() { return s_; }

 private:
  std::string s_;
};

class unpacker {
 public:
  unpacker(const std::string& s, std::size_t at, std::string name)
      : s_(s), at_(at), name_(std::move(name)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, s_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string t = s_.substr(at_, n);
    at_ += n;
    return t;
  }
  void need(std::size_t n) const {
    if (at_ + n > s_.size()) throw std::runtime_error(name_ + ": truncated");
  }

 private:
  const std::string& s_;
  std::size_t at_;
  std::string name_;
};

inline std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + p.string() + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Parses checkpoint file `p`: the stepper's part goes to `stepper_out`, the loop state is
/// returned. Throws std::runtime_error naming the file for a foreign, truncated or corrupt one.
inline loop_state parse_checkpoint(const std::filesystem::path& p, std::string& stepper_out) {
  const std::string b = read_all(p);
  const std::string name = "checkpoint '" + p.string() + "'";
  if (b.size() < sizeof app_magic + 16 || std::memcmp(b.data(), app_magic, sizeof app_magic) != 0)
    throw std::runtime_error(name + ": not an iksph app checkpoint");
  std::uint64_t sum = 0;
  std::memcpy(&sum, b.data() + b.size() - 8, 8);
  if (iksph::detail::fnv1a(b.data(), b.size() - 8) != sum)
    throw std::runtime_error(name + ": checksum mismatch (truncated or corrupt)");
  unpacker u(b, sizeof app_magic, name);
  stepper_out = u.get_string();
  loop_state st;
  st.history.resize(u.get<std::uint64_t>());
  for (auto& r : st.history) r = u.get<history_row>();
  st.frames.resize(u.get<std::uint64_t>());
  for (auto& [t, f] : st.frames) t = u.get<double>(), f = u.get_string();
  st.last_frame = u.get<std::uint64_t>(), st.analysed_events = u.get<std::uint64_t>();
  st.stop_at = u.get<std::uint64_t>(), st.runaway_events = u.get<std::uint64_t>();
  st.reason = u.get_string();
  st.seconds = u.get<double>(), st.cpu_seconds = u.get<double>();
  return st;
}

}  // namespace detail

/// Writes the checkpoint of stepper `s` and loop state `st` into `dir` (file comment).
template <class Stepper>
void write_run_checkpoint(const std::filesystem::path& dir, const Stepper& s,
                          const loop_state& st) {
  namespace fs = std::filesystem;
  const fs::path part = dir / resume_files::stepper_part;
  iksph::write_checkpoint(s, part);
  detail::packer k;
  k.str().append(detail::app_magic, sizeof detail::app_magic);
  k.put_string(detail::read_all(part));
  fs::remove(part);
  k.put(std::uint64_t(st.history.size()));
  for (const auto& r : st.history) k.put(r);
  k.put(std::uint64_t(st.frames.size()));
  for (const auto& [t, f] : st.frames) k.put(t), k.put_string(f);
  k.put(std::uint64_t(st.last_frame)), k.put(std::uint64_t(st.analysed_events));
  k.put(std::uint64_t(st.stop_at)), k.put(std::uint64_t(st.runaway_events));
  k.put_string(st.reason);
  k.put(st.seconds), k.put(st.cpu_seconds);
  k.put(iksph::detail::fnv1a(k.str().data(), k.str().size()));
  std::error_code ec;
  if (fs::exists(dir / resume_files::current))
    fs::rename(dir / resume_files::current, dir / resume_files::previous, ec);
  if (ec)
    throw std::runtime_error("cannot keep the previous checkpoint in '" + dir.string() +
                             "': " + ec.message());
  iksph::io::write_file_atomic(dir / resume_files::current, k.str());
}

/// Restores the last whole checkpoint in `dir` into stepper `s` (built from the same scene):
/// checkpoint.bin, else checkpoint.prev.bin; nullopt when there is none. Throws
/// std::runtime_error naming the file when a checkpoint exists but cannot be used.
template <class Stepper>
std::optional<loop_state> read_run_checkpoint(const std::filesystem::path& dir, Stepper& s) {
  namespace fs = std::filesystem;
  std::string why;
  for (const char* name : {resume_files::current, resume_files::previous}) {
    const fs::path p = dir / name;
    if (!fs::exists(p)) continue;
    try {
      std::string stepper_part;
      loop_state st = detail::parse_checkpoint(p, stepper_part);
      const fs::path part = dir / resume_files::stepper_part;
      iksph::io::write_file_atomic(part, stepper_part);
      try {
        iksph::read_checkpoint(s, part);
      } catch (...) {
        fs::remove(part);
        throw;
      }
      fs::remove(part);
      return st;
    } catch (const std::exception& e) {
      why += std::string(why.empty() ? "" : "; ") + e.what();
    }
  }
  if (!why.empty()) throw std::runtime_error(why);
  return std::nullopt;
}

/// Removes a finished run's checkpoints (and any transient left by a kill).
inline void remove_run_checkpoints(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* name :
       {resume_files::current, resume_files::previous, resume_files::stepper_part})
    for (const std::string suffix : {"", ".tmp"}) fs::remove(dir / (name + suffix), ec);
}

}  // namespace iksph_app
