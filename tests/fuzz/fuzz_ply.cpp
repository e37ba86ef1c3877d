// libFuzzer target: io::read_ply_file (PLY clouds); the body is shared with the other cloud target
// (tests/fuzz/cloud_target.hpp).
#include "tests/fuzz/cloud_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static topomap::fuzz::InputFile file("fuzz_ply");
  return topomap::fuzz::fuzz_cloud_reader(file, topomap::io::read_ply_file, data, size);
}
