// libFuzzer harness: read_mesh_report of mesh_io.hpp (VTK's OBJ/PLY readers, our STL reader, then the
// solid check). Built once per format; SPHDEM_FUZZ_EXT is the extension that picks the reader.
// Bugs inside VTK itself are out of scope: VTK is not instrumented, only our wrapper is.
#include "fuzz_common.hpp"
#include "sphdem/geometry/mesh_io.hpp"

#include <vtkObject.h>
#include <vtkOutputWindow.h>

#include <cmath>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtkObject::GlobalWarningDisplayOff();  // VTK's readers print every complaint
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphdem_fuzz::write_input(data, size, SPHDEM_FUZZ_EXT);
  try {
    const auto r = sphdem::geometry::read_mesh_report(path);
    if (!(r.volume > 0) || !std::isfinite(r.volume)) std::abort();
  } catch (const std::exception& e) {
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
