#pragma once
/// \file
/// \brief Checkpoint and restart: a versioned binary file holding a run's whole state, written
/// atomically, and the control a driver's time loop asks whether one is due (wall-time interval,
/// SIGINT/SIGTERM). Host code, no toml++ (the CUDA drivers include it); docs/robustness.md.
///
/// File (little-endian as written, checked on read):
///   "SPHDEMCK" | u32 version | u32 0x01020304 | u64 payload bytes | payload | u64 FNV-1a of payload
///   payload = sections: u32 name length | name | u32 element bytes | u64 count | count * element bytes
/// The meta.* sections name the driver, scalar type, dimension, policies and counts; the others
/// hold the state, as raw copies of trivially copyable values (the checkpoint is read back by
/// the same build: a different element size or count is refused, never reinterpreted).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "sphdem/io/csv.hpp"

namespace sphdem::io {

inline constexpr char kCheckpointMagic[8] = {'S', 'P', 'H', 'D', 'E', 'M', 'C', 'K'};
inline constexpr std::uint32_t kCheckpointVersion = 1;
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// \brief A checkpoint that cannot be used: names the file and the mismatch.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// \brief Thrown at a step boundary after SIGINT/SIGTERM, once the checkpoint is on disk;
/// run_driver prints it and exits with 128 + signal.
struct Interrupted : std::runtime_error {
  int signal;
  Interrupted(const std::string& what, int sig) : std::runtime_error(what), signal(sig) {}
};

namespace detail {
inline std::uint64_t fnv1a(const unsigned char* p, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}
inline std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  return fnv1a(reinterpret_cast<const unsigned char*>(s.data()), s.size(), h);
}

/// Copied as bytes: Eigen's fixed-size types are not trivially copyable by the trait, but plain.
template <class T>
inline constexpr bool plain = std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>;

/// The file around a payload: magic, version, byte-order mark, payload size, payload, checksum.
inline std::string checkpoint_frame(const std::string& payload) {
  std::string file(kCheckpointMagic, 8);
  const auto put = [&file](const auto& v) { file.append(reinterpret_cast<const char*>(&v), sizeof(v)); };
  put(kCheckpointVersion);
  put(std::uint32_t(0x01020304));
  put(std::uint64_t(payload.size()));
  file += payload;
  put(fnv1a(payload));
  return file;
}

inline volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" inline void on_stop_signal(int sig) {
  if (g_stop_signal != 0) _exit(128 + sig);  // a second signal: stop now, the last checkpoint stays
  g_stop_signal = sig;
}
}  // namespace detail

/// \brief Collects sections in memory, then writes the file atomically.
class CheckpointWriter {
 public:
  static constexpr bool saving = true;

  template <class T>
  void put(const std::string& name, const std::vector<T>& v) {
    static_assert(detail::plain<T>, "checkpoint sections hold plain values (no pointers, no owned memory)");
    add(name, sizeof(T), v.size(), v.data());
  }
  void put_string(const std::string& name, const std::string& s) { add(name, 1, s.size(), s.data()); }
  template <class T>
  void value(const std::string& name, T& v) {
    static_assert(detail::plain<T>, "checkpoint values are plain (no pointers, no owned memory)");
    add(name, sizeof(T), 1, &v);
  }
  template <class T>
  void host(const std::string& name, std::vector<T>& v, bool = false) { put(name, v); }
  /// A backend vector, copied to the host for the file.
  template <class Exec, class V>
  void vec(const std::string& name, V& v, bool = false) { put(name, Exec::to_host(v)); }
  void text(const std::string& name, std::string& s) { put_string(name, s); }

  /// The sections as they go into the file, without its frame (the restore fuzzer's seed).
  const std::string& payload() const { return payload_; }

  /// temp file + fsync + rename + fsync of the folder: a crash leaves the old checkpoint or the new one.
  void commit(const std::string& path) const {
    const std::string file = detail::checkpoint_frame(payload_);
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw std::runtime_error("cannot write checkpoint " + tmp + ": " + std::strerror(errno));
    std::size_t done = 0;
    while (done < file.size()) {
      const ssize_t w = ::write(fd, file.data() + done, file.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        throw std::runtime_error("cannot write checkpoint " + tmp + ": " + std::strerror(err) + " (disk full?)");
      }
      done += static_cast<std::size_t>(w);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
      const int err = errno;
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write checkpoint " + tmp + ": " + std::strerror(err));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
    const auto dir = std::filesystem::path(path).parent_path();
    const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY);
    if (dfd >= 0) {
      ::fsync(dfd);
      ::close(dfd);
    }
  }

