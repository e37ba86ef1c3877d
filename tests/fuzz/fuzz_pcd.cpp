// libFuzzer target: io::read_pcd_file (PCD clouds); the body is shared with the other cloud target
// (tests/fuzz/cloud_target.hpp).
#include "tests/fuzz/cloud_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static topomap::fuzz::InputFile file("fuzz_pcd");
  return topomap::fuzz::fuzz_cloud_reader(file, topomap::io::read_pcd_file, data, size);
}
