// `prepare_e2e DIR PART`: the setup tests of ctest's fixtures (tests/tools/CMakeLists.txt). Produces PART
// (sequence, map or interrupt, see e2e_data.hpp) in DIR once per ctest run, for every test process to read.
#include <fstream>
#include <iostream>

#include "tests/tools/e2e_data.hpp"

int main(int argc, char** argv) {
  using topomap::e2e::Part;
  if (argc != 3) {
    std::cerr << "usage: prepare_e2e DIR sequence|map|interrupt\n";
    return 2;
  }
  for (Part part : {Part::sequence, Part::map, Part::interrupt}) {
    if (topomap::e2e::part_name(part) != argv[2]) continue;
    std::string error;
    if (topomap::e2e::prepare(argv[1], part, &error)) return 0;
    std::cerr << "prepare_e2e: " << error << "\n";
    std::ifstream log(std::string(argv[1]) + "/" + argv[2] + ".log");
    std::cerr << log.rdbuf();
    return 1;
  }
  std::cerr << "prepare_e2e: unknown part " << argv[2] << "\n";
  return 2;
}
