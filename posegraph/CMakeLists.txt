# posegraph/: SE(3) and SE(2) pose-graph optimisation on Ceres, and the g2o interchange format.
# Ceres stays inside this folder's .cpp files; the public headers use Eigen only.
find_package(Ceres 2.1 REQUIRED)

add_library(topomap_posegraph STATIC
  pose_graph.cpp
  information.cpp
  edge_error.cpp
  residuals.cpp
  ceres_problem.cpp
  solver.cpp
  initialise.cpp
  g2o_line.cpp
  g2o_reader.cpp
  g2o_writer.cpp
  false_loops.cpp
  compare.cpp
  components.cpp
  loop_gate.cpp
  odometry_chain.cpp
  loop_cycles.cpp
  max_consistent_set.cpp
  consistency_gate.cpp)
# The headers a user of topomap::posegraph includes (installed); the others are internal.
topomap_module(posegraph PUBLIC_HEADERS
  pose_graph.hpp
  se2.hpp
  g2o_error.hpp
  g2o_reader.hpp
  g2o_writer.hpp
  solver.hpp
  initialise.hpp
  information.hpp
  edge_error.hpp
  compare.hpp
  components.hpp
  false_loops.hpp)
# io: G2oError is an io::IoError (a public header); the atomic writer and the file checks.
target_link_libraries(topomap_posegraph PUBLIC Eigen3::Eigen topomap_io PRIVATE Ceres::ceres topomap_warnings)
