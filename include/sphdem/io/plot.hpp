#pragma once
/// \file
/// \brief Runs a matplotlib script if some python3 on this machine has matplotlib.
/// Plotting is optional: without it a run still writes all its data.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <string>
#include <vector>

namespace sphdem::io {

namespace detail {
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace detail

/// A python3 interpreter that imports matplotlib, or "" (cached). Set
/// SPHDEM_PYTHON to choose one.
inline const std::string& python_with_matplotlib() {
  static const std::string found = [] {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("SPHDEM_PYTHON")) candidates.push_back(env);
    candidates.push_back("/usr/bin/python3");
    candidates.push_back("python3");
    for (const auto& c : candidates) {
      const std::string cmd = detail::quote(c) + " -c 'import matplotlib' > /dev/null 2>&1";
      if (std::system(cmd.c_str()) == 0) return c;
    }
    return std::string();
  }();
  return found;
}

/// Runs `python3 script args...`; returns false (with a note) when no
/// interpreter with matplotlib exists or the script fails.
inline bool run_python(const std::string& script, const std::vector<std::string>& args) {
  // SPHDEM_NO_PLOTS=1: no plots (a study timing its drivers; the data files are written).
  if (const char* off = std::getenv("SPHDEM_NO_PLOTS"); off && *off && std::string(off) != "0") return false;
  const std::string& py = python_with_matplotlib();
  if (py.empty()) {
    std::fprintf(stderr, "note: no python3 with matplotlib found; skipping plot %s (data files are written)\n",
                 script.c_str());
    return false;
  }
  std::string cmd = detail::quote(py) + " " + detail::quote(script);
  for (const auto& a : args) cmd += " " + detail::quote(a);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::fprintf(stderr, "note: plot script %s failed (exit %d)\n", script.c_str(), rc);
  return rc == 0;
}

/// Copies the plot script `source` (a .py file beside the driver's source) into `out_dir`,
/// so the plot can be redrawn from the data later, and runs the copy with `args`.
inline bool run_plot_script(const std::string& source, const std::string& out_dir,
                            const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const fs::path copy = fs::path(out_dir) / fs::path(source).filename();
  std::error_code ec;
  fs::copy_file(source, copy, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    std::fprintf(stderr, "note: cannot copy plot script %s to %s (%s); skipping the plot\n", source.c_str(),
                 out_dir.c_str(), ec.message().c_str());
    return false;
  }
  return run_python(copy.string(), args);
}

}  // namespace sphdem::io
