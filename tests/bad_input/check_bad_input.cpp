// Runs a driver on one bad input and checks that it is refused properly:
//  - it exits with a non-zero status of its own (no signal, no hang past --timeout);
//  - stderr holds exactly one line (lines starting "note:" aside), it matches --expect
//    (ECMAScript regex, searched) and carries no sanitizer or terminate report;
//  - every file put into the output folder beforehand (an "earlier run") is unchanged (with
//    --fsize-kb the run starts for real, so only files no driver writes are put there);
//  - with --valid-json, every .json left in the output folder parses, every .csv holds complete
//    rows only and every frame a .pvd lists exists (outputs written before a failure stay valid).
//
//   sphdem_check_bad_input --out DIR --expect REGEX [--fsize-kb N] [--timeout S]
//                          [--no-prefill] [--valid-json] -- DRIVER ARGS...
// "@OUT@" in ARGS becomes DIR. --fsize-kb N runs the driver under RLIMIT_FSIZE = N KiB with
// SIGXFSZ ignored, so a write past the limit fails with EFBIG as on a full disk.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <fcntl.h>
#include <vector>

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  if (!fs::is_directory(dir)) return m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

// What an earlier, finished run left behind: the files a driver would most likely clobber.
// With only_other, just files no driver writes (a run that starts may replace its own).
void prefill(const fs::path& dir, bool only_other) {
  fs::create_directories(dir / "earlier");
  std::ofstream(dir / "earlier" / "soil_0000.vtu") << "<?xml version=\"1.0\"?>\n<VTKFile/>\n";
  if (only_other) return;
  std::ofstream(dir / "summary.json") << "{\"earlier_run\": true, \"runout_m\": 1.25}\n";
  std::ofstream(dir / "time_series.csv") << "t,runout_m\n0,0\n0.1,1.25\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string out, expect;
  long fsize_kb = -1;
  double timeout_s = 300;
  bool do_prefill = true, valid_json = false;
  std::vector<std::string> command;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--expect" && i + 1 < argc) expect = argv[++i];
    else if (a == "--fsize-kb" && i + 1 < argc) fsize_kb = std::stol(argv[++i]);
    else if (a == "--timeout" && i + 1 < argc) timeout_s = std::stod(argv[++i]);
    else if (a == "--no-prefill") do_prefill = false;
    else if (a == "--valid-json") valid_json = true;
    else if (a == "--") {
      for (++i; i < argc; ++i) command.push_back(argv[i]);
    } else {
      std::fprintf(stderr, "check_bad_input: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (out.empty() || expect.empty() || command.empty()) {
    std::fprintf(stderr, "usage: check_bad_input --out DIR --expect REGEX [...] -- DRIVER ARGS...\n");
    return 2;
  }
  for (auto& c : command)
    for (auto p = c.find("@OUT@"); p != std::string::npos; p = c.find("@OUT@")) c.replace(p, 5, out);
  const fs::path log_dir = fs::path(out).parent_path() / (fs::path(out).filename().string() + ".log");
  std::error_code ec;
  fs::remove_all(log_dir, ec);
  fs::create_directories(log_dir);
  if (do_prefill) {
    fs::remove_all(out, ec);
    prefill(out, fsize_kb >= 0);
  }
  const auto before = snapshot(out);
  const std::string out_log = (log_dir / "stdout").string(), err_log = (log_dir / "stderr").string();

  std::string shown;
  for (const auto& c : command) shown += c + " ";
  std::printf("running: %s\n", shown.c_str());
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    if (fsize_kb >= 0) {
      std::signal(SIGXFSZ, SIG_IGN);  // inherited across exec: writes fail with EFBIG instead
      rlimit lim{static_cast<rlim_t>(fsize_kb) * 1024, static_cast<rlim_t>(fsize_kb) * 1024};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    std::vector<char*> args;
    for (auto& c : command) args.push_back(c.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::fprintf(stderr, "exec %s failed: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  bool hung = false;
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::string err = slurp(err_log);
  std::vector<std::string> lines;
  {
    std::istringstream in(err);
    std::string l;
    while (std::getline(in, l))
      if (!l.empty() && l.rfind("note:", 0) != 0) lines.push_back(l);
  }
  int failures = 0;
  auto fail = [&failures](const std::string& what) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
  };
  if (hung) fail("no exit within " + std::to_string(timeout_s) + " s (hang)");
  else if (WIFSIGNALED(status)) fail(std::string("killed by signal ") + strsignal(WTERMSIG(status)));
  else if (WEXITSTATUS(status) == 0) fail("exit status 0: the bad input was accepted");
  else std::printf("exit status %d\n", WEXITSTATUS(status));
  for (const char* marker : {"AddressSanitizer", "runtime error:", "LeakSanitizer", "terminate called"})
    if (err.find(marker) != std::string::npos) fail(std::string("stderr holds a '") + marker + "' report");
  if (lines.size() != 1) {
    fail("stderr must be one line, has " + std::to_string(lines.size()));
  } else if (!std::regex_search(lines[0], std::regex(expect))) {
    fail("message does not match /" + expect + "/");
  } else {
    std::printf("message: %s\n", lines[0].c_str());
  }
  const auto after = snapshot(out);
  for (const auto& [name, content] : before) {
    const auto it = after.find(name);
    if (it == after.end()) fail("earlier output " + name + " was deleted");
    else if (it->second != content) fail("earlier output " + name + " was overwritten");
  }
  if (valid_json) {
    for (const auto& [name, content] : after) {
      if (fs::path(name).extension() == ".json" && !nlohmann::json::accept(content))
        fail("output " + name + " is not valid JSON (" + std::to_string(content.size()) + " bytes)");
      if (fs::path(name).extension() == ".csv" && !content.empty()) {
        // Complete rows only: each as many fields as the header, the last one ended.
        const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
        std::istringstream in(content);
        std::string header, row;
        std::getline(in, header);
        long n = 0;
        while (std::getline(in, row)) {
          ++n;
          if (fields(row) != fields(header)) fail("output " + name + ": row " + std::to_string(n) + " is incomplete");
        }
        if (content.back() != '\n') fail("output " + name + " ends inside a row");
      }
      if (fs::path(name).extension() == ".pvd") {
        const std::regex file_attr("file=\"([^\"]+)\"");
        for (std::sregex_iterator m(content.begin(), content.end(), file_attr), end; m != end; ++m)
          if (!after.count((fs::path(name).parent_path() / (*m)[1].str()).string()))
            fail("output " + name + " lists a missing frame " + (*m)[1].str());
      }
    }
    std::printf("%zu output file(s) checked\n", after.size());
  }
  if (failures) {
    std::printf("--- stderr ---\n%s--- stdout (tail) ---\n", err.c_str());
    const std::string so = slurp(out_log);
    std::printf("%s\n", so.substr(so.size() > 2000 ? so.size() - 2000 : 0).c_str());
    return 1;
  }
  std::printf("PASS\n");
  return 0;
}
