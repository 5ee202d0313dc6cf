#pragma once
// One load of the carried rock library per test executable.
#include "sphdem/model/rock_library.hpp"

inline const sphdem::model::RockLibrary& shared_rock_library() {
  static const sphdem::model::RockLibrary lib = sphdem::model::load_rock_library();
  return lib;
}
