// libFuzzer harness: the checkpoint reader of io/checkpoint.hpp (header, length, checksum,
// sections), then what --restart reads from it (the run record, the meta checks) and a typed
// read of every section. A damaged file must be refused with a CheckpointError naming it.
#include "fuzz_common.hpp"
#include "sphdem/io/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphdem_fuzz::write_input(data, size, ".bin");
  try {
    const sphdem::io::CheckpointReader r(path);
    for (const auto& name : r.names()) {
      if (name.rfind("meta.", 0) == 0 || name.rfind("run.", 0) == 0) (void)r.get_string(name);
      try {
        (void)r.get<double>(name);
      } catch (const sphdem::io::CheckpointError& e) {
        sphdem_fuzz::check_message(e, path);
      }
    }
    r.expect("driver", "column_collapse");
    r.expect("scalar", "double");
  } catch (const sphdem::io::CheckpointError& e) {
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
