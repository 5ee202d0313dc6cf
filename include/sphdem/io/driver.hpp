#pragma once
/// \file
/// \brief main() wrapper for example drivers: errors become one clear line.
#include <cstdio>
#include <exception>

#include "sphdem/io/checkpoint.hpp"

namespace sphdem::io {

/// Runs fn(argc, argv); an exception prints `<driver>: error: <what>` and
/// returns 2 instead of aborting; a run stopped by SIGINT/SIGTERM (checkpoint written)
/// returns 128 + the signal.
template <class Fn>
int run_driver(const char* name, int argc, char** argv, Fn&& fn) {
  try {
    return fn(argc, argv);
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "%s: stopped by %s\n", name, e.what());
    return 128 + e.signal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return 2;
  }
}

}  // namespace sphdem::io
