// libFuzzer harness: scene files with --set overrides (io/scene.hpp). Input: a TOML scene, then
// optionally a line "%%" followed by one --set assignment per line. The scene is read the way a
// driver reads it: typed getters on keys named by the scene itself, tables, unknown keys.
#include "sphdem/io/scene.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {
const char* kDefault = R"(
[time]
end = 1.0
frames = 10
[material]
density = 1800.0
friction_deg = 30
softening = "none"
[[layer]]
name = "a"
top = [[0.0, 1.0], [2.0, 1.5]]
)";

void collect(const toml::table& t, const std::string& prefix, std::vector<std::string>& keys) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    keys.push_back(key);
    if (const auto* sub = v.as_table()) collect(*sub, key + ".", keys);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> sets;
  const auto sep = input.find("\n%%\n");
  if (sep != std::string::npos) {
    text = input.substr(0, sep);
    std::size_t pos = sep + 4;
    while (pos <= input.size() && sets.size() < 16) {
      const auto nl = input.find('\n', pos);
      const std::string line = input.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
      if (!line.empty()) sets.push_back(line);
      if (nl == std::string::npos) break;
      pos = nl + 1;
    }
  }
  try {
    auto scene = sphdem::io::Scene::from_texts("fuzz", kDefault, text, sets);
    (void)scene.get<double>("time.end", 1.0);
    (void)scene.get<int>("time.frames", 10);
    (void)scene.get<bool>("output.vtk", true);
    (void)scene.get<std::string>("material.softening", "none");
    (void)scene.get_array("rocks.contents", {});
    (void)scene.get_strings("study.set", {});
    for (auto& layer : scene.tables("layer")) {
      (void)layer.get<std::string>("name", "");
      (void)layer.get_points("top", {});
    }
    // Every key the scene holds, read as each type a driver might ask for.
    toml::table parsed;
    try {
      parsed = toml::parse(text);
    } catch (const toml::parse_error&) {
    }
    std::vector<std::string> keys;
    collect(parsed, "", keys);
    for (const auto& k : keys) {
      try { (void)scene.get<double>(k, 0.0); } catch (const sphdem::io::SceneError&) {}
      try { (void)scene.get<long>(k, 0); } catch (const sphdem::io::SceneError&) {}
      try { (void)scene.get<std::string>(k, ""); } catch (const sphdem::io::SceneError&) {}
      try { (void)scene.get_points(k, {}); } catch (const sphdem::io::SceneError&) {}
    }
    scene.reject_unknown();
    // As io::Summary writes it: invalid UTF-8 in a string value is replaced, not thrown.
    (void)scene.inputs().dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  } catch (const sphdem::io::SceneError& e) {
    const std::string what = e.what();
    if (what.empty()) std::abort();
  }
  // Anything else (toml++ or nlohmann exceptions, a crash) escapes and is a finding.
  return 0;
}
