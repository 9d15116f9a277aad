# iinv_mems: polygons, squeeze fields, the parallel-jaw gripper, orienting plans, the actuator array, sorting.
# Depends on Eigen and nlohmann-json; never on the prover. Its commands (`iinv mems ...`) and their pictures
# (through the plotting wrapper) are src/cli/mems's.
add_library(iinv_mems STATIC
  polygon.cpp squeeze_field.cpp bisector_sweep.cpp gripper.cpp equilibria.cpp planner.cpp
  actuator_array.cpp array_slack.cpp array_error.cpp plan_trials.cpp sorting.cpp sorting_exact.cpp part_io.cpp)
target_include_directories(iinv_mems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_mems PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json iinv_warnings)
