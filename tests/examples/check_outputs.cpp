// Smoke check of an example driver: runs it, then checks that summary.json
// holds every named observable as a finite number, that no number in it is
// NaN/Inf (written as null), and that the named output files exist and are
// not empty.
//
//   sphdem_check_outputs --out DIR [--key K]... [--file F]... -- DRIVER ARGS...
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int count_nulls(const nlohmann::json& j, const std::string& path, std::vector<std::string>& where) {
  int n = 0;
  if (j.is_null()) {
    where.push_back(path);
    return 1;
  }
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) n += count_nulls(it.value(), path + "." + it.key(), where);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) n += count_nulls(j[i], path + "[" + std::to_string(i) + "]", where);
  return n;
}
}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> keys, files, command;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--key" && i + 1 < argc) keys.push_back(argv[++i]);
    else if (a == "--file" && i + 1 < argc) files.push_back(argv[++i]);
    else if (a == "--") {
      for (++i; i < argc; ++i) command.push_back(argv[i]);
    } else {
      std::fprintf(stderr, "check_outputs: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (out.empty() || command.empty()) {
    std::fprintf(stderr, "usage: check_outputs --out DIR [--key K]... [--file F]... -- DRIVER ARGS...\n");
    return 2;
  }
  fs::remove_all(out);
  std::string cmd;
  for (const auto& c : command) cmd += quote(c) + " ";
  cmd += "--out " + quote(out);
  std::printf("running: %s\n", cmd.c_str());
  std::fflush(stdout);
  if (const int rc = std::system(cmd.c_str()); rc != 0) {
    std::fprintf(stderr, "FAIL: driver exited with %d\n", rc);
    return 1;
  }
  int failures = 0;
  const fs::path summary = fs::path(out) / "summary.json";
  if (!fs::exists(summary)) {
    std::fprintf(stderr, "FAIL: %s missing\n", summary.c_str());
    return 1;
  }
  std::ifstream in(summary);
  const auto j = nlohmann::json::parse(in);
  // A key must be a number (finite: NaN/Inf are written as null) or a non-empty string
  // (backend, scalar).
  for (const auto& k : keys) {
    if (j.contains(k) && j[k].is_number()) {
      std::printf("  %s = %g\n", k.c_str(), j[k].get<double>());
    } else if (j.contains(k) && j[k].is_string() && !j[k].get<std::string>().empty()) {
      std::printf("  %s = %s\n", k.c_str(), j[k].get<std::string>().c_str());
    } else {
      std::fprintf(stderr, "FAIL: summary.json has no finite number or name '%s'\n", k.c_str());
      ++failures;
    }
  }
  std::vector<std::string> nulls;
  if (count_nulls(j, "summary", nulls) > 0) {
    for (const auto& w : nulls) std::fprintf(stderr, "FAIL: %s is null (NaN or Inf written)\n", w.c_str());
    ++failures;
  }
  for (const auto& f : files) {
    const fs::path p = fs::path(out) / f;
    if (!fs::exists(p) || fs::file_size(p) == 0) {
      std::fprintf(stderr, "FAIL: output %s missing or empty\n", p.c_str());
      ++failures;
    }
  }
  if (failures == 0) std::printf("smoke check passed: %s\n", out.c_str());
  return failures ? 1 : 0;
}
