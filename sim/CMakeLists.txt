# The Bullet simulator (docs/simulator.md). Links Debian's double-precision Bullet only (bullet-float64).
# A library with plain C++ entry points (campaign/: campaigns, merging, tables, reports); its commands,
# `iinv sim ...`, are src/cli/sim's, so it needs no CLI11.
file(GLOB_RECURSE iinv_sim_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sensors/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/behaviours/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/program/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stats/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.cpp)
add_library(iinv_sim STATIC ${iinv_sim_sources})
# Headers are included as "sim/physics/...", so the include root is the repository root.
target_include_directories(iinv_sim PUBLIC ${PROJECT_SOURCE_DIR})
# PkgConfig::BULLET carries -DBT_USE_DOUBLE_PRECISION; an imported target's headers count as system headers,
# so Bullet's own warnings do not drown ours.
target_link_libraries(iinv_sim PUBLIC PkgConfig::BULLET nlohmann_json::nlohmann_json Threads::Threads PRIVATE iinv_warnings)
# Specs come in through the elaborator (which brings the grammar and the calculus); never the prover.
target_link_libraries(iinv_sim PUBLIC iinv_frontend iinv_calculus iinv_scenario)
if(TARGET iinv_plot)
  target_link_libraries(iinv_sim PUBLIC iinv_plot)
  target_compile_definitions(iinv_sim PUBLIC IINV_SIM_HAVE_PLOT=1)
endif()
# Optional Open MPI (sim/runner/ranks.hpp): ranks split a campaign's trials and rank 0 merges them.
if(IINV_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(iinv_sim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(iinv_sim PRIVATE IINV_WITH_MPI=1)
  set(IINV_MPIEXEC ${MPIEXEC_EXECUTABLE} CACHE INTERNAL "mpiexec for the tests")
endif()