 private:
  template <class T>
  static void append_pod(std::string& s, const T& v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void add(const std::string& name, std::size_t elem, std::size_t count, const void* data) {
    if (!names_.emplace(name, 0).second) throw std::logic_error("checkpoint section '" + name + "' written twice");
    append_pod(payload_, std::uint32_t(name.size()));
    payload_ += name;
    append_pod(payload_, std::uint32_t(elem));
    append_pod(payload_, std::uint64_t(count));
    payload_.append(static_cast<const char*>(data), elem * count);
  }
  std::string payload_;
  std::map<std::string, int> names_;
};

/// \brief Reads and checks a checkpoint file; sections are then asked for by name.
class CheckpointReader {
 public:
  static constexpr bool saving = false;

  explicit CheckpointReader(const std::string& path) : path_(path) {
    const std::string what = "checkpoint " + path;
    if (!std::filesystem::exists(path)) throw CheckpointError(what + ": not found");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CheckpointError(what + ": cannot open (permissions?)");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw CheckpointError(what + ": read error");
    const std::size_t head = 8 + 4 + 4 + 8;
    if (data_.size() < 8 || std::memcmp(data_.data(), kCheckpointMagic, 8) != 0)
      throw CheckpointError(what + ": not a sphdem checkpoint (no SPHDEMCK header)");
    if (data_.size() < head + 8)
      throw CheckpointError(what + ": truncated (" + std::to_string(data_.size()) + " bytes, the header alone is " +
                            std::to_string(head + 8) + ")");
    const auto version = pod<std::uint32_t>(8);
    if (version != kCheckpointVersion)
      throw CheckpointError(what + ": format version " + std::to_string(version) + ", this build reads version " +
                            std::to_string(kCheckpointVersion));
    if (pod<std::uint32_t>(12) != 0x01020304u) throw CheckpointError(what + ": written on a machine of other byte order");
    const auto payload = pod<std::uint64_t>(16);
    if (payload > data_.size() || data_.size() - head - 8 != payload)
      throw CheckpointError(what + ": truncated or padded (" + std::to_string(data_.size()) + " bytes, the header says " +
                            std::to_string(payload + head + 8) + ")");
    const auto sum = pod<std::uint64_t>(head + payload);
    if (sum != detail::fnv1a(reinterpret_cast<const unsigned char*>(data_.data()) + head, payload))
      throw CheckpointError(what + ": corrupt (checksum mismatch)");
    std::size_t at = head;
    const std::size_t end = head + payload;
    while (at < end) {
      auto need = [&](std::size_t n) {
        if (end - at < n) throw CheckpointError(what + ": corrupt (section runs past the end)");
      };
      need(4);
      const auto len = pod<std::uint32_t>(at);
      at += 4;
      need(std::size_t(len) + 12);  // in size_t: a length near 2^32 must not wrap
      std::string name = data_.substr(at, len);
      at += len;
      // Names are the writer's ASCII identifiers; anything else would reach the messages raw.
      for (const char c : name)
        if (c < 0x20 || c > 0x7e) throw CheckpointError(what + ": corrupt (a section name holds non-printable bytes)");
      const auto elem = pod<std::uint32_t>(at);
      const auto count = pod<std::uint64_t>(at + 4);
      at += 12;
      if (elem != 0 && count > (end - at) / elem) throw CheckpointError(what + ": corrupt (section '" + name + "' runs past the end)");
      sections_[name] = {elem, count, at};
      at += elem * count;
    }
  }

  const std::string& path() const { return path_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : sections_) out.push_back(kv.first);
    return out;
  }
  bool has(const std::string& name) const { return sections_.count(name) > 0; }

