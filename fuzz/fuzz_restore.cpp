// libFuzzer harness: what --restart does with a checkpoint whose sections are damaged but whose
// checksum holds (a file edited by hand, or written by another build). The input is the
// payload; the harness frames it with a valid header and checksum, so the fuzzer reaches the
// solver's restore instead of stopping at the checksum. A small 2D column (the same every time)
// restores from it and steps three times. The restore must refuse what does not fit this
// scene with an error naming the file (CheckpointError from the reader, std::invalid_argument
// from the solver's checks of what it restored); a crash, a sanitizer report or a hang is a
// finding. SPHDEM_FUZZ_RESTORE_SEED=FILE writes the payload of the scene's own checkpoint
// (the seed corpus entry) instead.
#include <cstdlib>
#include <fstream>

#include "fuzz_common.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

namespace {
using Solver = sphdem::soil::SoilSolver<sphdem::kernel::WendlandC2<2, double>, sphdem::soil::DruckerPrager<>,
                                        sphdem::exec::Serial, double, 2>;

Solver tiny_column() {
  Solver::Params p;
  p.material.young = 5.84e6;
  p.material.poisson = 0.3;
  p.material.friction_deg = 21.9;
  p.density = 2040;
  p.dx = 0.01;
  Solver s(p);
  sphdem::soil::ColumnGeometry<double> g;
  g.width = 0.05;
  g.height = 0.04;
  g.dx = 0.01;
  g.floor_length = 0.1;
  sphdem::soil::build_column(s, g);
  return s;
}

void write_seed(const char* path) {
  Solver s = tiny_column();
  for (int k = 0; k < 3; ++k) s.step(s.stable_dt());
  sphdem::io::CheckpointWriter w;
  s.checkpoint(w);
  std::ofstream(path, std::ios::binary) << w.payload();
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* seed = std::getenv("SPHDEM_FUZZ_RESTORE_SEED")) {
    write_seed(seed);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = sphdem::io::detail::checkpoint_frame(std::string(reinterpret_cast<const char*>(data), size));
  const std::string path =
      sphdem_fuzz::write_input(reinterpret_cast<const std::uint8_t*>(file.data()), file.size(), ".ckpt");
  try {
    const sphdem::io::CheckpointReader r(path);
    Solver s = tiny_column();
    s.checkpoint(r);
    // Values that pass the checks can still make a run that fails (1e300 m apart: the grid
    // refuses): as any scene that goes bad, it must stop with a one-line error.
    try {
      for (int k = 0; k < 3; ++k) s.step(s.stable_dt());  // as the drivers step
    } catch (const std::invalid_argument& e) {
      sphdem_fuzz::check_message(e, "");
    }
  } catch (const sphdem::io::CheckpointError& e) {
    sphdem_fuzz::check_message(e, path);
  } catch (const std::invalid_argument& e) {  // the solver's checks on what it restored
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
