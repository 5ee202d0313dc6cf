// HostScene and HostSummary (landslide_scene.hpp): io::Scene and io::Summary compiled by
// g++ for the CUDA builds of the study drivers, whose nvcc translation units cannot
// include toml++.
#include "landslide_scene.hpp"

#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"

namespace landslide {

HostScene HostScene::from_args(int argc, char** argv, const std::string& driver, const std::string& default_toml) {
  HostScene s;
  s.impl_ = std::make_shared<sphdem::io::Scene>(sphdem::io::Scene::from_args(argc, argv, driver, default_toml));
  return s;
}

template <class T>
T HostScene::get(const std::string& key, const T& fallback) const {
  return impl_->get<T>(key, fallback);
}
template double HostScene::get<double>(const std::string&, const double&) const;
template int HostScene::get<int>(const std::string&, const int&) const;
template bool HostScene::get<bool>(const std::string&, const bool&) const;
template std::string HostScene::get<std::string>(const std::string&, const std::string&) const;

std::vector<double> HostScene::get_array(const std::string& key, const std::vector<double>& fallback) const {
  return impl_->get_array(key, fallback);
}
void HostScene::reject_unknown() const { impl_->reject_unknown(); }
std::string HostScene::out_dir() const { return impl_->out_dir(); }
std::string HostScene::path(const std::string& file) const { return impl_->path(file); }

HostSummary::HostSummary(const HostScene& scene) : impl_(std::make_shared<sphdem::io::Summary>(scene.scene())) {}
nlohmann::json& HostSummary::operator[](const std::string& key) { return (*impl_)[key]; }
double HostSummary::elapsed_s() const { return impl_->elapsed_s(); }
void HostSummary::write() const { impl_->write(); }

}  // namespace landslide
