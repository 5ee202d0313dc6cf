#pragma once
// The scene and summary of the study drivers: `landslide::Scene` and `landslide::Summary`.
//
// In the TBB build (g++) they are io::Scene and io::Summary. toml++ 3.3, which io::Scene
// parses with, does not compile under nvcc 13 (a generic lambda inside `if constexpr` in
// toml++/impl/table.h comes out of nvcc's front end as code g++ rejects), so a CUDA build
// (SPHDEM_LANDSLIDE_CUDA) sees HostScene and HostSummary instead: the calls the drivers
// make, forwarded to an io::Scene / io::Summary in landslide_host.cpp, which g++ compiles
// and the CUDA target links. Only nlohmann::json, which nvcc compiles, crosses over.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sphdem::io {
class Scene;
class Summary;
}  // namespace sphdem::io

namespace landslide {

/// \brief The part of io::Scene the study drivers use, without toml++ in the header.
class HostScene {
 public:
  static HostScene from_args(int argc, char** argv, const std::string& driver, const std::string& default_toml);
  /// Defined for double, int, bool and std::string (landslide_host.cpp).
  template <class T>
  T get(const std::string& key, const T& fallback) const;
  std::vector<double> get_array(const std::string& key, const std::vector<double>& fallback) const;
  void reject_unknown() const;
  std::string out_dir() const;
  std::string path(const std::string& file) const;
  const sphdem::io::Scene& scene() const { return *impl_; }

 private:
  std::shared_ptr<sphdem::io::Scene> impl_;
};

/// \brief io::Summary behind the same calls; the HostScene must outlive it.
class HostSummary {
 public:
  explicit HostSummary(const HostScene& scene);
  nlohmann::json& operator[](const std::string& key);
  double elapsed_s() const;
  void write() const;

 private:
  std::shared_ptr<sphdem::io::Summary> impl_;
};

}  // namespace landslide

#if defined(SPHDEM_LANDSLIDE_CUDA)
namespace landslide {
using Scene = HostScene;
using Summary = HostSummary;
}  // namespace landslide
#else
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
namespace landslide {
using Scene = sphdem::io::Scene;
using Summary = sphdem::io::Summary;
}  // namespace landslide
#endif
