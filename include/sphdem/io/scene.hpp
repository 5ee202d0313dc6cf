#pragma once
/// \file
/// \brief Scene files for example drivers: TOML with dotted keys, `--set`
/// overrides, a record of every value used, and an error for unknown keys.
///
/// Command line: `<driver> [--scene FILE.toml] [--set key=value ...] [--out DIR]`, or
/// `<driver> --restart DIR` to continue the run whose output folder is DIR from its checkpoint
/// (its scene comes from the checkpoint). Precedence: built-in default scene < scene file < --set.
#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphdem/io/checkpoint.hpp"

namespace sphdem::io {

/// \brief Error in a scene: names the key or file and the problem.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// \brief A parsed scene (or one table of an array of tables within it).
class Scene {
 public:
  /// Parses the command line over the driver's built-in default scene.
  static Scene from_args(int argc, char** argv, const std::string& driver, const std::string& default_toml) {
    auto state = std::make_shared<State>();
    state->driver = driver;
    state->root = parse_text(default_toml, "<built-in default scene of " + driver + ">");
    std::string out = "out/" + driver;
    std::vector<std::string> sets;
    std::string restart;
    bool other = false;  // --scene, --set or --out: not with --restart
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto next = [&](const char* what) -> std::string {
        if (i + 1 >= argc) throw SceneError(std::string("missing value after ") + what);
        return argv[++i];
      };
      if (arg == "--scene") {
        const std::string path = next("--scene");
        if (!std::filesystem::exists(path)) throw SceneError("scene file not found: " + path);
        if (std::filesystem::is_directory(path)) throw SceneError("scene file " + path + " is a directory");
        std::ifstream in(path, std::ios::binary);
        if (!in) throw SceneError("scene file " + path + ": cannot open (permissions?)");
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad()) throw SceneError("scene file " + path + ": read error");
        // The file overrides the built-in scene key by key: a key it leaves
        // out keeps the built-in value.
        merge(state->root, parse_text(text.str(), "scene file " + path));
        state->scene_file = path;
        state->scene_text = text.str();
        other = true;
      } else if (arg == "--set") {
        sets.push_back(next("--set"));
        other = true;
      } else if (arg.rfind("--set=", 0) == 0) {
        sets.push_back(arg.substr(6));
        other = true;
      } else if (arg == "--out") {
        out = next("--out");
        other = true;
      } else if (arg == "--restart") {
        restart = next("--restart");
      } else if (arg == "--help" || arg == "-h") {
        throw SceneError("usage: " + driver + " [--scene FILE.toml] [--set key=value ...] [--out DIR] | --restart DIR");
      } else {
        throw SceneError("unknown argument '" + arg + "' (usage: " + driver +
                         " [--scene FILE.toml] [--set key=value ...] [--out DIR] | --restart DIR)");
      }
    }
    state->fingerprint = fingerprint(default_toml);
    if (!restart.empty()) {
      if (other) throw SceneError("--restart " + restart + " takes no --scene, --set or --out: the run continues as it was set up");
      restore(*state, restart);
      return Scene(state, &state->root, "");
    }
    for (const auto& s : sets) apply_set(state->root, s);
    state->out_dir = out;
    state->overrides = sets;
    return Scene(state, &state->root, "");
  }

  /// Checkpoint settings of this run: `checkpoint.interval_s` (wall seconds between
  /// checkpoints, default 600, 0: only on SIGINT/SIGTERM). Not recorded among the inputs of
  /// summary.json: it does not change the results. A driver that checkpoints calls this
  /// before reject_unknown() (which refuses the key otherwise).
  CheckpointSettings checkpoint() const {
    CheckpointSettings c;
    const std::string key = "checkpoint.interval_s";
    if (auto node = table_->at_path(key)) c.interval_s = convert<double>(node, key);
    state_->used.insert(full(key));
    if (!(c.interval_s >= 0)) {
      std::ostringstream v;
      v << c.interval_s;
      throw SceneError("checkpoint.interval_s must be >= 0, got " + v.str());
    }
    c.dir = state_->out_dir;
    c.driver = state_->driver;
    c.restart = state_->restart;
    c.scene_file = state_->scene_file;
    c.scene_text = state_->scene_text;
    for (const auto& s : state_->overrides) c.sets += s + "\n";
    c.fingerprint = state_->fingerprint;
    return c;
  }

  /// The scene `from_args` would build from `--scene` holding `scene_text` and the given
  /// `--set` overrides, without files (fuzzing, tests).
  static Scene from_texts(const std::string& driver, const std::string& default_toml,
                          const std::string& scene_text, const std::vector<std::string>& sets,
                          const std::string& out_dir = "out/scene") {
    auto state = std::make_shared<State>();
    state->driver = driver;
    state->root = parse_text(default_toml, "<built-in default scene of " + driver + ">");
    merge(state->root, parse_text(scene_text, "<scene text>"));
    for (const auto& s : sets) apply_set(state->root, s);
    state->out_dir = out_dir;
    state->overrides = sets;
    return Scene(state, &state->root, "");
  }

  /// Builds a scene from TOML text alone (tests, programmatic use).
  static Scene from_string(const std::string& toml_text, const std::string& out_dir = "out/scene") {
    auto state = std::make_shared<State>();
    state->root = parse_text(toml_text, "<scene text>");
    state->out_dir = out_dir;
    return Scene(state, &state->root, "");
  }

  bool has(const std::string& key) const { return static_cast<bool>(table_->at_path(key)); }

  /// Value at a dotted key, or `fallback` when absent. Integers are accepted
  /// where a real is asked for. The value used is recorded.
  template <class T>
  T get(const std::string& key, const T& fallback) const {
    const auto node = table_->at_path(key);
    T value = fallback;
    if (node) value = convert<T>(node, key);
    record(key, nlohmann::json(value));
    return value;
  }

  /// Value at a dotted key that has no default: missing is an error.
  template <class T>
  T require(const std::string& key) const {
    if (!table_->at_path(key)) throw SceneError("scene key '" + full(key) + "' is required");
    return get<T>(key, T{});
  }

  std::vector<double> get_array(const std::string& key, const std::vector<double>& fallback) const {
    const auto node = table_->at_path(key);
    std::vector<double> out = fallback;
    if (node) {
      const auto* arr = node.as_array();
      if (!arr) throw SceneError("scene key '" + full(key) + "' must be an array of numbers");
      out.clear();
      for (const auto& e : *arr) out.push_back(number(e, key));
    }
    record(key, nlohmann::json(out));
    return out;
  }

  std::vector<std::string> get_strings(const std::string& key, const std::vector<std::string>& fallback) const {
    const auto node = table_->at_path(key);
    std::vector<std::string> out = fallback;
    if (node) {
      const auto* arr = node.as_array();
      if (!arr) throw SceneError("scene key '" + full(key) + "' must be an array of strings");
      out.clear();
      for (const auto& e : *arr) {
        auto v = e.value_exact<std::string>();
        if (!v) throw SceneError("scene key '" + full(key) + "' must be an array of strings");
        out.push_back(*v);
      }
    }
    record(key, nlohmann::json(out));
    return out;
  }

  /// An array of [x, y] pairs, e.g. a ground profile.
  std::vector<std::array<double, 2>> get_points(const std::string& key,
                                                const std::vector<std::array<double, 2>>& fallback) const {
    const auto node = table_->at_path(key);
    std::vector<std::array<double, 2>> out = fallback;
    if (node) {
      const auto* arr = node.as_array();
      if (!arr) throw SceneError("scene key '" + full(key) + "' must be an array of [x, y] points");
      out.clear();
      for (const auto& e : *arr) {
        const auto* p = e.as_array();
        if (!p || p->size() != 2) throw SceneError("scene key '" + full(key) + "': each point must be [x, y]");
        out.push_back({number((*p)[0], key), number((*p)[1], key)});
      }
    }
    nlohmann::json j = nlohmann::json::array();
    for (const auto& p : out) j.push_back({p[0], p[1]});
    record(key, j);
    return out;
  }

  /// The tables of an array of tables (`[[slope.layer]]`), each a Scene whose
  /// keys are recorded as `key[i].sub`.
  std::vector<Scene> tables(const std::string& key) const {
    std::vector<Scene> out;
    const auto node = table_->at_path(key);
    if (!node) return out;
    const auto* arr = node.as_array();
    if (!arr) throw SceneError("scene key '" + full(key) + "' must be an array of tables");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      auto* t = const_cast<toml::node&>((*arr)[i]).as_table();
      if (!t) throw SceneError("scene key '" + full(key) + "': element " + std::to_string(i) + " is not a table");
      out.push_back(Scene(state_, t, full(key) + "[" + std::to_string(i) + "]."));
    }
    state_->used.insert(full(key));
    return out;
  }

  /// Throws naming every key of the scene that the driver never read.
  void reject_unknown() const {
    std::vector<std::string> leaves;
    collect_leaves(state_->root, "", leaves);
    std::vector<std::string> unknown;
    for (const auto& k : leaves)
      if (!state_->used.count(k)) unknown.push_back(k);
    if (!unknown.empty()) {
      std::string msg = "unknown scene key";
      msg += unknown.size() > 1 ? "s: " : ": ";
      for (std::size_t i = 0; i < unknown.size(); ++i) msg += (i ? ", " : "") + unknown[i];
      throw SceneError(msg + " (not used by " + state_->driver + ")");
    }
  }

  /// Output directory, created on first use.
  std::string out_dir() const {
    const std::string& dir = state_->out_dir;
    if (!state_->out_checked) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw SceneError("output folder '" + dir + "': cannot create it: " + ec.message());
      if (!std::filesystem::is_directory(dir)) throw SceneError("output folder '" + dir + "': not a directory");
      // Probe once, so an unwritable folder fails before the run rather than at its first frame.
      const auto probe = std::filesystem::path(dir) / ".sphdem_write_probe";
      if (!std::ofstream(probe)) throw SceneError("output folder '" + dir + "': cannot write into it");
      std::filesystem::remove(probe, ec);
      state_->out_checked = true;
    }
    return dir;
  }
  std::string path(const std::string& file) const { return (std::filesystem::path(out_dir()) / file).string(); }
  const std::string& driver() const { return state_->driver; }
  const nlohmann::json& inputs() const { return state_->inputs; }
  const std::string& scene_file() const { return state_->scene_file; }
  const std::vector<std::string>& overrides() const { return state_->overrides; }

 private:
  struct State {
    toml::table root;
    std::set<std::string> used;
    nlohmann::json inputs = nlohmann::json::object();
    std::string out_dir, driver = "sphdem", scene_file;
    std::vector<std::string> overrides;
    bool out_checked = false;
    std::string scene_text, fingerprint;
    bool restart = false;
  };

  static std::string fingerprint(const std::string& default_toml) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(detail::fnv1a(default_toml)));
    return buf;
  }

  /// The scene of the run in `dir`, from its checkpoint's run record.
  static void restore(State& state, const std::string& dir) {
    if (!std::filesystem::is_directory(dir)) throw SceneError("--restart " + dir + ": no such folder");
    const std::string file = (std::filesystem::path(dir) / kCheckpointFile).string();
    if (!std::filesystem::exists(file))
      throw SceneError("--restart " + dir + ": no checkpoint there (" + file +
                       " not found; a run writes one every checkpoint.interval_s and on SIGINT/SIGTERM, and removes it when it finishes)");
    const CheckpointReader ck(file);
    const std::string by = ck.has("meta.driver") ? ck.get_string("meta.driver") : "(unknown)";
    if (by != state.driver) throw SceneError("checkpoint " + file + " was written by " + by + ", not " + state.driver);
    if (ck.get_string("run.fingerprint") != state.fingerprint)
      throw SceneError("checkpoint " + file + ": the built-in scene of " + state.driver +
                       " has changed since it was written (another build)");
    state.scene_file = ck.get_string("run.scene_file");
    state.scene_text = ck.get_string("run.scene_text");
    if (!state.scene_file.empty())
      merge(state.root, parse_text(state.scene_text, "scene file " + state.scene_file + " (as saved in " + file + ")"));
    const std::string sets = ck.get_string("run.sets");
    for (std::size_t at = 0; at < sets.size();) {
      const std::size_t nl = sets.find('\n', at);
      const std::size_t end = nl == std::string::npos ? sets.size() : nl;
      state.overrides.push_back(sets.substr(at, end - at));
      at = end + 1;
    }
    for (const auto& s : state.overrides) apply_set(state.root, s);
    state.out_dir = dir;
    state.restart = true;
  }
  Scene(std::shared_ptr<State> s, toml::table* t, std::string prefix)
      : state_(std::move(s)), table_(t), prefix_(std::move(prefix)) {}

  std::string full(const std::string& key) const { return prefix_ + key; }

  void record(const std::string& key, const nlohmann::json& value) const {
    state_->used.insert(full(key));
    state_->inputs[full(key)] = value;
  }

  static toml::table parse_text(const std::string& text, const std::string& what) {
    try {
      return toml::parse(text);
    } catch (const toml::parse_error& e) {
      std::ostringstream msg;
      msg << "cannot parse " << what << ": " << e.description() << " at " << e.source().begin;
      throw SceneError(msg.str());
    }
  }

  double number(const toml::node& n, const std::string& key) const {
    if (auto v = n.value<double>()) {
      if (!std::isfinite(*v))
        throw SceneError("scene key '" + full(key) + "' must hold finite numbers, got " + node_text(n));
      return *v;
    }
    throw SceneError("scene key '" + full(key) + "' must be a number");
  }

  static std::string node_text(const toml::node& n) {
    std::ostringstream s;
    n.visit([&s](const auto& v) { s << v; });
    return s.str();
  }

  template <class T>
  T convert(toml::node_view<toml::node> node, const std::string& key) const {
    if constexpr (std::is_same_v<T, bool>) {
      if (auto v = node.value_exact<bool>()) return *v;
      throw SceneError("scene key '" + full(key) + "' must be true or false");
    } else if constexpr (std::is_integral_v<T>) {
      if (auto v = node.value_exact<int64_t>()) {
        // A value the driver's integer cannot hold would wrap silently.
        if (*v < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
            (*v > 0 && static_cast<uint64_t>(*v) > static_cast<uint64_t>(std::numeric_limits<T>::max())))
          throw SceneError("scene key '" + full(key) + "' = " + std::to_string(*v) + " is out of range");
        return static_cast<T>(*v);
      }
      throw SceneError("scene key '" + full(key) + "' must be an integer");
    } else if constexpr (std::is_floating_point_v<T>) {
      // nan and inf are TOML numbers but no physical input: refused for every key.
      if (node.is_number()) {
        const double v = *node.value<double>();
        if (!std::isfinite(v) || std::abs(v) > static_cast<double>(std::numeric_limits<T>::max()))
          throw SceneError("scene key '" + full(key) + "' must be a finite number, got " + node_text(*node.node()));
        return static_cast<T>(v);
      }
      throw SceneError("scene key '" + full(key) + "' must be a number");
    } else {
      if (auto v = node.value_exact<std::string>()) return *v;
      throw SceneError("scene key '" + full(key) + "' must be a string");
    }
  }

  static void apply_set(toml::table& root, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw SceneError("--set expects key=value, got '" + assignment + "'");
    const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    // A bare word becomes a TOML string, which must be UTF-8 (the summary records it as JSON).
    if (!valid_utf8(assignment)) throw SceneError("--set '" + key + "': not valid UTF-8 text");
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      // A bare word is taken as a string (e.g. --set contact.damping=tsuji).
      parsed = toml::table{};
      parsed.insert("v", text);
    }
    toml::table* t = &root;
    std::size_t start = 0;
    for (;;) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty()) throw SceneError("--set: malformed key '" + key + "'");
      if (dot == std::string::npos) {
        t->insert_or_assign(part, *parsed.get("v"));
        return;
      }
      auto* child = t->get(part);
      if (!child) child = &t->insert(part, toml::table{}).first->second;
      t = child->as_table();
      if (!t) throw SceneError("--set: '" + key.substr(0, dot) + "' is not a table");
      start = dot + 1;
    }
  }

  static bool valid_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
      const auto c = static_cast<unsigned char>(s[i]);
      const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
      if (n < 0 || i + n >= s.size()) return false;
      for (int k = 1; k <= n; ++k)
        if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return false;
      i += n + 1;
    }
    return true;
  }

  static void merge(toml::table& base, const toml::table& over) {
    for (const auto& [k, v] : over) {
      auto* existing = base.get(k);
      if (existing && existing->is_table() && v.is_table())
        merge(*existing->as_table(), *v.as_table());
      else
        base.insert_or_assign(k, v);
    }
  }

  static void collect_leaves(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
    for (const auto& [k, v] : t) {
      const std::string key = prefix + std::string(k.str());
      if (const auto* sub = v.as_table()) {
        collect_leaves(*sub, key + ".", out);
      } else if (const auto* arr = v.as_array(); arr && !arr->empty() && arr->is_array_of_tables()) {
        out.push_back(key);
        for (std::size_t i = 0; i < arr->size(); ++i)
          collect_leaves(*(*arr)[i].as_table(), key + "[" + std::to_string(i) + "].", out);
      } else {
        out.push_back(key);
      }
    }
  }

  std::shared_ptr<State> state_;
  toml::table* table_;
  std::string prefix_;
};

}  // namespace sphdem::io
