#pragma once
// Shared by the libFuzzer harnesses: the readers take a path, so each input is written to a
// per-process temporary file first; a reader's error must be an exception that names the file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sphdem_fuzz {

/// Writes the input to <tmp>/sphdem_fuzz_<pid><ext> and returns the path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / ("sphdem_fuzz_" + std::to_string(::getpid()) + ext)).string();
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// A refused input is fine when the message names the file and says something; anything else
/// (a message without the file, an unexpected exception type) is a finding.
inline void check_message(const std::exception& e, const std::string& must_contain) {
  const std::string what = e.what();
  if (what.find(must_contain) == std::string::npos || what.size() <= must_contain.size() + 4 ||
      what.find('\n') != std::string::npos) {
    std::fprintf(stderr, "fuzz harness: unclear error message: '%s' (must name '%s', one line)\n", what.c_str(),
                 must_contain.c_str());
    std::abort();
  }
}

}  // namespace sphdem_fuzz
