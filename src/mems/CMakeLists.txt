# iinv_mems: polygons, squeeze fields, the parallel-jaw gripper, orienting plans, the actuator array, sorting.
# Depends on Eigen, nlohmann-json and the plotting wrapper; never on the prover.
if(NOT TARGET iinv_plot)
  # Until the lead adds src/plot to src/CMakeLists.txt, build it from here.
  add_subdirectory(../plot ${CMAKE_BINARY_DIR}/src/plot)
endif()