  /// Section `name` as values of T; `count` >= 0 requires that many.
  template <class T>
  std::vector<T> get(const std::string& name, long long count = -1) const {
    static_assert(detail::plain<T>, "checkpoint sections hold plain values (no pointers, no owned memory)");
    static_assert(!std::is_same_v<T, bool>, "checkpoint: no vector<bool>");
    const Section& s = find(name);
    if (s.elem != sizeof(T) || (count >= 0 && s.count != static_cast<std::uint64_t>(count)))
      throw CheckpointError("checkpoint " + path_ + ": '" + name + "' holds " + std::to_string(s.count) + " values of " +
                            std::to_string(s.elem) + " bytes, this run has " +
                            (count >= 0 ? std::to_string(count) : std::string("values")) + " of " +
                            std::to_string(sizeof(T)) + " bytes (the checkpoint does not match this build or scene)");
    std::vector<T> out(s.count);
    if (s.count) std::memcpy(static_cast<void*>(out.data()), data_.data() + s.at, s.count * sizeof(T));
    return out;
  }
  std::string get_string(const std::string& name) const {
    const Section& s = find(name);
    if (s.elem != 1) throw CheckpointError("checkpoint " + path_ + ": '" + name + "' is not text");
    return data_.substr(s.at, s.count);
  }
  template <class T>
  void value(const std::string& name, T& v) const {
    static_assert(detail::plain<T>, "checkpoint values are plain (no pointers, no owned memory)");
    const Section& s = find(name);
    if (s.elem != sizeof(T) || s.count != 1)
      throw CheckpointError("checkpoint " + path_ + ": '" + name + "' holds " + std::to_string(s.count) + " values of " +
                            std::to_string(s.elem) + " bytes, this run has one of " + std::to_string(sizeof(T)) +
                            " bytes (the checkpoint does not match this build or scene)");
    std::memcpy(static_cast<void*>(&v), data_.data() + s.at, sizeof(T));
  }
  /// A host vector; `strict`: the size must stay what the run built.
  template <class T>
  void host(const std::string& name, std::vector<T>& v, bool strict = false) const {
    v = get<T>(name, strict ? static_cast<long long>(v.size()) : -1);
  }
  /// A backend vector, filled from the file.
  template <class Exec, class V>
  void vec(const std::string& name, V& v, bool strict = false) const {
    using T = typename V::value_type;
    Exec::from_host(v, get<T>(name, strict ? static_cast<long long>(v.size()) : -1));
  }
  void text(const std::string& name, std::string& s) const { s = get_string(name); }

  /// Refuses the checkpoint when its meta.`key` differs from what this run has.
  void expect(const std::string& key, const std::string& have) const {
    const std::string got = has("meta." + key) ? get_string("meta." + key) : std::string("(none)");
    if (got != have)
      throw CheckpointError("checkpoint " + path_ + ": written with " + key + " = " + got + ", this run has " + have +
                            " (the checkpoint does not match this build or scene)");
  }

 private:
  struct Section {
    std::uint32_t elem;
    std::uint64_t count;
    std::size_t at;
  };
  template <class T>
  T pod(std::size_t at) const {
    T v;
    std::memcpy(&v, data_.data() + at, sizeof(T));
    return v;
  }
  const Section& find(const std::string& name) const {
    auto it = sections_.find(name);
    if (it == sections_.end())
      throw CheckpointError("checkpoint " + path_ + ": no section '" + name +
                            "' (written by another driver or build?)");
    return it->second;
  }
  std::string path_, data_;
  std::map<std::string, Section> sections_;
};

/// \brief What a run needs to checkpoint and restart: filled from the scene (Scene::checkpoint()).
struct CheckpointSettings {
  std::string dir;          ///< output folder; the file is dir/checkpoint.bin
  std::string driver;
  double interval_s = 600;  ///< wall seconds between checkpoints (0: only on a signal)
  bool restart = false;     ///< --restart: continue from dir/checkpoint.bin
  // How the scene was made, so that --restart rebuilds it: the scene file's text (not its
  // path: the file may change), the --set overrides, and a fingerprint of the built-in scene.
  std::string scene_file, scene_text, sets, fingerprint;
  std::string file() const { return (std::filesystem::path(dir) / kCheckpointFile).string(); }
};

/// Meta pair list of a checkpoint (driver-chosen keys: scalar, dim, kernel, model, counts...).
using CheckpointMeta = std::vector<std::pair<std::string, std::string>>;

/// Scalar type name for the meta.
template <class Real>
const char* scalar_name() {
  return sizeof(Real) == 4 ? "float" : "double";
}

/// Meta of a soil solver: scalar, dimension, kernel, constitutive model, options, counts.
template <class Soil>
CheckpointMeta soil_meta(const Soil& s) {
  using C = typename Soil::constitutive_type;
  std::string options;
  if (Soil::has_artificial_stress) options += "artificial_stress ";
  if (Soil::has_xsph) options += "xsph ";
  if (Soil::has_density_diffusion) options += "density_diffusion ";
  if (Soil::has_gradient_correction) options += "gradient_correction ";
  return {{"scalar", scalar_name<typename Soil::real_type>()},
          {"dim", std::to_string(Soil::dim)},
          {"kernel", Soil::kernel_type::name},
          {"model", std::string(C::name) + " (" + typeid(C).name() + ")"},
          {"soil_options", options.empty() ? "none" : options},
          {"particles", std::to_string(s.size())},
          {"soil_particles", std::to_string(s.soil_count())}};
}
/// Meta of a coupled solver: the soil's, the contact law and the bodies.
template <class Sim>
CheckpointMeta coupled_meta(Sim& sim) {
  auto m = soil_meta(sim.soil());
  if constexpr (Sim::has_dem) {
    m.emplace_back("contact", typeid(typename Sim::contact_type).name());
    m.emplace_back("bodies", std::to_string(sim.dem().n_bodies()));
    m.emplace_back("dem_particles", std::to_string(sim.dem().n_particles()));
  }
  return m;
}

