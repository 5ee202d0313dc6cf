// libFuzzer harness: the plain-C++ STL reader (binary and ASCII; what the drivers use for the
// rock library) followed by the solid check and mass properties.
#include "fuzz_common.hpp"
#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/solid_check.hpp"
#include "sphdem/geometry/stl.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphdem_fuzz::write_input(data, size, ".stl");
  try {
    sphdem::geometry::MeshReadOptions opt;
    opt.recentre = true;
    const auto r = sphdem::geometry::prepare_solid(sphdem::geometry::read_stl_soup(path), path, opt);
    const auto p = sphdem::geometry::mass_properties(r.mesh, 1.0);
    // An accepted solid has a positive finite volume.
    if (!(r.volume > 0) || !std::isfinite(r.volume) || !std::isfinite(p.mass)) std::abort();
  } catch (const std::exception& e) {
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
