#pragma once
/// \file
/// \brief summary.json of a driver run: the inputs used plus observables.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "sphdem/io/scene.hpp"

namespace sphdem::io {

/// \brief Observables of one run; `write()` adds every scene value used.
class Summary {
 public:
  explicit Summary(const Scene& scene) : scene_(scene), start_(std::chrono::steady_clock::now()) {}

  nlohmann::json& operator[](const std::string& key) { return data_[key]; }
  const nlohmann::json& data() const { return data_; }

  /// Seconds since the Summary was made (the driver's wall time).
  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  /// Writes out_dir/summary.json atomically (temporary file, then rename), so
  /// a reader never sees half a file. Call it as often as useful.
  void write() const {
    nlohmann::json out = data_;
    out["driver"] = scene_.driver();
    out["inputs"] = scene_.inputs();
    if (!scene_.scene_file().empty()) out["scene_file"] = scene_.scene_file();
    if (!scene_.overrides().empty()) out["overrides"] = scene_.overrides();
    if (!out.contains("wall_s")) out["wall_s"] = elapsed_s();
    const std::string path = scene_.path("summary.json");
    const std::string tmp = path + ".tmp";
    {
      std::ofstream f(tmp);
      if (!f) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
      // error_handler::replace: a string that is not UTF-8 (a --set value) must not throw here.
      f << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
      f.close();
      // A failed write (disk full) must not replace the summary of an earlier write.
      if (!f) {
        const int err = errno;
        std::filesystem::remove(tmp);
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(err) + " (disk full?)");
      }
    }
    std::filesystem::rename(tmp, path);
  }

 private:
  const Scene& scene_;
  std::chrono::steady_clock::time_point start_;
  nlohmann::json data_ = nlohmann::json::object();
};

}  // namespace sphdem::io