/// \brief The time loop's side of checkpointing. A driver gives its meta and one generic
/// `state(ar)` lambda that saves or restores everything (solver, observers, loop counters);
/// `restore(state)` when restarting, `due()` at each step boundary, `save(state)` when due,
/// `finished()` at the end. CSV files opened through csv() continue where the checkpoint left
/// them (the writer must outlive the RunCheckpoint's last save).
class RunCheckpoint {
 public:
  RunCheckpoint(CheckpointSettings s, CheckpointMeta meta)
      : s_(std::move(s)), meta_(std::move(meta)), last_(std::chrono::steady_clock::now()) {
    struct sigaction sa {};
    sa.sa_handler = detail::on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    if (s_.restart) {
      reader_ = std::make_unique<CheckpointReader>(s_.file());
      for (const auto& [k, v] : meta_) reader_->expect(k, v);
      for (const auto& name : reader_->names())
        if (name.rfind("csv.", 0) == 0) csv_bytes_[name.substr(4)] = reader_->get<long>(name, 1)[0];
    }
  }

  const CheckpointSettings& settings() const { return s_; }
  /// True for a run continued by --restart.
  bool restarting() const { return s_.restart; }
  long written() const { return written_; }

  /// Restores the run: state(reader). The file's memory goes afterwards.
  template <class State>
  void restore(State&& state) {
    if (!reader_) throw std::logic_error("RunCheckpoint::restore: not restarting");
    state(*reader_);
    reader_.reset();
  }

  /// True when restarting from a checkpoint written before the time loop (while settling).
  bool settling() const { return reader_ && reader_->has("settle.in_progress"); }
  /// Restores a settling checkpoint; what follows the settling then runs as in a new run (no
  /// CSV or frame was written before the time loop, so nothing is continued).
  template <class State>
  void restore_settling(State&& state) {
    restore(state);
    s_.restart = false;
    csv_bytes_.clear();
  }

  /// A CSV output: new (header written) or, when restarting, cut back to its checkpointed length.
  std::unique_ptr<CsvWriter> csv(const std::string& name, const std::string& path, const std::vector<std::string>& columns) {
    std::unique_ptr<CsvWriter> out;
    if (!s_.restart) {
      out = std::make_unique<CsvWriter>(path, columns);
    } else {
      auto it = csv_bytes_.find(name);
      if (it == csv_bytes_.end())
        throw CheckpointError("checkpoint " + s_.file() + ": no length recorded for " + path + " (another driver or build?)");
      out = std::make_unique<CsvWriter>(path, columns, it->second);
    }
    tracked_.emplace_back(name, out.get());
    return out;
  }

  /// True at a step boundary when a checkpoint is due: the interval has passed or a signal came.
  bool due() const {
    if (detail::g_stop_signal != 0) return true;
    if (!(s_.interval_s > 0)) return false;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= s_.interval_s;
  }

  /// Writes the checkpoint (meta, run record, CSV lengths, state(writer)); after a signal, throws Interrupted.
  template <class State>
  void save(State&& state) {
    CheckpointWriter w;
    w.put_string("meta.driver", s_.driver);
    for (const auto& [k, v] : meta_) w.put_string("meta." + k, v);
    w.put_string("run.scene_file", s_.scene_file);
    w.put_string("run.scene_text", s_.scene_text);
    w.put_string("run.sets", s_.sets);
    w.put_string("run.fingerprint", s_.fingerprint);
    for (const auto& [name, c] : tracked_) {
      long b = c->bytes();
      w.value("csv." + name, b);
    }
    state(w);
    w.commit(s_.file());
    ++written_;
    last_ = std::chrono::steady_clock::now();
    if (const int sig = detail::g_stop_signal)
      throw Interrupted(std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") + ": checkpoint written to " + s_.file() +
                            "; continue with --restart " + s_.dir,
                        sig);
  }
  /// save(state) when due().
  template <class State>
  void step_boundary(State&& state) {
    if (due()) save(state);
  }

  /// The run finished: its checkpoint goes (a finished run is not restarted).
  void finished() {
    std::error_code ec;
    std::filesystem::remove(s_.file(), ec);
  }

 private:
  CheckpointSettings s_;
  CheckpointMeta meta_;
  std::chrono::steady_clock::time_point last_;
  std::unique_ptr<CheckpointReader> reader_;
  std::map<std::string, long> csv_bytes_;
  std::vector<std::pair<std::string, const CsvWriter*>> tracked_;
  long written_ = 0;
};

}  // namespace sphdem::io
